#pragma once

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/planning/planner_registry.h"
#include "core/scene/scene.h"
#include "core/synergy/velocity_partition.h"

#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <optional>

namespace sinergia::python {

/// A loaded scene as Python holds it: the constant scene and collision world, one collision
/// context for the checks made from Python (a mutex keeps one thread in it at a time, so
/// Python threads may share a Scene), the planners, and the scene's Free-movement partition
/// read on first use.
class PyScene {
public:
    /// @throws InputError as scene::loadScene.
    explicit PyScene(const std::string& path);

    const scene::Scene& scene() const { return *m_scene; }
    std::shared_ptr<const scene::Scene> scenePtr() const { return m_scene; }
    const planning::PlannerRegistry& planners() const { return m_planners; }

    /// Checks `n` rows of `dof` values at `q` into `out` with the one context; no Python calls
    /// (the GIL may be released around it).
    void checkRows(const double* q, long long n, bool* out);
    /// The minimum distance over the checked pairs [m], and the pair.
    collision::DistanceReport distance(const Eigen::VectorXd& q);
    collision::CollisionReport check(const Eigen::VectorXd& q);
    /// The scene's Free-movement partition, or nullptr when it names none.
    const synergy::VelocityPartition* freePartition();

private:
    std::shared_ptr<const scene::Scene> m_scene;
    collision::CollisionWorld m_world;
    std::mutex m_mutex;
    collision::CollisionContext m_context;
    planning::PlannerRegistry m_planners;
    std::once_flag m_partitionRead;
    std::optional<synergy::VelocityPartition> m_partition;
};

/// Scene: loading, joints, collisions, distance, FK, IK.
pybind11::class_<PyScene> bindScene(pybind11::module_& m);
/// Scene.plan, Scene.plan_task, Scene.demonstrate, Scene.human_likeness; run_benchmark.
void bindExperiments(pybind11::module_& m, pybind11::class_<PyScene>& scene);
/// Basis, likeness, task map, velocity partitions and Q_P.
void bindSynergy(pybind11::module_& m);

}  // namespace sinergia::python
