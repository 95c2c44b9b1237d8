#include "app/gui/main_window.h"

#include "app/gui/vectors.h"
#include "app/controllers/plan_controller.h"
#include "app/controllers/run_export.h"
#include "app/controllers/workbench.h"
#include "core/common/error.h"
#include "core/scene/scene.h"
#include "widgets/animation_bar.h"
#include "widgets/log_view.h"
#include "widgets/partition_panel.h"
#include "widgets/planner_panel.h"
#include "widgets/plot_widget.h"
#include "widgets/plots/partition_plot.h"
#include "widgets/plots/path_plot.h"
#include "widgets/scene_view.h"

#include <QFileDialog>

// Planning runs in the window: starting one from the planner panel, showing a run (traces,
// animation, joint plot, velocity partition) and exporting it.

namespace sinergia::app {

void MainWindow::connectPlanning()
{
    connect(m_plannerPanel, &widgets::PlannerPanel::runRequested, this, [this] { startRun(); });
    connect(m_plannerPanel, &widgets::PlannerPanel::cancelRequested, m_plan, &PlanController::cancel);
    connect(m_plan, &PlanController::started, this, [this] { m_plannerPanel->setRunning(true); });
    connect(m_plan, &PlanController::progress, this, [this](const JobProgress& p) {
        m_plannerPanel->showProgress(p.elapsedSeconds, p.samples, p.treeGrowth, p.collisionChecks);
    });
    connect(m_plan, &PlanController::finished, this, [this](const PlanRun& run) {
        m_plannerPanel->setRunning(false);
        m_plannerPanel->showStatus(tr("%1 in %2 s").arg(QString::fromUtf8(planning::planStatusName(run.status))).arg(run.metrics.value("time_s", 0.0), 0, 'f', 3));
        m_workbench->addRun(run);
    });
}

void MainWindow::startRun()
{
    if (!m_workbench->scene() || m_plan->running()) return;
    PlanJob job;
    job.scene = m_workbench->scene();
    job.settings.planner = m_plannerPanel->planner();
    job.settings.params = m_plannerPanel->params();
    job.settings.seed = m_plannerPanel->seed();
    job.settings.timeLimit = m_plannerPanel->timeLimit();
    job.settings.simplify = m_plannerPanel->simplify();
    job.settings.motionOrder = m_plannerPanel->motionOrder();
    job.settings.metric = m_plannerPanel->metric();
    job.settings.threads = m_plannerPanel->threads();
    job.settings.task = m_plannerPanel->task();
    job.settings.queries = m_plannerPanel->queries();
    job.settings.select = m_plannerPanel->select();
    job.settings.basis = !job.settings.task.empty() && m_plannerPanel->mostAlike() ? kMostAlike : m_plannerPanel->basis();
    if (const auto* basis = m_workbench->basis(job.settings.basis)) job.basis = *basis;
    if (job.settings.basis == kMostAlike)
        for (const auto& b : m_workbench->bases())
            if (b.jointNames == job.scene->jointNames()) job.library.push_back(b);  // not the hand's bases
    job.start = m_workbench->configuration(ConfigSlot::Start);
    job.goal = m_workbench->configuration(ConfigSlot::Goal);
    job.partition = m_workbench->partition();
    if (job.settings.task.empty()) job.sectors = planningSectors();
    job.sectorDraw = sectorDraw();
    job.sectorKernelWidth = sectorKernelWidth();
    job.settings.guidance = m_plannerPanel->guidance();
    if (m_plannerPanel->multiGoal()) {
        // start -> any of the checked grasp goals, guided along the session's hand synergies
        job.settings.task.clear();
        job.settings.basis.clear();
        job.basis.reset();
        job.sectors.reset();
        job.settings.goals = m_plannerPanel->goals();
        const GraspSet& set = m_workbench->grasps();
        for (const std::string& name : job.settings.goals)
            if (const GoalCandidate* g = set.goal(name)) job.goals.push_back(g->q);
        if (job.goals.empty()) {
            m_log->append(widgets::LogView::Level::Warning, tr("check at least one grasp goal"));
            return;
        }
        if (job.settings.planner == "SynergyRRTConnect" && job.settings.guidance != "none") {
            try {
                job.guidance = graspGuidance(set, job.settings.goals, job.settings.guidance == "mismatched", m_workbench->bases(),
                                             job.scene->jointNames());
            } catch (const std::exception& e) {
                m_log->append(widgets::LogView::Level::Error, QString::fromUtf8(e.what()));
                return;
            }
        }
    }
    m_workbench->planSettings() = job.settings;
    m_plan->start(std::move(job));
}

void MainWindow::showRun(int id)
{
    const PlanRun* run = m_workbench->run(id);
    if (!run || !m_workbench->scene()) return;
    m_shownRun = id;
    try {
        m_preview = std::make_shared<const PathPreview>(makePathPreview(*m_workbench->scene(), *run));
    } catch (const std::exception& e) {
        m_log->append(widgets::LogView::Level::Error, QString::fromUtf8(e.what()));
        m_preview = std::make_shared<const PathPreview>();
    }
    refreshTraces();
    m_animation->setDuration(m_preview->timed.duration(), 0.1);
    std::vector<std::vector<double>> configurations;
    for (const auto& q : run->path.waypoints) configurations.push_back(toStd(q));
    m_partition->setPath(std::move(configurations), run->eta);
    m_legend->setVisible(!run->eta.empty());
    if (!run->eta.empty())
        m_legend->setPainter([caption = tr("run %1: Q_P = %2; hand traces coloured by η per segment").arg(id).arg(run->humanLikeness, 0, 'f', 3)](
                                 QPaintDevice& d) { plots::paintEtaLegend(d, caption); });
}

bool MainWindow::exportShownRun(const QString& file, const QString& format, QString* message, const QString& arm)
{
    const PlanRun* run = m_workbench->run(m_shownRun);
    try {
        if (!run) throw InputError("", 0, "run", "select a solved run first");
        const nlohmann::json report = exportRun(*m_workbench, *run, file.toStdString(), format.toStdString(), arm.toStdString());
        const bool free = report.value("collision_free", true);
        if (message)
            *message = free ? QString::fromStdString(report.dump())
                            : tr("%1 not written: the timed trajectory collides at sample %2 (t = %3 s: %4); the trapezoidal "
                                 "timing stays on the path's segments")
                                  .arg(file)
                                  .arg(QString::fromStdString(report["collision"]["sample"].dump()))
                                  .arg(report["collision"]["time_s"].get<double>(), 0, 'f', 3)
                                  .arg(QString::fromStdString(report["collision"]["reason"].get<std::string>()));
        return free;
    } catch (const std::exception& e) {
        if (message) *message = QString::fromUtf8(e.what());
        return false;
    }
}

void MainWindow::exportDialog()
{
    if (!m_workbench->scene()) return;
    QStringList filters = {tr("Trajectory JSON (*.json)"), tr("Trajectory CSV (*.csv)"), tr("ROS JointTrajectory YAML, all joints (*.yaml)")};
    QStringList robots;
    for (const auto& r : m_workbench->scene()->robots()) robots << QString::fromStdString(r.name);
    for (const QString& r : robots) filters << tr("ROS JointTrajectory YAML, %1 (*.yaml)").arg(r) << tr("URScript, %1 (*.script)").arg(r);
    QString chosen;
    const QString file = QFileDialog::getSaveFileName(this, tr("Export path"), QString(), filters.join(";;"), &chosen);
    if (file.isEmpty()) return;
    const QString format = chosen.contains("CSV") ? "csv" : chosen.contains("ROS") ? "ros-yaml" : chosen.contains("URScript") ? "urscript" : "json";
    QString arm;
    for (const QString& r : robots)
        if (chosen.contains(", " + r + " (")) arm = r;
    QString message;
    const bool ok = exportShownRun(file, format, &message, arm);
    m_log->append(ok ? widgets::LogView::Level::Info : widgets::LogView::Level::Warning, tr("export: %1").arg(message));
}

}  // namespace sinergia::app
