#pragma once

#include "core/geometry/shape.h"

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace sinergia::model {

enum class JointType { Fixed, Revolute, Continuous, Prismatic };

/// "fixed", "revolute", "continuous", "prismatic".
const char* jointTypeName(JointType type);

/// Position limits [rad or m] and the velocity limit [rad/s or m/s] of a joint.
/// Continuous joints are given [-pi, pi] as planning bounds.
struct JointLimits {
    double lower = 0.0;
    double upper = 0.0;
    double velocity = 0.0;  ///< 0 when the description gives none
    double effort = 0.0;
};

struct Joint {
    std::string name;
    JointType type = JointType::Fixed;
    int parentLink = -1;
    int childLink = -1;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< parent link <- joint frame
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();            ///< unit, in the joint frame
    JointLimits limits;
    int dofIndex = -1;  ///< index into the robot's configuration, -1 for fixed joints
};

struct Link {
    std::string name;
    int parentJoint = -1;  ///< -1 for the root link
    std::vector<geometry::PlacedShape> visuals;
    std::vector<geometry::PlacedShape> collisions;
    bool collidesWithVisual = false;  ///< the description gave no collision element: `collisions` are the visuals
};

/// A kinematic tree, constant once built. Links are stored parents first (the root is
/// link 0), so forward kinematics is one pass. Degrees of freedom are the movable joints
/// in that same order.
class RobotModel {
public:
    RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints);

    const std::string& name() const { return m_name; }
    const std::vector<Link>& links() const { return m_links; }
    const std::vector<Joint>& joints() const { return m_joints; }

    /// Number of movable joints.
    int dofCount() const { return static_cast<int>(m_dofJoints.size()); }
    /// Joint index of degree of freedom `dof`.
    int dofJoint(int dof) const { return m_dofJoints[dof]; }
    /// Names of the movable joints, in configuration order.
    std::vector<std::string> dofNames() const;

    /// Index of the link or joint with this name, or -1.
    int linkIndex(const std::string& name) const;
    int jointIndex(const std::string& name) const;

    /// Joints (indices) from the root to `link`, root first.
    std::vector<int> chainToLink(int link) const;

private:
    std::string m_name;
    std::vector<Link> m_links;
    std::vector<Joint> m_joints;
    std::vector<int> m_dofJoints;
};

}  // namespace sinergia::model
