#pragma once

#include "core/model/ur5_ik.h"
#include "core/scene/scene.h"

#include <array>
#include <memory>
#include <random>
#include <string>

namespace sinergia::scene {

/// The two arms that carry the demonstrated wrists: the scene's robots named "left" and
/// "right", each a UR5 from its root link to `link` (default tool0, the flange frame that the
/// human wrist maps to).
class HandChains {
public:
    /// @throws InputError when the scene has no robot "left"/"right" or they are not UR5 chains.
    explicit HandChains(const Scene& scene, const std::string& link = "tool0");

    int robot(int hand) const { return m_robots[size_t(hand)]; }
    const model::Ur5Arm& arm(int hand) const { return *m_arms[size_t(hand)]; }
    const std::string& link() const { return m_link; }

    /// world <- link of `hand` at scene configuration q.
    Eigen::Isometry3d handPose(int hand, const Eigen::VectorXd& q) const;

private:
    const Scene& m_scene;
    std::string m_link;
    std::array<int, 2> m_robots{-1, -1};
    std::array<std::unique_ptr<model::Ur5Arm>, 2> m_arms;
};

/// `pose` moved uniformly within a box of full side lengths `area` [m] (world axes) and turned
/// about the world's vertical by an angle uniform in [-spread/2, spread/2] [rad].
Eigen::Isometry3d perturbPose(const Eigen::Isometry3d& pose, const Eigen::Vector3d& area, double spread, std::mt19937& rng);

}  // namespace sinergia::scene
