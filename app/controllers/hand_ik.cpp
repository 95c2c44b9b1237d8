#include "app/controllers/hand_ik.h"

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/model/kinematics.h"
#include "core/model/ur5_ik.h"
#include "core/scene/scene.h"

#include <algorithm>

namespace sinergia::app {

int handLink(const scene::Scene& scene, int robot)
{
    const auto& model = *scene.robots()[size_t(robot)].model;
    for (const char* name : {"tcp", "tool0"})
        if (int link = model.linkIndex(name); link >= 0) return link;
    return int(model.links().size()) - 1;
}

Eigen::Isometry3d handPose(const scene::Scene& scene, int robot, const Eigen::VectorXd& q)
{
    const auto& r = scene.robots()[size_t(robot)];
    return model::linkPose(*r.model, r.base, q.segment(r.dofOffset, r.model->dofCount()), handLink(scene, robot));
}

std::vector<HandIkSolution> handIkSolutions(const collision::CollisionWorld& world, int robot, const Eigen::Isometry3d& target,
                                            const Eigen::VectorXd& current)
{
    const scene::Scene& scene = world.scene();
    const auto& r = scene.robots()[size_t(robot)];
    const model::Ur5Arm arm(*r.model, r.model->links()[0].name, r.model->links()[size_t(handLink(scene, robot))].name);
    model::Ur5Joints reference{};
    for (int k = 0; k < 6; ++k) reference[size_t(k)] = current[r.dofOffset + arm.dofIndices()[size_t(k)]];
    collision::CollisionContext context(world);
    std::vector<HandIkSolution> out;
    for (const model::Ur5Joints& s : arm.solve(r.base.inverse() * target, reference)) {
        HandIkSolution solution;
        solution.q = current;
        for (int k = 0; k < 6; ++k) solution.q[r.dofOffset + arm.dofIndices()[size_t(k)]] = s[size_t(k)];
        solution.withinLimits = scene.withinLimits(solution.q);
        const collision::CollisionReport report = context.check(solution.q);
        solution.collisionFree = !report.inCollision;
        if (!report.pairs.empty()) solution.collision = report.pairs.front().first + " <-> " + report.pairs.front().second;
        out.push_back(std::move(solution));
    }
    std::stable_sort(out.begin(), out.end(), [&](const HandIkSolution& a, const HandIkSolution& b) {
        return (a.q - current).norm() < (b.q - current).norm();
    });
    return out;
}

}  // namespace sinergia::app
