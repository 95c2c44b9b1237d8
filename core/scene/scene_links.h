#pragma once

#include "core/scene/scene.h"

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace sinergia::scene {

/// A link of a scene robot, as the scene names it ("robot/link").
struct LinkRef {
    int robot = -1;  ///< index into Scene::robots()
    int link = -1;   ///< index into that robot's model links
};

/// The link named "robot/link". @throws InputError naming `field` for a name without a
/// robot, an unknown robot or an unknown link.
LinkRef findLink(const Scene& scene, const std::string& qualified, const std::string& field);

/// World <- link at scene configuration q (size scene.dofCount()).
Eigen::Isometry3d linkPose(const Scene& scene, const Eigen::VectorXd& q, const LinkRef& ref);

/// Inverse kinematics of one link: every UR5 analytic solution when the chain to the link is
/// a UR5, otherwise one damped-least-squares solution (none when it does not converge).
struct LinkIkSolutions {
    std::string method;                    ///< "ur5-analytic" or "damped-least-squares"
    std::vector<Eigen::VectorXd> configs;  ///< scene configurations: `reference` with the link's robot solved
};

/// The reference of an IK query that names none: the scene's first named configuration, else
/// the middle of the joint limits.
Eigen::VectorXd defaultIkReference(const Scene& scene);

/// Solves world <- link = `target` for the link's robot, the other joints kept at
/// `reference` (a scene configuration; UR5 solutions are shifted by 2 pi nearest to it, DLS
/// starts from it). Collisions are not checked.
LinkIkSolutions solveLinkIk(const Scene& scene, const LinkRef& ref, const Eigen::Isometry3d& target,
                            const Eigen::VectorXd& reference);

}  // namespace sinergia::scene
