#include "core/motion/arm_targets.h"

#include <algorithm>

namespace sinergia::motion {

int ArmIkResult::reachedCount() const
{
    return int(std::count_if(frames.begin(), frames.end(), [](const ArmIkFrame& f) { return f.reached; }));
}

double ArmIkResult::maxPositionError() const
{
    double e = 0.0;
    for (const auto& f : frames) e = std::max(e, f.positionError);
    return e;
}

Eigen::Isometry3d modelPose(const ArmModel& model, const ArmTarget& target, const ArmVector& previous)
{
    Eigen::Isometry3d pose = target.pose;
    if (!target.hasOrientation) pose.linear() = model.toolPose(previous).linear();
    return pose;
}

void measureFrame(const ArmModel& model, const ArmTarget& target, double tolerance, ArmIkFrame& frame)
{
    const Eigen::Isometry3d hand = model.toolPose(frame.q);
    frame.positionError = (hand.translation() - target.pose.translation()).norm();
    frame.orientationError = target.hasOrientation ? rotationAngle(hand.linear(), target.pose.linear()) : 0.0;
    frame.reached = frame.positionError <= tolerance;
}

}  // namespace sinergia::motion
