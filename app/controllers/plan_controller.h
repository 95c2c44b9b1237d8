#pragma once

#include "app/controllers/job_runner.h"
#include "app/controllers/plan_run.h"
#include "core/common/stop_token.h"
#include "core/planning/sector_space.h"
#include "core/synergy/synergy_basis.h"

#include <Eigen/Core>
#include <QObject>

#include <functional>
#include <memory>
#include <optional>

namespace sinergia::scene {
class Scene;
}
namespace sinergia::synergy {
struct VelocityPartition;
struct SectorPartition;
}
namespace sinergia::planning {
class PlannerRegistry;
struct SynergyGuidance;
}

namespace sinergia::app {

/// An immutable snapshot of what one run needs.
struct PlanJob {
    std::shared_ptr<const scene::Scene> scene;
    PlanSettings settings;
    Eigen::VectorXd start, goal;                  ///< point-to-point runs
    std::optional<synergy::SynergyBasis> basis;   ///< the subspace to plan in, if any
    std::vector<synergy::SynergyBasis> library;   ///< every session basis (for kMostAlike)
    std::shared_ptr<const synergy::VelocityPartition> partition;  ///< for Q_P, may be null
    /// A mobile base's annular sectors: point-to-point runs plan with the arms in the B_p of
    /// the sector the base is in (seed 000, "Including base movements"); null: not
    std::shared_ptr<const synergy::SectorPartition> sectors;
    /// How the sectors' boxes are drawn from (View > Sector draw; `--sector-draw`)
    planning::SectorDraw sectorDraw = planning::SectorDraw::Demonstrations;
    /// The demonstrations' kernel, times Silverman's rule (`--kernel-width`)
    double sectorKernelWidth = 1.0;
    /// Multi-goal runs (settings.goals): the goals' configurations and SynergyRRTConnect's guidance (may be null).
    std::vector<Eigen::VectorXd> goals;
    std::shared_ptr<const planning::SynergyGuidance> guidance;
};

/// Runs one planning job at a time off the GUI thread (through the core's one planning entry
/// point, experiments::runPlanQuery); reports progress every 100 ms; Cancel stops the planner
/// through its stop token. Results come back by value on the GUI thread.
class PlanController : public QObject {
    Q_OBJECT
public:
    explicit PlanController(const planning::PlannerRegistry& registry, QObject* parent = nullptr);

    /// Starts the job; false (nothing started) while another one runs.
    bool start(PlanJob job);
    void cancel() { m_runner.cancel(); }
    bool running() const { return m_runner.running(); }

    /// The work itself, on the calling thread (the controller's thread calls it; tests may too).
    static PlanRun run(const PlanJob& job, const planning::PlannerRegistry& registry, const StopToken& stop,
                       const JobRunner::Report& report = {});

signals:
    void started();
    void progress(const sinergia::app::JobProgress& progress);
    void finished(const sinergia::app::PlanRun& run);

private:
    const planning::PlannerRegistry& m_registry;
    JobRunner m_runner;
};

}  // namespace sinergia::app

Q_DECLARE_METATYPE(sinergia::app::PlanRun)
