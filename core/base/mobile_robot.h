#pragma once

#include "core/model/ur5_ik.h"
#include "core/scene/scene.h"

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sinergia::base {

/// Where a holonomic base stands on the floor: position [m] and heading [rad] in the world.
struct BasePose {
    double x = 0.0, y = 0.0, yaw = 0.0;
};

/// The mobile dual-arm robot of a scene (seed 000, "Including base movements"; SEED_SPECS S5.2):
/// the robot whose joints `base_x`, `base_y` (prismatic along the world's x and y) and
/// `base_yaw` (revolute about z) put its `base_link` on the floor, and the two UR5 arms on it,
/// from `left_base_link`/`right_base_link` to `left_tool0`/`right_tool0`
/// (scenes/robots/mobile_dual_ur5.urdf). The scene must outlive it.
class MobileDualArm {
public:
    /// @throws InputError when the scene has no such robot, or its base joints are not planar.
    explicit MobileDualArm(const scene::Scene& scene);
    ~MobileDualArm();

    const scene::Scene& scene() const { return m_scene; }
    /// Scene configuration indices of base x, y and yaw.
    const std::array<int, 3>& baseDofs() const { return m_baseDofs; }
    /// Scene configuration indices of the 12 arm joints: left joints 1-6, then right 1-6.
    const std::array<int, 12>& armDofs() const { return m_armDofs; }
    std::vector<std::string> baseJointNames() const;
    std::vector<std::string> armJointNames() const;
    const model::Ur5Arm& arm(int side) const { return *m_arms[size_t(side)]; }

    BasePose basePose(const Eigen::VectorXd& q) const;
    void setBasePose(Eigen::VectorXd& q, const BasePose& pose) const;
    model::Ur5Joints armJoints(const Eigen::VectorXd& q, int side) const;
    void setArmJoints(Eigen::VectorXd& q, int side, const model::Ur5Joints& joints) const;

    /// world <- base_link for a base pose.
    Eigen::Isometry3d baseFrame(const BasePose& pose) const;
    /// world <- the arm's base link (the frame Ur5Arm::solve takes its targets in).
    Eigen::Isometry3d armBase(const BasePose& pose, int side) const;
    /// The arm's shoulder point in the world: the origin of its shoulder link (where the upper
    /// arm turns), constant on the base.
    Eigen::Vector3d shoulder(const BasePose& pose, int side) const;
    /// The arm's elbow point in the world: on the elbow's axis (the forearm link's z) 0.136 m from
    /// the link's origin, where the upper arm meets it (the DH origin alone does not tell the
    /// shoulder's two branches apart).
    Eigen::Vector3d elbow(const BasePose& pose, int side, const model::Ur5Joints& joints) const;
    /// The elbow point in the arm's base frame.
    Eigen::Vector3d elbowInArmBase(int side, const model::Ur5Joints& joints) const;
    /// world <- tool0 of the arm (the wrist and the palm's orientation).
    Eigen::Isometry3d wrist(const BasePose& pose, int side, const model::Ur5Joints& joints) const;
    /// The IK solution of the arm for a tool0 pose `wrist` (world) chosen by the elbow (SEED_SPECS
    /// S5.4): of the solutions within the limits, those whose elbow lies nearest `elbow` (world;
    /// within 1 cm of the nearest: the wrist's flips share an elbow), and of them the one
    /// nearest `reference`. Empty when no solution within the limits reaches the pose.
    std::optional<model::Ur5Joints> solveWithElbow(const BasePose& pose, int side, const Eigen::Isometry3d& wrist,
                                                   const Eigen::Vector3d& elbow, const model::Ur5Joints& reference) const;

    /// [m] shoulder to elbow point (0.446 for the UR5: the upper arm and its offset).
    double upperArmLength() const { return m_upperArm; }
    /// The midpoint of the shoulders in the base frame (x forward) [m]: the torso offset.
    const Eigen::Vector3d& shoulderMidpoint() const { return m_shoulderMid; }

private:
    Eigen::Isometry3d chainPose(int side, int untilLink, const model::Ur5Joints& joints) const;

    const scene::Scene& m_scene;
    int m_robot = -1;
    std::array<int, 3> m_baseDofs{};
    std::array<int, 12> m_armDofs{};
    std::array<std::unique_ptr<model::Ur5Arm>, 2> m_arms;
    std::array<Eigen::Isometry3d, 2> m_armMount;  ///< base_link <- arm base link
    std::array<int, 2> m_forearm{}, m_tool{};     ///< link indices
    double m_upperArm = 0.0;
    Eigen::Vector3d m_shoulderMid = Eigen::Vector3d::Zero();
};

/// Angle wrapped to (-pi, pi] [rad].
double wrapAngle(double angle);

}  // namespace sinergia::base
