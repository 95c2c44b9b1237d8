#pragma once

#include "core/collision/collision_world.h"
#include "core/trajectory/trajectory.h"

#include <string>
#include <vector>

namespace sinergia::sim {

/// A contact that the plan did not ask for, at one time of the execution.
struct UnplannedContact {
    std::string first, second;  ///< body names
    double time = 0.0;          ///< [s]
    double depth = 0.0;         ///< [m], > 0
};

/// An object that the execution moved.
struct MovedObject {
    std::string name;
    double displacement = 0.0;  ///< [m] from its start
    bool fell = false;          ///< dropped more than 5 cm
};

/// A joint commanded past one of the scene's limits: where it first did, and its worst value.
struct LimitViolation {
    std::string joint;
    double time = 0.0;   ///< [s] first sample past the limit
    double value = 0.0;  ///< worst position [rad] or |velocity| [rad/s]
    double limit = 0.0;  ///< the limit it passed
};

struct ExecutionReport {
    std::vector<UnplannedContact> contacts;  ///< the first contact of each pair, deepest depth seen
    std::vector<MovedObject> movedObjects;
    std::vector<LimitViolation> outsideLimits;  ///< positions outside the joints' limits
    std::vector<LimitViolation> overVelocity;   ///< velocities (stated, or between samples) over the URDF's limits
    /// largest |joint velocity| commanded [rad/s]: stated, or between two samples
    double peakVelocity = 0.0;
    /// largest |joint acceleration| commanded [rad/s^2]: stated, or between three samples
    double peakAcceleration = 0.0;
    double simulatedSeconds = 0.0;  ///< the trajectory's duration and the settling
    bool clean() const { return contacts.empty() && movedObjects.empty() && outsideLimits.empty() && overVelocity.empty(); }
};

struct ExecutionOptions {
    double contactTolerance = 1e-3;   ///< [m] penetration below this is touching, not a contact
    double moveTolerance = 0.01;      ///< [m] an object that moved more has been disturbed
    double settleSeconds = 0.5;       ///< simulated after the trajectory ends
    double objectMass = 0.3;          ///< [kg] of each movable object
    /// Objects the hands may touch (the task's grasped objects): contacts with them are planned.
    std::vector<std::string> plannedObjects;
};

/// Replays a timed trajectory in a Bullet world: the robots' links as kinematic bodies
/// driven along the samples (interpolated between them, at a fixed step of at most 8 ms and
/// no longer than the shortest interval, over the trajectory's own times), obstacles static, the scene's objects dynamic
/// bodies under gravity; every contact deeper than the tolerance between pairs the collision
/// world checks (and robot links against objects not planned) is reported, with objects that
/// moved or fell, positions outside the joints' limits, velocities over the URDF's, and the peak
/// joint velocity and acceleration commanded.
/// Primitive shapes only: a mesh's convex hull would report contacts the mesh does not have
/// (5 mm between the real UR5's base and upper arm), so mesh scenes are refused.
/// @throws InputError when the trajectory's joints are not the scene's, or a body is a mesh.
ExecutionReport checkExecution(const collision::CollisionWorld& world, const trajectory::Trajectory& trajectory,
                               const ExecutionOptions& options = {});

}  // namespace sinergia::sim
