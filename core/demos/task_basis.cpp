#include "core/demos/task_basis.h"

#include "core/collision/collision_world.h"

#include <memory>

namespace sinergia::demos {

synergy::SynergyBasis demonstratedBasis(const scene::Scene& scene, const scene::TaskDefinition& task,
                                        const DemonstratorOptions& options, bool collisionAware, MappingResult* mapping)
{
    const Recording recording = recordDemonstrations(scene, task, options);
    MappingOptions mappingOptions;
    std::unique_ptr<collision::CollisionWorld> world;
    if (collisionAware) {
        world = std::make_unique<collision::CollisionWorld>(scene.forTask(task));
        mappingOptions.world = world.get();
        mappingOptions.dropColliding = true;
    }
    const Eigen::VectorXd rest = scene.namedConfiguration("home").value_or(*scene.namedConfiguration(task.startConfiguration));
    MappingResult mapped = mapRecording(scene, recording, rest, mappingOptions);
    synergy::SynergyBasis basis = synergy::computeSynergyBasis(mapped.joints);
    basis.name = task.name;
    if (mapping) *mapping = std::move(mapped);
    return basis;
}

}  // namespace sinergia::demos
