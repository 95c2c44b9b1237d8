#include "app/gui/main_window.h"

#include "app/controllers/arm_controller.h"
#include "widgets/arm_panel.h"
#include "widgets/log_view.h"

#include <QDockWidget>
#include <QFileDialog>

// The arm workspace of seed 002 (Pepper's 5-DOF arm, human-like IK): its dock, and the
// connections between the arm panel and the arm controller.

namespace sinergia::app {

void MainWindow::createArmWorkspace()
{
    m_arm = new ArmController(this);
    m_armPanel = new widgets::ArmPanel;
    auto* dock = new QDockWidget(tr("Arm (Pepper, human-like IK)"), this);
    dock->setObjectName("armDock");
    dock->setWidget(m_armPanel);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    if (QDockWidget* tasks = findChild<QDockWidget*>("tasksDock")) tabifyDockWidget(tasks, dock);
    if (QDockWidget* planner = findChild<QDockWidget*>("plannerDock")) planner->raise();

    // the bundled arm scene, the first time the workspace is shown
    connect(dock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible && !m_arm->hasScene() && !m_arm->running() && m_arm->openScene(QStringLiteral(SINERGIA_ARM_SCENE)))
            m_armPanel->setBusy(true);
    });
    connect(m_armPanel, &widgets::ArmPanel::openRequested, this, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("Open arm scene"), QString(), tr("Arm scenes (*.yaml *.yml)"));
        if (!file.isEmpty() && m_arm->openScene(file)) m_armPanel->setBusy(true);
    });
    connect(m_armPanel, &widgets::ArmPanel::trainRequested, this, [this] {
        if (m_arm->train(m_armPanel->settings(), m_armPanel->subject())) m_armPanel->setBusy(true);
    });
    connect(m_armPanel, &widgets::ArmPanel::cancelRequested, m_arm, &ArmController::cancel);
    connect(m_armPanel, &widgets::ArmPanel::subjectChosen, this, [this](int subject) {
        if (m_arm->replay(subject)) m_armPanel->setBusy(true);
    });
    connect(m_armPanel, &widgets::ArmPanel::saveModelRequested, this, [this] {
        const QString file = QFileDialog::getSaveFileName(this, tr("Save arm models"), QString(), tr("IHMP models (*.json)"));
        if (file.isEmpty()) return;
        QString error;
        if (m_arm->saveModel(file, &error)) m_log->append(widgets::LogView::Level::Info, tr("arm: models saved to %1").arg(file));
        else m_log->append(widgets::LogView::Level::Error, tr("arm: %1").arg(error));
    });
    connect(m_armPanel, &widgets::ArmPanel::loadModelRequested, this, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("Load arm models"), QString(), tr("IHMP models (*.json)"));
        if (!file.isEmpty() && m_arm->loadModel(file, m_armPanel->subject())) m_armPanel->setBusy(true);
    });

    connect(m_arm, &ArmController::sceneOpened, m_armPanel, &widgets::ArmPanel::setSceneDisplay);
    connect(m_arm, &ArmController::playbackReady, m_armPanel, &widgets::ArmPanel::setPlayback);
    connect(m_arm, &ArmController::progress, m_armPanel,
            [this](const JobProgress& p) { m_armPanel->showProgress(p.done, p.total, p.current); });
    connect(m_arm, &ArmController::modelReady, this, [this](const QStringList& subjects, const QString& summary) {
        m_armPanel->setSettings(m_arm->trainedSettings());
        m_armPanel->setSubjects(subjects, m_armPanel->subject());
        m_armPanel->showStatus(summary);
        m_log->append(widgets::LogView::Level::Info, tr("arm: %1").arg(summary));
    });
    connect(m_arm, &ArmController::failed, this, [this](const QString& message) {
        m_armPanel->showStatus(message);
        m_log->append(widgets::LogView::Level::Warning, tr("arm: %1").arg(message));
    });
    connect(m_arm, &ArmController::finished, m_armPanel, [this] { m_armPanel->setBusy(false); });
}

}  // namespace sinergia::app
