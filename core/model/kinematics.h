#pragma once

#include "core/model/robot_model.h"

#include <Eigen/Geometry>
#include <vector>

namespace sinergia::model {

/// Motion of a joint at `value` [rad or m]: joint frame <- child link frame.
Eigen::Isometry3d jointMotion(const Joint& joint, double value);

/// Forward kinematics of every link: poses[i] = world <- link i, for the robot placed at
/// `base` (world <- root link) with configuration `q` (size model.dofCount()).
/// `poses` is resized as needed, so a caller that keeps it allocates once.
void computeLinkPoses(const RobotModel& model, const Eigen::Isometry3d& base, const double* q,
                      std::vector<Eigen::Isometry3d>& poses);

/// Pose of one link (world <- link) for configuration `q`.
Eigen::Isometry3d linkPose(const RobotModel& model, const Eigen::Isometry3d& base,
                           const Eigen::VectorXd& q, int link);

}  // namespace sinergia::model
