#pragma once

#include <Eigen/Geometry>

namespace sinergia::geometry {

/// Rotation from URDF roll-pitch-yaw [rad]: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw);

/// Pose from a translation [m] and roll-pitch-yaw [rad].
Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

/// Roll-pitch-yaw [rad] of a rotation, the inverse of rotationFromRpy.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& rotation);

}  // namespace sinergia::geometry
