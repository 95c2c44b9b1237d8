#pragma once

#include "core/model/robot_model.h"

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace sinergia::model {

/// UR5 standard Denavit-Hartenberg lengths [m] (Universal Robots; shared/data/ur5/ur5_dh_official.csv).
struct Ur5Dh {
    double d1 = 0.089159;
    double a2 = -0.425;
    double a3 = -0.39225;
    double d4 = 0.10915;
    double d5 = 0.09465;
    double d6 = 0.0823;
};

using Ur5Joints = std::array<double, 6>;

/// Forward kinematics of the DH chain: base <- tool0 (DH frame 6) for joint angles q [rad].
Eigen::Isometry3d ur5ForwardDh(const Ur5Joints& q, const Ur5Dh& dh = {});

/// Every analytic inverse-kinematics solution (up to 8) for a tool0 pose in the DH base
/// frame. Angles in (-pi, pi]. Each solution is checked by forward kinematics: position
/// within `tolerance` [m] and orientation within `tolerance` [rad]; failing ones are dropped.
/// At the wrist singularity (sin q5 = 0) q6 is set to 0 and q4 takes the remaining rotation.
std::vector<Ur5Joints> ur5InverseKinematics(const Eigen::Isometry3d& baseToTool0,
                                            const Ur5Dh& dh = {}, double tolerance = 1e-6);

/// A UR5 found inside a robot model: six movable joints on the chain from `baseLink` to
/// `tipLink` whose forward kinematics equals the DH chain (checked at construction).
class Ur5Arm {
public:
    /// @throws InputError when the chain is not a UR5 (wrong joint count or kinematics).
    Ur5Arm(const RobotModel& model, const std::string& baseLink, const std::string& tipLink);

    /// DOF indices (into the robot configuration) of joints 1..6.
    const std::array<int, 6>& dofIndices() const { return m_dofs; }
    int baseLink() const { return m_baseLink; }
    int tipLink() const { return m_tipLink; }

    /// Solutions for a tip pose given in the base link's frame, with each joint shifted by
    /// multiples of 2*pi to lie within the model's limits and as close as possible to the
    /// corresponding value of `reference` (the current configuration of the robot).
    std::vector<Ur5Joints> solve(const Eigen::Isometry3d& baseToTip, const Ur5Joints& reference) const;
    /// The same solutions with each joint shifted by multiples of 2*pi as close as possible to
    /// `reference`, whether or not that lies within the limits: where the branch an arm
    /// follows would go on if its joints had no limits.
    std::vector<Ur5Joints> solveUnlimited(const Eigen::Isometry3d& baseToTip, const Ur5Joints& reference) const;

private:
    const RobotModel& m_model;
    std::array<int, 6> m_dofs{};
    int m_baseLink = -1;
    int m_tipLink = -1;
    Eigen::Isometry3d m_baseCorrection = Eigen::Isometry3d::Identity();  ///< baseLink <- DH base
    Eigen::Isometry3d m_tipCorrection = Eigen::Isometry3d::Identity();   ///< DH tool0 <- tip
};

/// `value` shifted by a multiple of 2*pi into [lower, upper], choosing the shift closest
/// to `reference`; returns false when no shift lands within the limits.
bool wrapIntoLimits(double& value, double lower, double upper, double reference);

/// The largest change of one joint from `a` to `b` [rad].
double largestJointStep(const Ur5Joints& a, const Ur5Joints& b);

/// The solution nearest `reference` (Euclidean over the six joints): the one that keeps an arm
/// on its branch. nullptr when `solutions` is empty.
const Ur5Joints* nearestSolution(const std::vector<Ur5Joints>& solutions, const Ur5Joints& reference);

}  // namespace sinergia::model
