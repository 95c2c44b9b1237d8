#pragma once

#include "core/motion/arm_targets.h"

namespace sinergia::motion {

/// The least-norm baseline LNA (SEED_SPECS S6.10): resolved-rate IK on the 3-D hand position,
/// theta-dot = J_p^+ (x-dot_d + K_p (x_d - x)), J_p^+ the damped pseudo-inverse
/// J^T (J J^T + lambda^2 I)^-1, integrated from the start posture, joints clamped to their limits.
struct LeastNormOptions {
    double gain = 10.0;          ///< K_p [1/s]
    double damping = 0.01;       ///< lambda [m]
    double substep = 0.001;      ///< integration step [s]
    double defaultStep = 0.01;   ///< time between targets when the targets carry no times [s]
    double settleTime = 2.0;     ///< the rate law runs this long on the first target [s]
    double tolerance = 1e-3;     ///< a target is reached within this distance [m]
};

/// Joints along `targets` (their orientations are ignored), starting from `start` [rad].
ArmIkResult solveLeastNorm(const ArmModel& model, const std::vector<ArmTarget>& targets, const ArmVector& start,
                           const LeastNormOptions& options = {});

}  // namespace sinergia::motion
