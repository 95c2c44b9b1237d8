#pragma once

#include "app/controllers/plan_run.h"
#include "core/common/stop_token.h"
#include "core/synergy/synergy_basis.h"

#include <Eigen/Core>
#include <QObject>

#include <atomic>
#include <memory>
#include <optional>

class QThread;
class QTimer;

namespace sinergia::scene {
class Scene;
}
namespace sinergia::synergy {
struct VelocityPartition;
}
namespace sinergia::planning {
class PlannerRegistry;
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
};

/// Runs one planning job at a time off the GUI thread; reports progress every 100 ms; Cancel
/// stops the planner through its stop token. Results come back by value on the GUI thread.
class PlanController : public QObject {
    Q_OBJECT
public:
    explicit PlanController(const planning::PlannerRegistry& registry, QObject* parent = nullptr);
    ~PlanController() override;  ///< cancels a running job and waits for it

    /// Starts the job; false (nothing started) while another one runs.
    bool start(PlanJob job);
    void cancel();
    bool running() const { return m_thread != nullptr; }

    /// The work itself, on the calling thread (the controller's thread calls it; tests may too).
    static PlanRun run(const PlanJob& job, const planning::PlannerRegistry& registry, const StopToken& stop,
                       const std::function<void(double, std::uint64_t, std::uint64_t, std::uint64_t)>& progress = {});

signals:
    void started();
    /// Elapsed [s], samples drawn, tree growth (valid extensions), collision checks (0 when unknown).
    void progress(double elapsedSeconds, quint64 iterations, quint64 treeGrowth, quint64 collisionChecks);
    void finished(const sinergia::app::PlanRun& run);

private:
    const planning::PlannerRegistry& m_registry;
    QThread* m_thread = nullptr;
    QTimer* m_timer = nullptr;
    std::unique_ptr<StopSource> m_stop;
    struct Live {
        std::atomic<double> elapsed{0.0};
        std::atomic<std::uint64_t> iterations{0}, tree{0}, checks{0};
    };
    std::shared_ptr<Live> m_live;
    qint64 m_startedMs = 0;
};

}  // namespace sinergia::app

Q_DECLARE_METATYPE(sinergia::app::PlanRun)
