#pragma once

#include "core/planning/motion_planner.h"
#include "core/planning/path_validator.h"
#include "core/planning/task_queries.h"

#include <cstdint>

namespace sinergia::planning {

struct TaskPlanRequest {
    PlanRequest plan;          ///< planner, parameters, seed, time limit (for the whole run)
    int threads = 0;           ///< planner threads; 0 = the machine's hardware threads
    std::uint64_t slice = 64;  ///< the rounds' horizon of samples doubles up to this, then grows by at least this (planTask)
    /// Called about every 100 ms from the first worker thread with the totals over all
    /// instances (elapsed wall time, samples, collision checks); may be empty.
    PlanProgressCallback progress;
};

struct TaskPlanResult {
    PlanResult result;   ///< status, the winner's metrics (time: wall clock of the whole run), full path
    int winner = -1;     ///< index into the queries of the instance that won (see planTask)
    int threads = 1;
    int dimension = 0;   ///< of the planning space
    int pmds = 0;        ///< 0 in the full space
    double pathInSubspace = 0.0;  ///< [%] of the path length inside B_q (0 in the full space)
    /// Over all instances, each up to where the clock of samples stops it (its first stop check
    /// past the winner's samples, or at them after the winner in query order), not what it drew
    /// ahead of that on another thread.
    std::uint64_t totalCollisionChecks = 0;
    std::uint64_t totalIterations = 0;
    /// [s] CPU time of the planner threads, summed: unlike the wall clock, not stretched when
    /// other processes share the cores (with one thread, the time the run needed).
    double cpuSeconds = 0.0;
    PathValidation validation;  ///< of the whole path c_s -> c'_s -> ... -> c'_g -> c_g
    /// The winner's connecting segments c_s -> c'_s and c'_g -> c_g are part of the path the run
    /// returns, so the run checks them as its last step and counts them: their time is in the
    /// metrics' time and in cpuSeconds, their checks in the metrics' collision checks and in
    /// totalCollisionChecks. (Query selection checked them already, as the seed's preparation
    /// of the N_c queries does; counting them again here keeps a basis far from the task's
    /// queries from looking free because most of its path is straight segments.)
    std::uint64_t connectChecks = 0;
    double connectSeconds = 0.0;       ///< [s] wall clock of that check (its CPU time is in cpuSeconds)
    double planningSeconds = 0.0;      ///< [s] wall clock of the parallel planners alone
    double planningCpuSeconds = 0.0;   ///< [s] CPU time of the planner threads alone
};

/// Plans task queries in parallel (seed 001, §III-B): one planner instance per query, their
/// seeds derived from the request's seed, racing on a clock of samples: the winner is the
/// instance that solves in the fewest samples (the first in query order among equals), and it
/// stops the others. `threads` workers share the instances (a fixed round robin) in rounds up
/// to a horizon of samples and meet at each round's end, so the same seed gives the same
/// winner, path and counts for any number of threads (a run that ends at its time limit
/// excepted). The returned path is c_s -> c'_s -> (path in the space) -> c'_g -> c_g, validated
/// end to end.
/// @throws InputError for bad planner parameters or an empty query set.
/// The seed of the planner instance of query `query` in a task plan seeded `seed`.
inline std::uint32_t taskInstanceSeed(std::uint32_t seed, int query)
{
    return seed * 1000003u + static_cast<std::uint32_t>(query) * 7919u + 1u;
}

/// How planTask picks its winner, as a bench folder's experiment.json records it (`winner`).
inline constexpr const char* kTaskWinnerRule = "fewest-samples";

TaskPlanResult planTask(const collision::CollisionWorld& world, const PlanningSpace& space, const PlannerRegistry& registry,
                        const TaskQuerySet& queries, const TaskPlanRequest& request, const StopToken& stop = {});

}  // namespace sinergia::planning
