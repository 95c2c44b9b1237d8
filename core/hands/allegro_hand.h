#pragma once

#include "core/model/robot_model.h"

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace sinergia::hands {

/// Joints of an Allegro hand (SEED_SPECS S4.2): index j0-j3, middle j4-j7, ring j8-j11,
/// thumb j12-j15, four per digit.
constexpr int kHandJoints = 16;
constexpr int kDigits = 4;  ///< index, middle, ring, thumb
using HandVector = Eigen::Matrix<double, kHandJoints, 1>;

/// "joint_0.0" ... "joint_15.0": the public description's names, in the Allegro order.
const std::vector<std::string>& allegroJointNames();
/// "index", "middle", "ring", "thumb".
const char* digitName(int digit);

/// The Allegro hand inside a robot model (scripts/generate_ur5_allegro_urdf.py, or the public
/// description itself): its 16 joints found by name, the palm and the four fingertip frames,
/// and a forward kinematics of the fingers alone, in the palm frame.
class AllegroHand {
public:
    /// @param palmLink the hand's root link ("palm" here, "base_link" in the public description)
    /// @throws InputError naming the model when a joint or link is missing.
    explicit AllegroHand(const model::RobotModel& model, const std::string& palmLink = "palm");

    /// Robot DOF index of Allegro joint j (0 ... 15).
    int dof(int j) const { return m_dofs[size_t(j)]; }
    const std::array<int, kHandJoints>& dofs() const { return m_dofs; }
    int palmLink() const { return m_palm; }
    /// The link of digit d's fingertip frame (link_3.0_tip, link_7.0_tip, link_11.0_tip, link_15.0_tip).
    int tipLink(int digit) const { return m_tips[size_t(digit)]; }
    /// Joint limits [rad], Allegro order.
    const HandVector& lower() const { return m_lower; }
    const HandVector& upper() const { return m_upper; }
    /// h clamped into the limits.
    HandVector clamp(const HandVector& h) const;

    /// palm <- fingertip frame of each digit for hand joints h [rad] (Allegro order); positions in m.
    std::array<Eigen::Isometry3d, kDigits> fingertipFrames(const HandVector& h) const;
    /// The fingertip positions [m] in the palm frame.
    std::array<Eigen::Vector3d, kDigits> fingertips(const HandVector& h) const;
    /// Joint j's axis in the palm frame at hand joints h (unit).
    Eigen::Vector3d axisInPalm(const HandVector& h, int j) const;

    /// The 16 hand values of a robot configuration (size model.dofCount()), and back.
    HandVector fromRobot(const Eigen::VectorXd& q) const;
    void toRobot(const HandVector& h, Eigen::VectorXd& q) const;

private:
    struct Chain {
        std::vector<int> joints;  ///< model joints from the palm to the tip, palm side first
        std::vector<int> handIndex;  ///< Allegro index of each, -1 for fixed joints
    };
    const model::RobotModel& m_model;
    std::array<int, kHandJoints> m_dofs{};
    std::array<int, kHandJoints> m_joints{};
    std::array<int, kDigits> m_tips{};
    std::array<Chain, kDigits> m_chains;
    int m_palm = -1;
    HandVector m_lower, m_upper;
};

}  // namespace sinergia::hands
