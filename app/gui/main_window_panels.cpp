#include "app/gui/main_window.h"

#include "app/gui/vectors.h"
#include "app/controllers/analysis_controller.h"
#include "app/controllers/hand_ik.h"
#include "app/controllers/workbench.h"
#include "core/geometry/pose.h"
#include "core/scene/scene.h"
#include "widgets/ik_panel.h"
#include "widgets/joint_panel.h"
#include "widgets/log_view.h"
#include "widgets/planner_panel.h"
#include "widgets/plot_widget.h"
#include "widgets/plots/synergy_plots.h"
#include "widgets/synergy_panel.h"
#include "widgets/tasks_panel.h"

#include <QCheckBox>
#include <QDialog>
#include <QFileDialog>
#include <QHBoxLayout>

// The analytics and kinematics panels' connections: tasks and bases, the synergy panel, the
// likeness heatmap and task map, and the IK panel.

namespace sinergia::app {
void MainWindow::connectAnalysis()
{
    connect(m_tasks, &widgets::TasksPanel::computeRequested, this, [this](const QStringList& tasks) {
        if (m_analysis->computeBases(m_workbench->scene(), tasks, m_tasks->seed(), m_tasks->operators(), m_tasks->executions()))
            m_tasks->setBusy(true);
    });
    connect(m_tasks, &widgets::TasksPanel::openBasesRequested, this, [this] {
        const QStringList files = QFileDialog::getOpenFileNames(this, tr("Open synergy bases"), QString(), tr("Basis (*.json)"));
        if (!files.isEmpty() && m_analysis->loadBases(files)) m_tasks->setBusy(true);
    });
    connect(m_tasks, &widgets::TasksPanel::importRequested, this, [this] {
        const QStringList files = QFileDialog::getOpenFileNames(this, tr("Import demonstrations"), QString(),
                                                                tr("Recordings, joint tables and motion capture (*.csv *.bvh)"));
        if (!files.isEmpty() && m_analysis->importRecordings(m_workbench->scene(), files)) m_tasks->setBusy(true);
    });
    connect(m_tasks, &widgets::TasksPanel::cancelRequested, m_analysis, &AnalysisController::cancel);
    connect(m_analysis, &AnalysisController::progress, this,
            [this](const JobProgress& p) { m_tasks->showProgress(p.done, p.total, p.current); });
    connect(m_analysis, &AnalysisController::finished, this,
            [this](const std::vector<BasisSource>& bases, const QStringList& errors) {
                m_tasks->setBusy(false);
                QStringList added;
                for (const auto& b : bases) {
                    if (!b.summary.isEmpty()) m_log->append(widgets::LogView::Level::Info, b.summary);
                    try {
                        m_workbench->addBasis(b.basis, b.demonstrations);
                        added << QString::fromStdString(b.basis.name);
                    } catch (const std::exception& e) {
                        m_log->append(widgets::LogView::Level::Error, QString::fromUtf8(e.what()));
                    }
                }
                for (const QString& e : errors) m_log->append(widgets::LogView::Level::Warning, e);
                m_tasks->showStatus(tr("bases: %1").arg(added.join(", ")));
                if (!added.isEmpty()) m_synergy->setBasisName(added.back());
            });
    connect(m_synergy, &widgets::SynergyPanel::basisChosen, this, [this](const QString& name) {
        m_synergy->showBasis(m_workbench->basis(name.toStdString()));
    });
    connect(m_synergy, &widgets::SynergyPanel::coordinatesEdited, this, [this](const std::vector<double>& z) {
        m_workbench->moveInSubspace(m_synergy->basisName().toStdString(), toEigen(z));
    });
    connect(m_heatmap, &widgets::PlotWidget::clicked, this, [this](QPointF position, QSize size) {
        const auto& likeness = m_workbench->likeness();
        if (!likeness) return;
        const auto [row, column] = plots::heatmapCellAt(size, int(likeness->tasks.size()), position);
        if (row < 0) return;
        const synergy::SynergyBasis* a = m_workbench->basis(likeness->tasks[size_t(row)]);
        const synergy::SynergyBasis* b = m_workbench->basis(likeness->tasks[size_t(column)]);
        if (!a || !b) return;
        auto* dialog = new QDialog(this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->setObjectName("basesSideBySide");
        dialog->setWindowTitle(tr("%1 and %2: L = %3").arg(QString::fromStdString(a->name), QString::fromStdString(b->name))
                                   .arg(likeness->values(row, column), 0, 'g', 4));
        auto* layout = new QHBoxLayout(dialog);
        for (const synergy::SynergyBasis* basis : {a, b}) {
            auto* plot = new widgets::PlotWidget;
            plot->setPainter([copy = *basis](QPaintDevice& d) { plots::paintVarianceSpectrum(d, copy); });
            plot->setMinimumSize(480, 320);
            layout->addWidget(plot);
        }
        dialog->show();
    });
}

void MainWindow::refreshSynergyViews()
{
    QStringList names;
    QStringList whole;  // planning subspaces: the bases over all the scene's joints
    for (const auto& b : m_workbench->bases()) {
        names << QString::fromStdString(b.name);
        if (m_workbench->scene() && b.jointNames == m_workbench->scene()->jointNames()) whole << QString::fromStdString(b.name);
    }
    m_synergy->setBasisNames(names);
    m_synergy->showBasis(m_workbench->basis(m_synergy->basisName().toStdString()));
    m_plannerPanel->setBases(whole);
    const auto& likeness = m_workbench->likeness();
    if (likeness) m_heatmap->setPainter([copy = *likeness](QPaintDevice& d) { plots::paintLikenessHeatmap(d, copy); });
    else m_heatmap->setPainter({});
    if (const auto& map = m_workbench->taskMap())
        m_taskMap->setPainter([map = *map, threeD = m_taskMap3d](QPaintDevice& d) {
            if (threeD->isChecked()) plots::paintTaskMap3d(d, map);
            else plots::paintTaskMap(d, map);
        });
    else m_taskMap->setPainter({});
}

void MainWindow::connectKinematics()
{
    connect(m_ik, &widgets::IkPanel::fromCurrentRequested, this, [this](int robot) {
        const auto scene = m_workbench->scene();
        if (!scene || robot < 0) return;
        const Eigen::Isometry3d pose = handPose(*scene, robot, m_workbench->configuration(ConfigSlot(m_joints->slot())));
        const Eigen::Vector3d rpy = geometry::rpyFromRotation(pose.linear());
        m_ik->setTarget({pose.translation().x(), pose.translation().y(), pose.translation().z(), rpy.x(), rpy.y(), rpy.z()});
    });
    connect(m_ik, &widgets::IkPanel::solveRequested, this, [this](int robot, const std::array<double, 6>& t) {
        if (!m_workbench->world() || robot < 0) return;
        const Eigen::VectorXd current = m_workbench->configuration(ConfigSlot(m_joints->slot()));
        try {
            m_ikSolutions = handIkSolutions(*m_workbench->world(), robot,
                                            geometry::poseFromXyzRpy({t[0], t[1], t[2]}, {t[3], t[4], t[5]}), current);
        } catch (const std::exception& e) {
            m_ikSolutions.clear();
            m_log->append(widgets::LogView::Level::Error, QString::fromUtf8(e.what()));
        }
        QStringList labels;
        std::vector<bool> usable;
        for (size_t i = 0; i < m_ikSolutions.size(); ++i) {
            const HandIkSolution& s = m_ikSolutions[i];
            const QString state = !s.withinLimits ? tr("outside the joint limits")
                                  : s.collisionFree ? tr("collision-free")
                                                    : tr("in collision (%1)").arg(QString::fromStdString(s.collision));
            labels << tr("#%1  %2, %3 rad away").arg(i + 1).arg(state).arg((s.q - current).norm(), 0, 'f', 2);
            usable.push_back(s.withinLimits);
        }
        m_ik->setSolutions(labels, usable);
    });
    connect(m_ik, &widgets::IkPanel::solutionChosen, this, [this](int index) {
        if (index >= 0 && size_t(index) < m_ikSolutions.size())
            m_workbench->setConfiguration(ConfigSlot(m_joints->slot()), m_ikSolutions[size_t(index)].q);
    });
}

}  // namespace sinergia::app
