#pragma once

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace sinergia::collision {
class CollisionWorld;
}
namespace sinergia::scene {
class Scene;
}

namespace sinergia::app {

/// One inverse-kinematics solution of a hand target: the whole scene's configuration with that
/// robot's joints replaced.
struct HandIkSolution {
    Eigen::VectorXd q;
    bool withinLimits = true;
    bool collisionFree = true;
    std::string collision;  ///< the first colliding pair, when any
};

/// The frame a robot's hand is posed by: its "tcp" link, else "tool0", else its last link.
int handLink(const scene::Scene& scene, int robot);
/// world <- hand frame of `robot` at scene configuration q.
Eigen::Isometry3d handPose(const scene::Scene& scene, int robot, const Eigen::VectorXd& q);

/// All analytic UR5 solutions for `robot`'s hand at `target` (world frame), closest to `current`
/// first, each checked for limits and collisions in `world`.
/// @throws InputError when the robot is not a UR5 chain.
std::vector<HandIkSolution> handIkSolutions(const collision::CollisionWorld& world, int robot, const Eigen::Isometry3d& target,
                                            const Eigen::VectorXd& current);

}  // namespace sinergia::app
