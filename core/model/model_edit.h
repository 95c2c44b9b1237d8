#pragma once

#include "core/model/robot_model.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sinergia::model {

/// One degree of freedom of a base that moves in the world: a prismatic or revolute joint
/// about a world axis of the robot's base frame.
struct BaseAxis {
    std::string name;   ///< the joint's name ("X", "Y", "Z" in Kautham's problems)
    JointType type = JointType::Prismatic;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    double lower = 0.0, upper = 0.0;
};

/// How a scene changes a robot's description, applied in this order: scale, base joints, locks.
struct RobotEdits {
    double scale = 1.0;
    std::vector<BaseAxis> baseJoints;
    std::vector<std::pair<std::string, double>> locked;  ///< joint -> held value [rad or m]

    bool empty() const { return scale == 1.0 && baseJoints.empty() && locked.empty(); }
};

/// The robot with `edits` applied (scaled(), withBaseJoints(), withLockedJoints()).
/// @throws std::invalid_argument as they do.
std::shared_ptr<const RobotModel> applyEdits(const RobotModel& model, const RobotEdits& edits);

/// The robot with its root link carried by a chain of base joints (in the given order, the
/// first hanging from the world): virtual links "<root>_base_<name>" with no geometry come
/// first. The new joints precede the robot's own in the configuration.
/// @throws std::invalid_argument for a joint name the robot already has, an empty or
///         inverted range, or a fixed or continuous type.
std::shared_ptr<const RobotModel> withBaseJoints(const RobotModel& model, const std::vector<BaseAxis>& axes);

/// The robot with the named movable joints held at their values: each becomes a fixed joint
/// whose origin includes its motion at that value, so it leaves the configuration, and links
/// it joins form one rigid group (pairs within it are not checked).
/// @throws std::invalid_argument for an unknown or fixed joint or a value outside its limits.
std::shared_ptr<const RobotModel> withLockedJoints(const RobotModel& model,
                                                   const std::vector<std::pair<std::string, double>>& locked);

/// The robot scaled about its root by `factor`: joint origins, shapes (sizes, mesh scales and
/// offsets) and prismatic limits. @throws std::invalid_argument unless 1e-6 <= factor <= 1e6.
std::shared_ptr<const RobotModel> scaled(const RobotModel& model, double factor);

}  // namespace sinergia::model
