#include "core/demos/demonstrator_body.h"


namespace sinergia::demos {

DemonstratorBody::DemonstratorBody(const scene::Scene& scene, const scene::TaskDefinition& task, const Eigen::VectorXd& rest)
    : m_scene(scene), m_chains(scene), m_world(scene.forTask(task)),
      m_context(std::make_unique<collision::CollisionContext>(m_world)), m_rest(rest), m_q(rest)
{
}

void DemonstratorBody::reset() { m_q = m_rest; }

bool DemonstratorBody::follow(int hand, const Eigen::Isometry3d& pose, double maxStep)
{
    const auto& robot = m_scene.robots()[size_t(m_chains.robot(hand))];
    const auto& arm = m_chains.arm(hand);
    model::Ur5Joints current;
    for (int i = 0; i < 6; ++i) current[size_t(i)] = m_q[robot.dofOffset + arm.dofIndices()[size_t(i)]];
    // the solution nearest the current joints: the arm stays on its branch, or cannot follow
    const auto solutions = arm.solve(robot.base.inverse() * pose, current);
    const model::Ur5Joints* best = model::nearestSolution(solutions, current);
    if (!best || model::largestJointStep(*best, current) > maxStep) return false;
    for (int i = 0; i < 6; ++i) m_q[robot.dofOffset + arm.dofIndices()[size_t(i)]] = (*best)[size_t(i)];
    return true;
}

void DemonstratorBody::copyArm(int hand, const Eigen::VectorXd& q)
{
    const auto& robot = m_scene.robots()[size_t(m_chains.robot(hand))];
    for (int i : m_chains.arm(hand).dofIndices()) m_q[robot.dofOffset + i] = q[robot.dofOffset + i];
}

bool DemonstratorBody::collides(int hand)
{
    if (hand < 0) return m_context->inCollision(m_q);
    const std::string own = m_scene.robots()[size_t(m_chains.robot(hand))].name + "/";
    const std::string other = m_scene.robots()[size_t(m_chains.robot(1 - hand))].name + "/";
    auto is = [](const std::string& body, const std::string& prefix) { return body.rfind(prefix, 0) == 0; };
    for (const auto& [a, b] : m_context->check(m_q).pairs) {
        const bool mine = is(a, own) || is(b, own);
        const bool theirs = is(a, other) || is(b, other);
        if (mine && !theirs) return true;
    }
    return false;
}

}  // namespace sinergia::demos
