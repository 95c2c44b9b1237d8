#include "core/motion/motion_features.h"

#include <algorithm>
#include <cmath>

namespace sinergia::motion {

MotionFeatures motionFeatures(const ArmModel& model, const ArmVector& q, const Eigen::Isometry3d& target)
{
    const ArmFrames f = model.frames(q);
    const Eigen::Vector3d shoulder = f.shoulder(), elbow = f.elbow(), hand = f.tool().translation();
    const Eigen::Vector3d goal = target.translation();
    const double lu = model.upperArmLength(), lf = model.forearmLength() + model.toolLength();
    MotionFeatures x{};
    // SR: upper arm against the shoulder -> target direction
    const Eigen::Vector3d upper = elbow - shoulder, toGoal = goal - shoulder;
    x[0] = toGoal.norm() < 1e-9 ? 0.0 : std::acos(std::clamp(upper.normalized().dot(toGoal.normalized()), -1.0, 1.0));
    // EP: elbow distance to the target against the forearm length
    x[1] = std::abs((goal - elbow).norm() - lf);
    // ER: the elbow angle that puts the tool at the target's distance from the shoulder
    const double d = std::min(toGoal.norm(), lu + lf);
    const double cosine = std::clamp((d * d - lu * lu - lf * lf) / (2.0 * lu * lf), -1.0, 1.0);
    const double elbowAngle = std::acos(cosine);  // 0 = straight, the sense of theta4
    x[2] = std::abs(q[3] - elbowAngle);
    // WP: target distance from the shoulder against the hand's
    x[3] = std::abs(toGoal.norm() - (hand - shoulder).norm());
    // WR: twist of hand -> target about the forearm axis
    const Eigen::Vector3d axis = (f.wrist() - elbow).normalized();
    const Eigen::Quaterniond r(target.linear() * f.tool().linear().transpose());
    const double along = r.vec().dot(axis);
    x[4] = std::abs(2.0 * std::atan2(std::abs(along), std::abs(r.w())));
    return x;
}

}  // namespace sinergia::motion
