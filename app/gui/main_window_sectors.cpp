// The window's view of a mobile base's annular sectors (seed 000, "Including base movements"):
// a sectors.json loaded off the GUI thread, its outlines on the floor (toggle), the sector of
// the current configuration in the status bar.

#include "app/gui/main_window.h"
#include "app/gui/vectors.h"
#include "app/controllers/job_runner.h"
#include "app/controllers/sector_overlay.h"
#include "app/controllers/workbench.h"
#include "core/planning/sector_space.h"
#include "widgets/log_view.h"
#include "widgets/scene_view.h"

#include <QAction>
#include <QActionGroup>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QWidgetAction>

namespace sinergia::app {

void MainWindow::buildSectorActions(QMenu* view)
{
    m_sectorJob = new JobRunner(this);
    m_sectorJob->setObjectName("sectorJob");
    view->addAction(tr("Load annular &sectors…"), this, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("Load annular sectors"), QString(), tr("Sector partitions (*.json)"));
        if (!file.isEmpty()) loadSectors(file);
    });
    m_showSectors = view->addAction(tr("Annular sectors on the floor"));
    m_showSectors->setObjectName("showSectors");
    m_showSectors->setCheckable(true);
    m_showSectors->setChecked(true);
    m_showSectors->setEnabled(false);
    connect(m_showSectors, &QAction::toggled, this, [this] { refreshTraces(); });
    m_planInSectors = view->addAction(tr("&Plan in the annular sectors"));
    m_planInSectors->setObjectName("planInSectors");
    m_planInSectors->setToolTip(tr("Start -> goal runs with the arms in the synergies of the sector the base is in (the basis choice is not used)"));
    m_planInSectors->setCheckable(true);
    m_planInSectors->setChecked(true);
    m_planInSectors->setEnabled(false);
    // how those runs draw from the sectors' boxes (plan --sectors --sector-draw)
    m_sectorDrawMenu = view->addMenu(tr("Sector &draw"));
    m_sectorDrawMenu->setObjectName("sectorDrawMenu");
    m_sectorDrawMenu->setEnabled(false);
    auto* draws = new QActionGroup(m_sectorDrawMenu);
    const std::pair<planning::SectorDraw, QString> choices[] = {
        {planning::SectorDraw::Demonstrations, tr("From the demonstrations (kernel density)")},
        {planning::SectorDraw::Gaussian, tr("From the sectors' fitted Gaussians")},
        {planning::SectorDraw::Uniform, tr("Uniformly over the boxes (SEED_SPECS S5.6)")}};
    QAction* demonstrations = nullptr;
    for (const auto& [draw, label] : choices) {
        QAction* action = m_sectorDrawMenu->addAction(label);
        action->setObjectName(QStringLiteral("sectorDraw_") + planning::sectorDrawName(draw));
        action->setData(int(draw));
        action->setCheckable(true);
        action->setChecked(draw == planning::SectorDraw::Demonstrations);
        draws->addAction(action);
        if (draw == planning::SectorDraw::Demonstrations) demonstrations = action;
    }
    // the kernel's width, for the demonstrations' draw only (plan --kernel-width)
    m_sectorDrawMenu->addSeparator();
    auto* widthRow = new QWidget(m_sectorDrawMenu);
    auto* widthLayout = new QHBoxLayout(widthRow);
    widthLayout->setContentsMargins(24, 2, 8, 2);
    widthLayout->addWidget(new QLabel(tr("Kernel width × Silverman's rule"), widthRow));
    m_kernelWidth = new QDoubleSpinBox(widthRow);
    m_kernelWidth->setObjectName("sectorKernelWidth");
    m_kernelWidth->setRange(0.01, planning::kMaxKernelWidth);  // as --kernel-width
    m_kernelWidth->setDecimals(2);
    m_kernelWidth->setSingleStep(0.25);
    m_kernelWidth->setValue(1.0);
    m_kernelWidth->setToolTip(tr("The width of the kernel around each demonstrated point, times Silverman's rule (--kernel-width)"));
    widthLayout->addWidget(m_kernelWidth);
    auto* widthAction = new QWidgetAction(m_sectorDrawMenu);
    widthAction->setDefaultWidget(widthRow);
    m_sectorDrawMenu->addAction(widthAction);
    connect(demonstrations, &QAction::toggled, m_kernelWidth, &QWidget::setEnabled);
}

double MainWindow::sectorKernelWidth() const { return m_kernelWidth->value(); }

planning::SectorDraw MainWindow::sectorDraw() const
{
    for (const QAction* action : m_sectorDrawMenu->actions())
        if (action->isChecked()) return planning::SectorDraw(action->data().toInt());
    return planning::SectorDraw::Demonstrations;
}

std::shared_ptr<const synergy::SectorPartition> MainWindow::planningSectors() const
{
    if (!m_sectors || !m_planInSectors->isChecked()) return nullptr;
    return m_sectors->partition;
}

bool MainWindow::loadSectors(const QString& file)
{
    auto loaded = std::make_shared<SectorOverlay>();
    auto error = std::make_shared<QString>();
    const std::string path = file.toStdString();
    return m_sectorJob->start(
        [loaded, error, path](const StopToken&, const JobRunner::Report&) {
            try {
                *loaded = loadSectorOverlay(path);
            } catch (const std::exception& e) {
                *error = QString::fromUtf8(e.what());
            }
        },
        [this, loaded, error, file] {
            if (!error->isEmpty()) {
                m_log->append(widgets::LogView::Level::Error, *error);
                return;
            }
            m_sectors = loaded;
            m_showSectors->setEnabled(true);
            m_planInSectors->setEnabled(true);
            m_sectorDrawMenu->setEnabled(true);
            m_log->append(widgets::LogView::Level::Info,
                          tr("%1 annular sectors from %2").arg(loaded->outlines.size()).arg(file));
            refreshTraces();
            updateSectorStatus();
        });
}

void MainWindow::refreshTraces()
{
    std::vector<widgets::ViewTrace> traces = m_preview->traces;
    if (m_sectors && m_showSectors->isChecked()) traces.insert(traces.end(), m_sectors->outlines.begin(), m_sectors->outlines.end());
    m_view->setTraces(std::move(traces));
}

void MainWindow::updateSectorStatus()
{
    if (!m_sectors || !m_workbench->scene()) {
        m_sectorLabel->clear();
        return;
    }
    m_sectorLabel->setText(sectorStatus(*m_sectors, *m_workbench->scene(), toStd(m_workbench->configuration(ConfigSlot::Current))));
}

}  // namespace sinergia::app
