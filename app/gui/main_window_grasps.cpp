#include "app/gui/main_window.h"

#include "app/controllers/analysis_controller.h"
#include "app/controllers/workbench.h"
#include "core/hands/allegro_hand.h"
#include "core/scene/scene.h"
#include "widgets/log_view.h"
#include "widgets/partition_panel.h"
#include "widgets/planner_panel.h"
#include "widgets/synergy_panel.h"
#include "widgets/tasks_panel.h"

// A hand-arm scene's grasps (seed 000, "Including hand movements"): the Tasks panel demonstrates
// them and shows their phases and families, the Synergies panel's sliders move the hand along
// the phase and family bases, and the Planner panel plans to the grasp goals.

namespace sinergia::app {
namespace {

/// The scene's objects when its only robot has an Allegro hand (what the grasp analysis needs), else none.
QStringList graspObjects(const scene::Scene* scene)
{
    QStringList objects;
    if (!scene || scene->robots().size() != 1) return objects;
    try {
        const hands::AllegroHand hand(*scene->robots()[0].model);
    } catch (const std::exception&) {
        return objects;
    }
    for (const auto& o : scene->objects()) objects << QString::fromStdString(o.name);
    return objects;
}

}  // namespace

void MainWindow::connectGrasps()
{
    connect(m_workbench, &Workbench::sceneChanged, this, [this] { m_tasks->setGraspObjects(graspObjects(m_workbench->scene().get())); });
    connect(m_workbench, &Workbench::graspsChanged, this, [this] { refreshGraspViews(); });
    connect(m_tasks, &widgets::TasksPanel::graspsRequested, this, [this] {
        const auto scene = m_workbench->scene();
        if (!scene || scene->robots().empty()) return;
        GraspAnalysisOptions options;
        options.robot = scene->robots()[0].name;
        options.object = m_tasks->graspObject().toStdString();
        options.seed = m_tasks->seed();
        options.operators = m_tasks->operators();
        options.repetitions = m_tasks->graspRepetitions();
        options.goalHand = m_tasks->graspContact() ? experiments::GraspHand::Contact : experiments::GraspHand::Mean;
        if (m_analysis->analyseGrasps(scene, options)) {
            m_tasks->setBusy(true);
            m_tasks->showStatus(tr("demonstrating the grasps"));
        }
    });
    connect(m_analysis, &AnalysisController::graspsAnalysed, this, [this](const GraspAnalysis& analysis) {
        m_tasks->setBusy(false);
        if (analysis.scene != m_workbench->scene()) {
            m_log->append(widgets::LogView::Level::Warning, tr("grasps: the scene changed while they were analysed; not applied"));
            return;
        }
        if (!analysis.error.isEmpty()) {
            m_log->append(widgets::LogView::Level::Warning, tr("grasps: %1").arg(analysis.error));
            m_tasks->showStatus(tr("grasps: %1").arg(analysis.error));
            return;
        }
        try {
            for (const auto& b : analysis.bases) m_workbench->addBasis(b.basis, b.demonstrations);
        } catch (const std::exception& e) {
            m_log->append(widgets::LogView::Level::Error, QString::fromUtf8(e.what()));
            return;
        }
        m_workbench->setGrasps(analysis.grasps);
        // the study's start: the runs to the grasp goals begin there
        m_workbench->setConfiguration(ConfigSlot::Start, analysis.start);
        m_log->append(widgets::LogView::Level::Info, analysis.summary);
        m_tasks->showStatus(analysis.summary);
        m_synergy->setBasisName(QString::fromUtf8(kPreGraspBasis));
        m_plannerPanel->setMultiGoal(true);
    });
}

void MainWindow::refreshGraspViews()
{
    const GraspSet& set = m_workbench->grasps();
    QStringList names, why;
    std::vector<bool> usable;
    for (const auto& g : set.goals) {
        names << QString::fromStdString(g.name);
        usable.push_back(g.valid);
        why << QString::fromStdString(g.why);
    }
    m_plannerPanel->setGoalCandidates(names, usable, why);
    m_partition->setPartition(m_workbench->partition());  // the grasp demonstrations' when the scene names none

    const nlohmann::json& p = set.phases;
    std::vector<QStringList> rows;
    for (const auto& t : p.value("types", nlohmann::json::array()))
        rows.push_back({QString::fromStdString(t.value("label", std::string())), QString::fromStdString(t.value("family", std::string())),
                        QString::number(t.value("tau", 0.0), 'f', 2), QString::number(t.value("log_likeness", 0.0), 'f', 1),
                        QString::number(t.value("samples", 0)), QString::number(t.value("q", 0))});
    QStringList families;
    for (const auto& f : p.value("families", nlohmann::json::array()))
        families << tr("%1 q = %2").arg(QString::fromStdString(f.value("name", std::string()))).arg(f.value("q", 0));
    const QString summary =
        set.empty() ? QString()
                    : tr("pre-grasp (pooled) q = %1 of %2 hand joints; grasp per family: %3; the clustering of the types' grasp bases "
                         "matches the families for %4% of the types. τ: where the pre-grasp phase ends (normalised time), ln L: the "
                         "likeness of the two phases there.")
                          .arg(p.value("pre_grasp_q", 0)).arg(p.value("hand_joints", 0)).arg(families.join(", "))
                          .arg(100.0 * p.value("clustering_agreement", 0.0), 0, 'f', 0);
    m_tasks->showGraspTable({tr("Grasp type"), tr("Family"), tr("τ"), tr("ln L"), tr("Samples"), tr("q grasp")}, rows, summary);
}

}  // namespace sinergia::app
