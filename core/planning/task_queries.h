#pragma once

#include "core/common/stop_token.h"
#include "core/scene/task_definition.h"

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace sinergia::collision {
class CollisionWorld;
}
namespace sinergia::synergy {
class SubspaceBox;
}

namespace sinergia::planning {

struct TaskQueryOptions {
    int sampled = 100;   ///< N_c: queries drawn from the task's start and goal sets
    int selected = 10;   ///< n_c: the ones planned, closest to B_q
    double maxDistance = std::numeric_limits<double>::infinity();  ///< [rad] d(c_s, B_q) + d(c_g, B_q)
    std::uint32_t seed = 1;
    /// Called after each query drawn with (drawn, N_c); may be empty.
    std::function<void(int, int)> progress;
};

/// One task query c = {c_s, c_g} and its projections onto B_q (the configurations
/// themselves when planning in the full space).
struct TaskQuery {
    Eigen::VectorXd start, goal;                  ///< c_s, c_g (full configurations)
    Eigen::VectorXd startProjected, goalProjected;  ///< c'_s, c'_g
    Eigen::VectorXd zStart, zGoal;                ///< planning-space coordinates of c'_s, c'_g
    double distance = 0.0;                        ///< d(c_s, B_q) + d(c_g, B_q) [rad]
    int index = 0;                                ///< which of the N_c samples it is
};

struct TaskQuerySet {
    std::vector<TaskQuery> queries;  ///< the selected ones, closest first (sampling order in full space)
    int sampled = 0;
    int valid = 0;   ///< with collision-free IK solutions for both hands at start and goal
    int kept = 0;    ///< also with collision-free projections and connecting segments
    int tooFar = 0;               ///< rejected: farther from B_q than maxDistance
    int projectionInCollision = 0;  ///< rejected: c'_s or c'_g outside limits or in collision
    int segmentInCollision = 0;   ///< rejected: c_s -> c'_s or c'_g -> c_g collides
    double meanDistance = 0.0;    ///< mean d(c_s, B_q) + d(c_g, B_q) of the valid queries, nearest members [rad]
};

/// Samples task queries (seed 001, §III-B): object poses drawn in the task's start and goal
/// areas move the hands of its start and goal configurations; each hand is solved with the
/// analytic UR5 IK (every solution within limits), and every combination of the two hands
/// is checked for collisions: the collision-free ones are the members of the start (goal)
/// set for that object pose. With a subspace box, c_s (c_g) is the member nearest B_q whose
/// projection c'_s (c'_g) and straight segment c_s -> c'_s (c'_g -> c_g) are collision-free
/// (at the scene's motion resolution); a query without one is rejected and counted by the
/// check its nearest member failed. The `selected` nearest queries are returned.
/// Without one (full space), the combination nearest the task's named configuration is
/// taken (its human-like elbow) and the first `selected` valid queries are returned.
/// Seeded: the same seed gives the same queries. A `stop` requested ends the sampling at the
/// next query (what was kept so far is returned; the caller sees the request).
/// @throws InputError for a free-movement task (it has no goal) or bad options.
TaskQuerySet sampleTaskQueries(const collision::CollisionWorld& world, const scene::TaskDefinition& task,
                               const synergy::SubspaceBox* box, const TaskQueryOptions& options, const StopToken& stop = {});

}  // namespace sinergia::planning
