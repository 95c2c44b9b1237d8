#pragma once

#include "core/motion/arm_targets.h"

#include <array>

namespace sinergia::motion {

/// The minimum-total-potential-energy index of the TPE baseline (SEED_SPECS S6.10):
/// E(theta) = sum_i m_i g z_ci(theta) + 1/2 sum_j k_j (theta_j - theta_rest,j)^2, the centres of
/// mass at mid-link (upper arm, forearm, hand), minimised per frame subject to the hand position,
/// with the target's orientation (if any) as a soft term 1/2 K_o (w_o |e_R|)^2, w_o = 0.1 m/rad.
struct PotentialEnergyOptions {
    double gravity = 9.81;              ///< [m/s^2], along -z of the world
    double stiffness = 0.5;             ///< k_j [N m/rad]
    ArmVector rest = ArmVector::Zero(); ///< theta_rest: the hanging posture [rad]
    double orientationWeight = 0.1;     ///< w_o [m/rad]
    double orientationStiffness = 100.0;///< K_o of the soft orientation term [N/m]
    double positionPenalty = 1e6;       ///< the position constraint as a penalty [N/m]
    int maxIterations = 60;
    double tolerance = 1e-3;            ///< a target is reached within this distance [m]
};

/// The index above at q [J]: potential energy, plus the orientation term when `target` has one.
double potentialEnergy(const ArmModel& model, const ArmVector& q, const PotentialEnergyOptions& o);

/// One frame: minimises the index over the joints marked in `free` (the others keep their value
/// in `start`), from `start`, within the limits (Gauss-Newton on the position penalty and the
/// orientation term, the exact Hessian of the energy, backtracking line search).
ArmIkFrame solvePotentialEnergyFrame(const ArmModel& model, const ArmTarget& target, const ArmVector& start,
                                     const std::array<bool, kArmDof>& free, const PotentialEnergyOptions& o);

/// TPE along a path: every joint free, each frame warm-started from the previous one.
ArmIkResult solvePotentialEnergy(const ArmModel& model, const std::vector<ArmTarget>& targets, const ArmVector& start,
                                 const PotentialEnergyOptions& o);

}  // namespace sinergia::motion
