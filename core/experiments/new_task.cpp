#include "core/experiments/new_task.h"

#include "core/collision/collision_world.h"
#include "core/planning/synergy_space.h"
#include "core/scene/scene.h"

namespace sinergia::experiments {
namespace {

planning::TaskPlanResult planWith(const collision::CollisionWorld& world, const scene::TaskDefinition& task,
                        const planning::PlannerRegistry& registry, const synergy::SynergyBasis& basis, const NewTaskRequest& request,
                        int& kept, const StopToken& stop)
{
    const planning::SynergySpace space(world.scene(), basis);
    const planning::TaskQuerySet queries = planning::sampleTaskQueries(world, task, &space.box(), request.queries, stop);
    kept = queries.kept;
    if (queries.queries.empty()) {
        planning::TaskPlanResult none;
        none.result.status = planning::PlanStatus::Timeout;
        none.result.message = "no task query near the subspace";
        none.dimension = space.dimension();
        none.pmds = space.dimension();
        return none;
    }
    return planning::planTask(world, space, registry, queries, request.plan, stop);
}

}  // namespace

NewTaskResult planNewTask(const scene::Scene& scene, const scene::TaskDefinition& task, const planning::PlannerRegistry& registry,
                          const synergy::SynergyBasis& free, const std::string& freeName,
                          const std::vector<synergy::SynergyBasis>& library, const std::vector<std::string>& names,
                          const NewTaskRequest& request, const StopToken& stop)
{
    const collision::CollisionWorld world(scene.forTask(task));
    NewTaskResult out;
    out.withFree = planWith(world, task, registry, free, request, out.queriesFree, stop);
    if (!out.withFree.result.solved()) return out;
    out.virtualBasis = synergy::virtualBasis(out.withFree.result.path.waypoints, scene.jointNames(), 0.01, free.alpha, free.beta);
    out.virtualBasisComputed = true;
    out.ranking = synergy::rankByLikeness(out.virtualBasis, library, names, freeName);
    if (out.ranking.empty()) return out;
    out.chosen = out.ranking.front().name;
    for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == out.chosen) out.withChosen = planWith(world, task, registry, library[i], request, out.queriesChosen, stop);
    return out;
}

}  // namespace sinergia::experiments
