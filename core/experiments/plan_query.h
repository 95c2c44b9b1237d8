#pragma once

#include "core/experiments/new_task.h"
#include "core/planning/motion_planner.h"
#include "core/planning/sector_space.h"
#include "core/planning/task_planner.h"
#include "core/planning/task_queries.h"
#include "core/synergy/human_likeness.h"
#include "core/synergy/sector_partition.h"

#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::experiments {

/// What a user asks a planning run to do: one type for every front end (`sinergia-cli plan`
/// and `plan-new-task`, the window's planner panel, `bench`, `reproduce`). Bases are borrowed:
/// they outlive the call.
struct PlanQuery {
    enum class Kind {
        PointToPoint,  ///< start -> goal, in the full space, in B_q of `basis` or in the sectors' B_p
        Task,          ///< the task's queries (seed 001 §III-B), in the full space or in B_q of `basis`
        NewTask,       ///< seed 001 §VI-B: the task with `free`, then with the most alike basis of `library`
        MultiGoal,     ///< start -> any of `goals`, in the full space (seed 000's grasps; plan.guidance for SynergyRRTConnect)
    };
    Kind kind = Kind::PointToPoint;
    Eigen::VectorXd start, goal;                    ///< PointToPoint: scene configurations [rad]
    std::vector<Eigen::VectorXd> goals;             ///< MultiGoal: scene configurations [rad]
    std::string task;                               ///< Task, NewTask: a task of the scene
    const synergy::SynergyBasis* basis = nullptr;   ///< plan in its B_q; nullptr: the full joint space
    /// PointToPoint for a mobile base: plan in the sector synergy space of this annular-sector
    /// partition (planning::SectorSpace: the arms in the synergies of the sector the base is in), from
    /// the start's projection to the goal's, joined by straight segments (an end whose projection
    /// or segment collides roots its tree itself: metrics start_snapped, goal_snapped). Takes
    /// precedence over `basis`.
    const synergy::SectorPartition* sectors = nullptr;
    /// How `sectors`' boxes are drawn from
    planning::SectorDraw sectorDraw = planning::SectorDraw::Demonstrations;
    /// SectorDraw::Demonstrations's kernel width, a multiple of Silverman's rule
    double sectorKernelWidth = 1.0;
    int pmds = 0;                                   ///< PMDs of `basis` (0: its q)
    /// Task in the full space: the basis whose B_q picks each query's IK combination (Table II
    /// takes the task's own, so full-space and PMD runs start from comparable configurations);
    /// nullptr: the combination nearest the task's named configuration.
    const synergy::SynergyBasis* queryBasis = nullptr;
    const synergy::SynergyBasis* free = nullptr;    ///< NewTask: the Free-movement basis
    std::string freeName = "free";                  ///< NewTask: the library's name for it (left out of the ranking)
    std::vector<synergy::SynergyBasis> library;     ///< NewTask: the demonstrated bases, by their names
    planning::PlanRequest plan;                     ///< planner, parameters, seed, time limit, simplify
    int threads = 1;                                ///< planner threads of a task run (0: the machine's)
    planning::TaskQueryOptions queries;             ///< Task, NewTask: N_c, n_c; their seed is plan.seed
    double motionResolution = 0.0;                  ///< [rad] motions checked at this; 0: the scene's
    /// Q_P of the path against this partition when given (the scene's Free-movement one, usually).
    const synergy::VelocityPartition* partition = nullptr;
    planning::PlanProgressCallback progress;        ///< live figures, about every 100 ms
};

/// How a run ended, what it found and the seeds' metrics.
struct PlanOutcome {
    planning::PlanStatus status = planning::PlanStatus::Error;
    std::string message;               ///< why, when it did not solve (or which basis the new-task procedure chose)
    planning::JointPath path;          ///< the whole path (connecting segments included); empty unless exact or approximate
    /// What `sinergia-cli plan` prints: the seeds' metrics, the space, the task queries, and
    /// `human_likeness` when a partition was given.
    nlohmann::json metrics = nlohmann::json::object();
    std::string space;                 ///< "joint space" or "synergy subspace"
    double motionResolution = 0.0;     ///< [rad] the motions were checked at
    std::map<std::string, std::string> usedParams;  ///< the planner's parameters as OMPL ran it
    std::optional<planning::PlanResult> direct;        ///< PointToPoint in the full space
    std::optional<planning::TaskPlanResult> task;      ///< every run through the parallel task planner
    std::optional<planning::TaskQuerySet> queries;     ///< the queries it planned (the final plan's for NewTask)
    std::optional<NewTaskResult> newTask;
    std::optional<synergy::HumanLikeness> humanLikeness;  ///< of a solved path, with a partition

    bool solved() const { return status == planning::PlanStatus::Exact && !path.empty(); }
};

/// The one planning entry point. Point to point in a basis plans from the start's projection
/// onto B_q to the goal's, joined by straight segments (as a task query of one member); the
/// start and the goal are invalid when they, their projections or the segments collide.
/// Expected outcomes are statuses (no path, timeout, cancelled, invalid start/goal, no query,
/// a path that fails validation).
/// @throws InputError for bad input: an unknown planner or parameter, a task the scene does
///         not have, a basis of other joints, a start or goal of the wrong size, options out of range.
PlanOutcome runPlanQuery(const scene::Scene& scene, const planning::PlannerRegistry& registry, const PlanQuery& query,
                         const StopToken& stop = {});

}  // namespace sinergia::experiments
