#pragma once

#include "core/motion/arm_model.h"
#include "core/motion/movement_primitives.h"

#include <string>
#include <vector>

namespace sinergia::motion {

/// One target of the hand along a path: when, where, and (optionally) how oriented.
struct ArmTarget {
    double time = 0.0;                                        ///< [s]
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world <- hand (tool frame)
    bool hasOrientation = true;                               ///< false: position only
};

/// What an IK method returned for one target.
struct ArmIkFrame {
    ArmVector q = ArmVector::Zero();  ///< joint positions [rad], within limits
    double positionError = 0.0;       ///< |p(q) - p_target| [m]
    double orientationError = 0.0;    ///< geodesic angle to the target's orientation [rad] (0 without one)
    bool reached = false;             ///< positionError within the method's tolerance
    int level = 0;                    ///< planning level 1..3 (IHMP), 0 when the method has none
    int primitive = -1;               ///< Primitive index (IHMP, CMMP), -1 when none
};

/// The joints of one method along a path of targets.
struct ArmIkResult {
    std::string method;
    std::vector<ArmIkFrame> frames;
    int reachedCount() const;
    double maxPositionError() const;
};

/// The hand pose a learnt model reads for `target` (the coupling network, the decision models):
/// the target's, or for a target without an orientation its position with the hand's present
/// orientation at `previous` (an identity rotation is a pose no subject held).
Eigen::Isometry3d modelPose(const ArmModel& model, const ArmTarget& target, const ArmVector& previous);

/// Errors of configuration q against a target.
void measureFrame(const ArmModel& model, const ArmTarget& target, double tolerance, ArmIkFrame& frame);

}  // namespace sinergia::motion
