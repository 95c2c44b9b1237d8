#pragma once

#include "core/planning/motion_planner.h"
#include "core/planning/planner_registry.h"

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sinergia::planning {

/// One OMPL planner set up for one query of one space, that can be run in slices: run()
/// grows its trees until a solution or until `stopWhen` says so, and a later run()
/// continues where it stopped. Seeded at construction; not thread-safe (one thread at a
/// time may run it, any thread may build it).
class PlannerInstance {
public:
    /// `planner` from PlannerRegistry::resolve for `request`'s planner and parameters. The
    /// counters (samples, checks) start at zero once the planner is set up: they count what
    /// solving draws and checks, not OMPL's set-up.
    /// @throws InputError for a parameter the planner rejects.
    PlannerInstance(const collision::CollisionWorld& world, const PlanningSpace& space, const ResolvedPlanner& planner,
                    const Eigen::VectorXd& start, const Eigen::VectorXd& goal, const PlanRequest& request);
    /// A multi-goal query: the goal region is every state of `goals` (OMPL's GoalStates); a
    /// SynergyRRTConnect is given request.guidance.
    PlannerInstance(const collision::CollisionWorld& world, const PlanningSpace& space, const ResolvedPlanner& planner,
                    const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& goals, const PlanRequest& request);
    ~PlannerInstance();
    PlannerInstance(const PlannerInstance&) = delete;
    PlannerInstance& operator=(const PlannerInstance&) = delete;

    /// Plans until an exact solution or `stopWhen()` returns true. Returns the planner's
    /// status of this slice (Exact, Approximate or Timeout).
    PlanStatus run(const std::function<bool()>& stopWhen);
    bool solved() const;
    /// Random samples drawn so far (the planner's iterations).
    std::uint64_t iterations() const;
    /// Configurations checked so far.
    std::uint64_t collisionChecks() const;
    /// Motions (tree extensions, roadmap edges) checked so far: about the size of the trees.
    std::uint64_t motionChecks() const;
    void setProgress(PlanProgressCallback progress);
    /// Builds the calling thread's collision context before run() is timed. The constructor
    /// does it for the thread that constructs; a thread that runs the instance without calling
    /// it builds its context in its first check, within the run's time.
    void prepareThread() const;
    /// The run's hard stop (deadline, cancel, another instance's solution), asked inside long
    /// motion checks while run() plans; unlike run()'s `stopWhen` it must not include slice ends.
    void setAbort(std::function<bool()> abort);

    /// Metrics, used parameters and the path (lifted to the full configuration; shortcut when
    /// the request asked for it and the solution is exact, and kept only when shortcutting did
    /// not lengthen it). `status` is the caller's verdict. Repeatable: the stored solution is
    /// not changed.
    PlanResult result(PlanStatus status, const StopToken& stop) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// Why a configuration (space coordinates) cannot start or end a path, or "" when it can.
std::string whyInvalid(const collision::CollisionWorld& world, const PlanningSpace& space, const Eigen::VectorXd& z);

}  // namespace sinergia::planning
