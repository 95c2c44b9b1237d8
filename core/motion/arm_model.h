#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace sinergia::motion {

/// Degrees of freedom of the arm of seed 002 (Pepper's right arm, Table 4).
inline constexpr int kArmDof = 5;
/// Joint positions of the arm [rad], in the order theta1..theta5 of Table 4.
using ArmVector = Eigen::Matrix<double, kArmDof, 1>;
/// Geometric Jacobian: rows 0-2 linear velocity [m/rad], rows 3-5 angular velocity, world frame.
using ArmJacobian = Eigen::Matrix<double, 6, kArmDof>;
/// Position Jacobian of a point [m/rad], world frame.
using PointJacobian = Eigen::Matrix<double, 3, kArmDof>;

/// One row of a modified (Craig) DH table: frame i-1 -> frame i is
/// RotX(alpha) * TransX(a) * RotZ(theta + offset) * TransZ(d).
struct DhRow {
    double alpha = 0.0;   ///< alpha_{i-1} [rad]
    double a = 0.0;       ///< a_{i-1} [m]
    double d = 0.0;       ///< d_i [m]
    double offset = 0.0;  ///< added to the joint value: theta_i = q_i + offset [rad]
};

/// A revolute joint of the arm: its name (the robot's joint name) and position limits [rad].
struct ArmJoint {
    std::string name;
    double lower = 0.0;
    double upper = 0.0;
    double range() const { return upper - lower; }
};

/// Cartesian frames of one configuration, world frame: shoulder, elbow, wrist, tool.
struct ArmFrames {
    std::array<Eigen::Isometry3d, kArmDof + 2> frames;  ///< DH frames 0..5, then the tool frame
    Eigen::Vector3d shoulder() const { return frames[1].translation(); }
    Eigen::Vector3d elbow() const { return frames[3].translation(); }   ///< end of the upper arm
    Eigen::Vector3d wrist() const { return frames[5].translation(); }   ///< end of the forearm
    const Eigen::Isometry3d& tool() const { return frames[kArmDof + 1]; }
};

/// A 5-DOF serial arm given by a modified-DH table (seed 002, Table 4) and a tool row, placed
/// in the world by `base` (world <- DH frame 0). Constant once built; every function is const
/// and thread-safe. Link masses serve the potential-energy baselines.
class ArmModel {
public:
    ArmModel(std::string name, const Eigen::Isometry3d& base, std::array<DhRow, kArmDof> rows, DhRow tool,
             std::array<ArmJoint, kArmDof> joints, std::array<double, 3> linkMasses);

    const std::string& name() const { return m_name; }
    const Eigen::Isometry3d& base() const { return m_base; }
    const std::array<DhRow, kArmDof>& rows() const { return m_rows; }
    const DhRow& toolRow() const { return m_tool; }
    const std::array<ArmJoint, kArmDof>& joints() const { return m_joints; }
    std::vector<std::string> jointNames() const;
    /// Masses of the upper arm, the forearm and the hand [kg].
    const std::array<double, 3>& linkMasses() const { return m_masses; }

    double upperArmLength() const { return m_rows[2].d; }  ///< L_u [m]
    double forearmLength() const { return m_rows[4].d; }   ///< L_f [m]
    double toolLength() const { return m_tool.d; }         ///< L_t [m]
    double armLength() const { return upperArmLength() + forearmLength() + toolLength(); }

    ArmVector lower() const;
    ArmVector upper() const;
    ArmVector ranges() const;  ///< upper - lower [rad], the denominators of eq. (24)
    ArmVector clamped(const ArmVector& q) const;
    bool withinLimits(const ArmVector& q, double tolerance = 1e-9) const;

    /// Every frame for configuration q [rad].
    ArmFrames frames(const ArmVector& q) const;
    /// world <- tool for configuration q [rad].
    Eigen::Isometry3d toolPose(const ArmVector& q) const;
    /// Geometric Jacobian of the tool point and frame for the frames of one configuration.
    ArmJacobian jacobian(const ArmFrames& frames) const;
    /// Position Jacobian of a point that moves with link `link` (1..5: after joint `link`).
    PointJacobian pointJacobian(const ArmFrames& frames, const Eigen::Vector3d& point, int link) const;

private:
    std::string m_name;
    Eigen::Isometry3d m_base;
    std::array<DhRow, kArmDof> m_rows;
    DhRow m_tool;
    std::array<ArmJoint, kArmDof> m_joints;
    std::array<double, 3> m_masses;
};

/// Pepper's right arm as seed 002's Table 4 reads with SEED_SPECS S6.7's values from the public
/// Pepper URDF: L_u = 0.1812 m, L_f = 0.15 m, L_t = 0.025 m, joints RShoulderPitch, RShoulderRoll,
/// RElbowYaw, RElbowRoll, RWristYaw with the URDF's limits. World frame: at the shoulder, x
/// forward, y left, z up (the URDF torso's axes). The offsets (0, -pi/2, pi, 0, 0) make the
/// joint values those of the URDF. The URDF's 0.015 m elbow offset and -9 deg elbow pitch are
/// not in the table. Masses: upper arm 0.30, forearm 0.20, hand 0.15 kg (S6.10).
ArmModel pepperRightArm();

/// Rotation vector [rad] of target * current^T (world frame): the orientation error.
Eigen::Vector3d rotationError(const Eigen::Matrix3d& current, const Eigen::Matrix3d& target);
/// Geodesic angle between two rotations [rad]: acos((tr(A^T B) - 1) / 2).
double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);
/// Roll, pitch, yaw [rad] with R = Rz(yaw) Ry(pitch) Rx(roll), and back.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& rotation);
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);

}  // namespace sinergia::motion
