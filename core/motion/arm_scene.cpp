#include "core/motion/arm_scene.h"

namespace sinergia::motion {

CircleTask defaultCircleTask(const ArmModel& model)
{
    const double l = model.armLength();
    CircleTask c;
    c.wallDistance = kWallDistanceFactor * l;
    c.centre = Eigen::Vector3d(c.wallDistance, -0.05, 0.0);
    c.radius = 0.25 * l;
    return c;
}

ArmVector pepperHangingPosture()
{
    ArmVector q;
    q << 1.55, -0.10, 0.0, 0.10, 0.0;
    return q;
}

ArmScene pepperArmScene()
{
    ArmScene s{"pepper_arm", "", pepperRightArm(), {}, pepperHangingPosture(), Eigen::Vector3d(0.01, 1.0, 1.0)};
    s.circle = defaultCircleTask(s.model);
    return s;
}

}  // namespace sinergia::motion
