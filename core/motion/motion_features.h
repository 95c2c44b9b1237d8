#pragma once

#include "core/motion/arm_model.h"
#include "core/motion/movement_primitives.h"

#include <array>

namespace sinergia::motion {

/// The five motion variables of seed 002 S3.1 at one path point, all >= 0, in the order
/// SR, EP, ER, WP, WR (SEED_SPECS S6.5's features):
/// - SR: angle between the upper arm and the shoulder -> target direction [rad];
/// - EP: |d(elbow, target) - forearm length (to the tool point)| [m];
/// - ER: |theta4 - theta4*|, theta4* the elbow angle that puts the tool at the target's distance
///   from the shoulder (law of cosines) [rad];
/// - WP: |d(shoulder, target) - d(shoulder, tool)| [m];
/// - WR: the hand -> target rotation about the forearm axis (swing-twist) [rad].
using MotionFeatures = std::array<double, kMotionVariableCount>;

/// Features of the arm at q (the posture before the step) towards `target` (world <- hand).
MotionFeatures motionFeatures(const ArmModel& model, const ArmVector& q, const Eigen::Isometry3d& target);

}  // namespace sinergia::motion
