#pragma once

#include "core/planning/task_planner.h"
#include "core/planning/task_queries.h"

#include <optional>

namespace sinergia::scene {
class Scene;
}
namespace sinergia::synergy {
struct SynergyBasis;
}

namespace sinergia::planning {

/// A task plan from start to end: the task's scene (its objects travel with the hands), the
/// planning space (the basis's subspace, or the full space without a basis), the task queries
/// and the parallel runs. Shared by `sinergia-cli plan --task` and the workbench.
struct SceneTaskPlan {
    TaskQuerySet queries;
    std::optional<TaskPlanResult> result;  ///< empty when no query survived sampling
    const char* spaceKind = "";
};

/// @param basis the basis to plan with, or nullptr for the full space; @param pmds PMDs (0: the basis's q).
/// @throws InputError for a task the scene does not have or a basis of other joints.
SceneTaskPlan planSceneTask(const scene::Scene& scene, const std::string& task, const synergy::SynergyBasis* basis, int pmds,
                            const TaskQueryOptions& queryOptions, const TaskPlanRequest& request,
                            const PlannerRegistry& registry, const StopToken& stop = {});

}  // namespace sinergia::planning
