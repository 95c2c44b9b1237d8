#pragma once

#include "core/common/stop_token.h"
#include "core/planning/joint_path.h"

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

namespace sinergia::synergy {
struct VelocityPartition;
}
namespace sinergia::collision {
class CollisionWorld;
}

namespace sinergia::planning {

class PlannerRegistry;
class PlanningSpace;
struct ResolvedPlanner;

/// How a planning run ended. Expected outcomes are statuses, never exceptions.
enum class PlanStatus {
    Exact,
    Approximate,
    Timeout,
    Cancelled,
    InvalidStart,
    InvalidGoal,
    NoQuery,      ///< a task run: no sampled query survived (collision-free, near the subspace)
    InvalidPath,  ///< solved, but the whole path fails validation (a connecting segment collides)
    Error,        ///< the run could not be made (bad input in a window's job); the message says why
};
/// "exact", "approximate", "timeout", "cancelled", "invalid_start", "invalid_goal", "no_query",
/// "invalid", "error".
const char* planStatusName(PlanStatus status);
/// The status of a name planStatusName gives. @throws InputError for any other text.
PlanStatus planStatusFromName(const std::string& name);

struct SynergyGuidance;

/// The distance a planner measures between two states: its nearest neighbours, and how far one
/// extension goes (`range`). Motions are checked at the scene's resolution in radians either way.
enum class JointMetric {
    Radians,  ///< Euclidean over the space's coordinates (rad)
    /// Euclidean over the coordinates each divided by its range (upper - lower bound): every
    /// coordinate counts as a unit interval, so a UR5 joint (2 pi) weighs less per radian than
    /// an Allegro finger joint (about 1.5 rad). `range` is then a fraction of those intervals.
    /// Every use of the space's distance follows: RRT*'s and BiTRRT's costs and the path
    /// simplifier's shortening are weighted lengths too; OMPL's samplers near a state (EST, SBL,
    /// KPIECE1) still draw within a box of that distance in the coordinates' own units.
    /// (Kautham samples its controls in [0, 1] but measures distances in the joints' own units,
    /// with per-link weights of 1 by default: Radians.)
    Ranges,
};
/// "radians", "ranges".
const char* jointMetricName(JointMetric metric);
/// @throws InputError (field `field`) for any other name.
JointMetric jointMetricFromName(const std::string& name, const std::string& field);

/// The order in which a motion's states are checked at the motion resolution. The answer is the
/// same either way, so are the plans; the checks a blocked motion costs are not.
enum class MotionCheckOrder {
    Halving,  ///< the end, then coarse to fine: every 2^k-th state, k from the largest down (OMPL's midpoints, in spirit)
    InOrder,  ///< from the start along the motion (this project's before 2026-12-24: older figures)
};
/// "halving", "in-order".
const char* motionCheckOrderName(MotionCheckOrder order);
/// For reports: "end first, then coarse to fine", "in order".
const char* motionCheckOrderDescription(MotionCheckOrder order);
/// @throws InputError (field `field`) for any other name.
MotionCheckOrder motionCheckOrderFromName(const std::string& name, const std::string& field);

struct PlanRequest {
    std::string planner = "RRTConnect";
    std::map<std::string, std::string> params;  ///< as given by the user, checked by the registry
    std::uint32_t seed = 1;                     ///< same seed, same path (single thread)
    double timeLimit = 10.0;                    ///< [s] of planning (simplification not included)
    bool simplify = false;                      ///< shortcut the path after planning
    double simplifyTimeLimit = 1.0;             ///< [s]
    /// How motions are checked (a planner that asks for the last free state gets the states in
    /// order whatever this says).
    MotionCheckOrder motionOrder = MotionCheckOrder::Halving;
    JointMetric metric = JointMetric::Radians;
    /// The synergies a SynergyRRTConnect steers along (one box for the start tree, one per goal);
    /// other planners ignore it. nullptr: none.
    std::shared_ptr<const SynergyGuidance> guidance;
    /// The velocity partition whose vector field the FOS planners follow (FOSRRTstar minimises its
    /// upstream criterion, VFRRT steers along it; PlannerInfo::field); other planners ignore it.
    std::shared_ptr<const synergy::VelocityPartition> synergyField;
};

/// Metrics of one run, as the seeds define them.
struct PlanMetrics {
    double timeSeconds = 0.0;        ///< planning wall time
    std::uint64_t iterations = 0;    ///< random samples the planner drew
    std::uint64_t treeNodes = 0;     ///< vertices of the planner's trees or roadmap
    std::uint64_t collisionChecks = 0;  ///< configurations checked (planning only)
    std::uint64_t motionChecks = 0;  ///< segments (tree extensions) checked
    double validSegments = 0.0;      ///< [%] of checked segments that were collision-free
    /// States the planner tested itself, outside a motion check, and found invalid. For the
    /// RRT-Connects these are extensions refused by their end before their motion is checked
    /// (OMPL's RRTConnect does so on its goal tree): local motions that failed, not segments.
    /// In a space that steers (SectorSpace), also the steps its projection takes back to where
    /// they began (no motion to check).
    std::uint64_t refusedEnds = 0;
    /// [%] of attempted local motions that were free: free segments / (checked segments +
    /// refusedEnds). For planners that test their random samples (PRM), refusedEnds are samples
    /// and this rate means little; validSegments is the segments' rate.
    double validMotions = 0.0;
    /// Segments between two regions of the space (PlanningSpace::region: the annular sectors
    /// of a SectorSpace), of those checked: their count, how many were free, and the
    /// configurations they checked; 0 in a space of one region.
    std::uint64_t regionChangeMotions = 0;
    std::uint64_t regionChangeValidMotions = 0;
    std::uint64_t regionChangeChecks = 0;
    double lengthRad = 0.0;          ///< sum of absolute joint displacements along the path
    double peakMemoryMb = 0.0;       ///< peak resident memory of the process during the run
    double simplifySeconds = 0.0;    ///< path simplification wall time (not in timeSeconds)
    std::uint64_t simplifyChecks = 0;  ///< configurations checked while simplifying
    double lengthBeforeSimplifyRad = 0.0;
};

/// Live figures of a run, reported from the planning thread about every 100 ms.
struct PlanProgress {
    double elapsedSeconds = 0.0;
    std::uint64_t iterations = 0;
    std::uint64_t collisionChecks = 0;
    std::uint64_t validMotions = 0;  ///< collision-free extensions so far: the tree's growth for tree planners
};
using PlanProgressCallback = std::function<void(const PlanProgress&)>;

struct PlanResult {
    PlanStatus status = PlanStatus::Timeout;
    std::string message;                     ///< why, for invalid start/goal
    PlanMetrics metrics;
    JointPath path;                          ///< empty unless exact or approximate
    std::map<std::string, std::string> usedParams;  ///< the planner's parameters as it ran
    double motionResolution = 0.0;           ///< [rad] used for motion checks
    int goalIndex = -1;                      ///< a multi-goal run: the goal the path ends at (index into the goals given)

    bool solved() const { return status == PlanStatus::Exact; }
};

/// Plans from `start` to `goal` (coordinates of `space`) with a registry planner.
/// Validity is joint limits plus collisions; motions are checked every
/// `world.scene().motionResolution()` of the largest joint change.
/// Thread-safe: each call uses its own collision contexts.
/// @throws InputError for an unknown planner or bad parameter (bad input, not an outcome).
PlanResult planMotion(const collision::CollisionWorld& world, const PlanningSpace& space,
                      const PlannerRegistry& registry, const Eigen::VectorXd& start,
                      const Eigen::VectorXd& goal, const PlanRequest& request,
                      const StopToken& stop = {}, const PlanProgressCallback& progress = {});

/// The same from `start` to any of `goals` (a multi-goal query: OMPL's GoalStates; the path ends
/// at the goal reached, PlanResult::goalIndex). The status is InvalidGoal only when every goal is
/// invalid; invalid goals are left out (and their guidance boxes with them).
PlanResult planMotionToGoals(const collision::CollisionWorld& world, const PlanningSpace& space,
                             const PlannerRegistry& registry, const Eigen::VectorXd& start,
                             const std::vector<Eigen::VectorXd>& goals, const PlanRequest& request,
                             const StopToken& stop = {}, const PlanProgressCallback& progress = {});

}  // namespace sinergia::planning
