#include "core/planning/motion_planner.h"

#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/memory.h"
#include "core/common/named_values.h"
#include "core/planning/planner_instance.h"
#include "core/planning/planner_registry.h"
#include "core/planning/planning_space.h"
#include "core/planning/synergy_guidance.h"
#include "core/scene/scene.h"

#include <chrono>

namespace sinergia::planning {

const char* planStatusName(PlanStatus status)
{
    switch (status) {
    case PlanStatus::Exact: return "exact";
    case PlanStatus::Approximate: return "approximate";
    case PlanStatus::Timeout: return "timeout";
    case PlanStatus::Cancelled: return "cancelled";
    case PlanStatus::InvalidStart: return "invalid_start";
    case PlanStatus::InvalidGoal: return "invalid_goal";
    case PlanStatus::NoQuery: return "no_query";
    case PlanStatus::InvalidPath: return "invalid";
    case PlanStatus::Error: return "error";
    }
    return "unknown";
}

PlanStatus planStatusFromName(const std::string& name)
{
    for (PlanStatus s : {PlanStatus::Exact, PlanStatus::Approximate, PlanStatus::Timeout, PlanStatus::Cancelled,
                         PlanStatus::InvalidStart, PlanStatus::InvalidGoal, PlanStatus::NoQuery, PlanStatus::InvalidPath,
                         PlanStatus::Error})
        if (name == planStatusName(s)) return s;
    throw InputError("", 0, "status", "unknown plan status '" + name + "'");
}

const char* motionCheckOrderName(MotionCheckOrder order)
{
    return order == MotionCheckOrder::InOrder ? "in-order" : "halving";
}

const char* motionCheckOrderDescription(MotionCheckOrder order)
{
    return order == MotionCheckOrder::InOrder ? "in order" : "end first, then coarse to fine";
}

MotionCheckOrder motionCheckOrderFromName(const std::string& name, const std::string& field)
{
    return valueFromName(name, {MotionCheckOrder::Halving, MotionCheckOrder::InOrder}, motionCheckOrderName, field);
}

const char* jointMetricName(JointMetric metric)
{
    return metric == JointMetric::Ranges ? "ranges" : "radians";
}

JointMetric jointMetricFromName(const std::string& name, const std::string& field)
{
    return valueFromName(name, {JointMetric::Radians, JointMetric::Ranges}, jointMetricName, field);
}

namespace {

/// A run refused before planning (its start or a goal is not valid): the status and why, at the
/// scene's motion resolution.
PlanResult refused(const collision::CollisionWorld& world, PlanStatus status, const std::string& message)
{
    PlanResult result;
    result.status = status;
    result.message = message;
    result.motionResolution = world.scene().motionResolution();
    return result;
}

}  // namespace

PlanResult planMotionToGoals(const collision::CollisionWorld& world, const PlanningSpace& space,
                             const PlannerRegistry& registry, const Eigen::VectorXd& start,
                             const std::vector<Eigen::VectorXd>& goals, const PlanRequest& request, const StopToken& stop,
                             const PlanProgressCallback& progress)
{
    if (!(request.timeLimit > 0.0)) throw InputError("", 0, "time-limit", "must be positive");
    if (goals.empty()) throw InputError("", 0, "goals", "a multi-goal query needs at least one goal");
    const ResolvedPlanner planner = registry.resolve(request.planner, request.params);
    if (std::string why = whyInvalid(world, space, start); !why.empty())
        return refused(world, PlanStatus::InvalidStart, "start " + why);
    // the valid goals, and their guidance boxes
    std::vector<Eigen::VectorXd> valid;
    std::vector<int> index;
    std::string reasons;
    for (size_t k = 0; k < goals.size(); ++k) {
        if (std::string why = whyInvalid(world, space, goals[k]); !why.empty()) {
            reasons += (reasons.empty() ? "" : "; ") + ("goal " + std::to_string(k) + " " + why);
            continue;
        }
        valid.push_back(goals[k]);
        index.push_back(int(k));
    }
    if (valid.empty()) return refused(world, PlanStatus::InvalidGoal, reasons);
    PlanRequest used = request;
    if (request.guidance && valid.size() != goals.size()) {
        auto guidance = std::make_shared<SynergyGuidance>(*request.guidance);
        guidance->goals.clear();
        for (int k : index)
            if (size_t(k) < request.guidance->goals.size()) guidance->goals.push_back(request.guidance->goals[size_t(k)]);
        used.guidance = guidance;
    }
    PlannerInstance instance(world, space, planner, start, valid, used);
    if (progress) instance.setProgress(progress);
    const StopToken limited = stop.withTimeLimit(request.timeLimit);
    resetPeakResidentMemory();
    PlanStatus status = instance.run([&limited] { return limited.stopRequested(); });
    instance.setProgress({});
    if (status != PlanStatus::Exact && stop.reason() == StopReason::Cancelled) status = PlanStatus::Cancelled;
    PlanResult result = instance.result(status, stop);
    if (status == PlanStatus::Cancelled) result.path = {};
    if (!result.path.empty()) {
        // the goal the path ends at
        const Eigen::VectorXd& end = result.path.waypoints.back();
        double best = 1e300;
        for (size_t k = 0; k < valid.size(); ++k) {
            Eigen::VectorXd q;
            space.lift(valid[k], q);
            if (const double d = (q - end).norm(); d < best) best = d, result.goalIndex = index[k];
        }
    }
    if (!reasons.empty()) result.message = "left out: " + reasons;
    return result;
}

PlanResult planMotion(const collision::CollisionWorld& world, const PlanningSpace& space,
                      const PlannerRegistry& registry, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                      const PlanRequest& request, const StopToken& stop, const PlanProgressCallback& progress)
{
    if (!(request.timeLimit > 0.0)) throw InputError("", 0, "time-limit", "must be positive");
    const ResolvedPlanner planner = registry.resolve(request.planner, request.params);  // bad input first
    if (std::string why = whyInvalid(world, space, start); !why.empty())
        return refused(world, PlanStatus::InvalidStart, "start " + why);
    if (std::string why = whyInvalid(world, space, goal); !why.empty())
        return refused(world, PlanStatus::InvalidGoal, "goal " + why);
    PlannerInstance instance(world, space, planner, start, goal, request);
    if (progress) instance.setProgress(progress);
    const StopToken limited = stop.withTimeLimit(request.timeLimit);
    instance.setAbort([limited] { return limited.stopRequested(); });
    resetPeakResidentMemory();
    // the planner stops early by what reading and freeing its trees will take afterwards (about
    // 1.5 us per checked motion: 0.15 s for the 100 000 nodes a fast planner grows in a second), so
    // that the whole call keeps the time limit (bench/bench_time_limits measures it)
    const auto begin = std::chrono::steady_clock::now();
    const double limit = request.timeLimit;
    PlanStatus status = instance.run([&limited, &instance, begin, limit] {
        if (limited.stopRequested()) return true;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        return elapsed + 1.5e-6 * double(instance.motionChecks()) >= limit;
    });
    instance.setProgress({});
    if (status != PlanStatus::Exact && stop.reason() == StopReason::Cancelled) status = PlanStatus::Cancelled;
    PlanResult result = instance.result(status, stop);
    if (status == PlanStatus::Cancelled) result.path = {};
    return result;
}

}  // namespace sinergia::planning
