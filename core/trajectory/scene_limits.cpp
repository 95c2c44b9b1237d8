#include "core/trajectory/scene_limits.h"

#include "core/scene/scene.h"

namespace sinergia::trajectory {

JointLimits sceneJointLimits(const scene::Scene& scene, double velocityScale, double acceleration, double accelerationScale)
{
    JointLimits limits;
    limits.lower = scene.lowerLimits();
    limits.upper = scene.upperLimits();
    limits.velocity = scene.velocityLimits() * velocityScale;
    for (Eigen::Index j = 0; j < limits.velocity.size(); ++j)
        if (!(limits.velocity[j] > 0)) limits.velocity[j] = 1.0 * velocityScale;  // URDF without a velocity limit
    limits.acceleration = Eigen::VectorXd::Constant(scene.dofCount(), acceleration * accelerationScale);
    return limits;
}

}  // namespace sinergia::trajectory
