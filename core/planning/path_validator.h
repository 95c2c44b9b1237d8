#pragma once

#include "core/planning/joint_path.h"

#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace sinergia::collision {
class CollisionContext;
class CollisionWorld;
}

namespace sinergia::planning {

struct PathValidation {
    bool valid = false;
    std::uint64_t checkedStates = 0;
    int firstInvalidSegment = -1;   ///< segment i joins waypoints i and i+1; -1 when none
    double firstInvalidFraction = 0.0;  ///< where on that segment, in [0, 1]
    std::string reason;             ///< why the first invalid state is invalid
};

/// Re-checks a path: every waypoint and every segment at `resolution` (largest joint
/// change between checked states [rad]), joint limits and collisions. The path's joint
/// names must be the scene's, in order.
/// @throws InputError when the joint names do not match the scene.
PathValidation validatePath(const collision::CollisionWorld& world, const JointPath& path, double resolution);

/// Whether the straight segment a -> b is within the scene's limits and collision-free, checked
/// as a motion validator checks a motion: the states after `a` (taken as valid) up to and
/// including `b`, at `resolution` [rad]. Adds the states it checked to `checks`.
bool segmentFree(const collision::CollisionWorld& world, collision::CollisionContext& context, const Eigen::VectorXd& a,
                 const Eigen::VectorXd& b, double resolution, std::uint64_t& checks);

}  // namespace sinergia::planning
