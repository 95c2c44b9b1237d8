#include "core/collision/allowed_pairs.h"

#include "core/common/error.h"

namespace sinergia::collision {
namespace {

/// Rigid group of each link of a robot: the index of the nearest movable joint on its
/// chain to the root, or -1 when no joint moves it (fixed to the robot's base, so to the world).
std::vector<int> rigidGroups(const model::RobotModel& model)
{
    std::vector<int> groups(model.links().size(), -1);
    for (size_t i = 1; i < model.links().size(); ++i) {
        const auto& joint = model.joints()[model.links()[i].parentJoint];
        groups[i] = joint.type == model::JointType::Fixed ? groups[joint.parentLink] : model.links()[i].parentJoint;
    }
    return groups;
}

}  // namespace

std::vector<ExclusionReason> computeExclusions(const scene::Scene& scene, const std::vector<CollisionBody>& bodies)
{
    const size_t n = bodies.size();
    std::vector<ExclusionReason> exclusion(n * n, ExclusionReason::None);

    std::vector<std::vector<int>> groups;
    for (const auto& robot : scene.robots()) groups.push_back(rigidGroups(*robot.model));
    auto groupOf = [&](const CollisionBody& b) { return b.robot < 0 ? -1 : groups[b.robot][b.link]; };
    // the group of the link a rigid group's joint hangs from
    auto parentGroup = [&](int robot, int group) {
        const auto& model = *scene.robots()[robot].model;
        return groups[robot][model.joints()[group].parentLink];
    };

    for (size_t a = 0; a < n; ++a) {
        exclusion[a * n + a] = ExclusionReason::RigidlyConnected;
        for (size_t b = a + 1; b < n; ++b) {
            const CollisionBody& A = bodies[a];
            const CollisionBody& B = bodies[b];
            const int ga = groupOf(A), gb = groupOf(B);
            ExclusionReason reason = ExclusionReason::None;
            const bool sameRobot = A.robot >= 0 && A.robot == B.robot;
            if ((!A.moving && !B.moving) || (sameRobot && ga == gb)) {
                reason = ExclusionReason::RigidlyConnected;
            } else if (sameRobot && ((gb >= 0 && parentGroup(B.robot, gb) == ga) ||
                                     (ga >= 0 && parentGroup(A.robot, ga) == gb))) {
                reason = ExclusionReason::Adjacent;
            }
            exclusion[a * n + b] = exclusion[b * n + a] = reason;
        }
    }

    // pairs the scene allows; a name may also be a robot's name (all its links)
    auto matches = [&](const CollisionBody& body, const std::string& name) {
        return body.name == name || (body.robot >= 0 && scene.robots()[body.robot].name == name);
    };
    for (const auto& [first, second] : scene.allowedCollisions()) {
        bool firstKnown = false, secondKnown = false;
        for (size_t a = 0; a < n; ++a) {
            firstKnown = firstKnown || matches(bodies[a], first);
            secondKnown = secondKnown || matches(bodies[a], second);
            for (size_t b = 0; b < n; ++b) {
                if (a == b || !matches(bodies[a], first) || !matches(bodies[b], second)) continue;
                if (exclusion[a * n + b] == ExclusionReason::None)
                    exclusion[a * n + b] = exclusion[b * n + a] = ExclusionReason::AllowedByScene;
            }
        }
        for (const auto& [name, known] : {std::pair{first, firstKnown}, std::pair{second, secondKnown}})
            if (!known)
                throw InputError(scene.sourcePath(), 0, "allowed_collisions",
                                 "no body named '" + name + "' (use 'robot/link', a robot name or an obstacle name)");
    }
    return exclusion;
}

}  // namespace sinergia::collision
