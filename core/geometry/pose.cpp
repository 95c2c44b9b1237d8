#include "core/geometry/pose.h"

#include <algorithm>
#include <cmath>

namespace sinergia::geometry {

Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw)
{
    return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotationFromRpy(rpy.x(), rpy.y(), rpy.z());
    pose.translation() = xyz;
    return pose;
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r)
{
    // R = Rz(y) Ry(p) Rx(r): r20 = -sin(p)
    double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    double roll = 0.0;
    double yaw = 0.0;
    if (std::abs(std::cos(pitch)) > 1e-9) {
        roll = std::atan2(r(2, 1), r(2, 2));
        yaw = std::atan2(r(1, 0), r(0, 0));
    } else {
        // gimbal lock: put the whole rotation about z into yaw
        yaw = std::atan2(-r(0, 1), r(1, 1));
    }
    return {roll, pitch, yaw};
}

}  // namespace sinergia::geometry
