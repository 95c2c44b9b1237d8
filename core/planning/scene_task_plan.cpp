#include "core/planning/scene_task_plan.h"

#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/planning/planning_space.h"
#include "core/planning/synergy_space.h"
#include "core/scene/scene.h"

#include <memory>

namespace sinergia::planning {

SceneTaskPlan planSceneTask(const scene::Scene& scene, const std::string& taskName, const synergy::SynergyBasis* basis, int pmds,
                            const TaskQueryOptions& queryOptions, const TaskPlanRequest& request,
                            const PlannerRegistry& registry, const StopToken& stop)
{
    const scene::TaskDefinition* task = scene.task(taskName);
    if (!task) throw InputError("", 0, "task", "no task '" + taskName + "' in the scene");
    const collision::CollisionWorld world(scene.forTask(*task));
    std::unique_ptr<PlanningSpace> space;
    const SynergySpace* synergySpace = nullptr;
    if (basis) {
        auto s = std::make_unique<SynergySpace>(scene, *basis, pmds);
        synergySpace = s.get();
        space = std::move(s);
    } else {
        space = std::make_unique<JointSpace>(scene);
    }
    SceneTaskPlan plan;
    plan.spaceKind = space->kind();
    plan.queries = sampleTaskQueries(world, *task, synergySpace ? &synergySpace->box() : nullptr, queryOptions, stop);
    if (plan.queries.queries.empty() || stop.stopRequested()) return plan;
    plan.result = planTask(world, *space, registry, plan.queries, request, stop);
    return plan;
}

}  // namespace sinergia::planning
