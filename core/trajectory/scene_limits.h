#pragma once

#include "core/trajectory/trajectory.h"

namespace sinergia::scene {
class Scene;
}

namespace sinergia::trajectory {

/// Per-joint limits of a scene for timing a path: positions and velocities from the URDF (1 rad/s
/// where it gives none) times `velocityScale`, and `acceleration` [rad/s^2] times `accelerationScale`.
JointLimits sceneJointLimits(const scene::Scene& scene, double velocityScale = 1.0, double acceleration = 2.0,
                             double accelerationScale = 1.0);

}  // namespace sinergia::trajectory
