#pragma once

#include "core/base/marker_recording.h"
#include "core/base/mobile_robot.h"
#include "core/demos/mapping.h"

#include <Eigen/Core>

namespace sinergia::collision {
class CollisionWorld;
}

namespace sinergia::base {

struct MarkerMappingOptions {
    double rate = 50.0;         ///< [Hz] the capture is resampled to this first (SEED_SPECS S5.4)
    /// [rad/s] Within a run no arm joint and not the base's yaw moves faster (the rule of
    /// demos::mapRecording: 0.5 rad between two samples at 50 Hz).
    double maxJointSpeed = demos::kMaxJointSpeed;
    double maxBaseSpeed = 5.0;  ///< [m/s] within a run the base moves no faster (a walking person: below 2)
    bool circularAdjust = true; ///< seed 000's joint-angle adjustment, run by run, on the arms and the yaw
    /// Express every execution with its targets at theta_t = 0 (turned about the table centre by
    /// -theta_t), so that all demonstrations share one polar frame (the partition's).
    bool normaliseTargets = true;
    /// When given, the mapped samples in collision there are counted (not left out).
    const collision::CollisionWorld* world = nullptr;
};

/// Maps a marker capture onto the mobile dual-arm robot (SEED_SPECS S5.4), sample by sample:
/// 1. the base: (x, y) is the shoulders' midpoint on the floor minus the robot's torso offset,
///    the yaw the horizontal normal of the shoulder line, forward;
/// 2. each arm: the wrist marker and the palm orientation become the tool0 target, relative to
///    the robot's shoulder and scaled by the robot's upper arm / the person's (the median
///    shoulder-elbow marker distance of the execution); the elbow marker likewise;
/// 3. of the UR5's analytic solutions within the limits, the one whose elbow is nearest the
///    scaled elbow marker (its wrist flip: the one nearest the previous sample; a run's first
///    sample, nearest `reference`, or after a split the last good sample);
/// 4. a run is continuous or it is split (demos::mapRecording's rule and reporting): where an
///    arm joint or the yaw would move further than maxJointSpeed * dt, or the base further than
///    maxBaseSpeed * dt, or samples are left out (no solution within the limits: unreachable),
///    the run ends there and the split is counted with its reason;
/// 5. seed 000's circular-mean adjustment, run by run.
/// The joint table has the scene's joints (others keep `reference`), the run identity and the time.
/// @throws InputError for a reference of the wrong size, options out of range, or an execution
///         whose shoulder and elbow markers coincide (no arm length).
demos::MappingResult mapMarkers(const MobileDualArm& robot, const MarkerRecording& recording, const Eigen::VectorXd& reference,
                                const MarkerMappingOptions& options = {});

/// The base pose that the shoulder markers give (step 1 above), in the markers' frame.
/// Returns false when the shoulders coincide on the floor.
bool baseFromShoulders(const MobileDualArm& robot, const Eigen::Vector3d& left, const Eigen::Vector3d& right, BasePose& pose);

}  // namespace sinergia::base
