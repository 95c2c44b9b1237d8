#pragma once

#include "core/motion/arm_scene.h"

#include <string>

namespace sinergia::motion {

/// Reads an arm robot file (a DH table, see scenes/pepper_arm/pepper_right_arm.yaml).
/// @throws InputError naming the file, line and field: a missing or unknown field, not exactly
///         five DH rows, lower >= upper, a non-positive mass.
ArmModel loadArmModel(const std::string& path);

/// Reads an arm scene (scenes/pepper_arm/scene.yaml): the arm file (relative to the scene), the
/// hanging posture, the wall and the circle; or a bare arm file, with S6.8's default task.
/// @throws InputError as loadArmModel, and for a hanging posture outside the limits.
ArmScene loadArmScene(const std::string& path);

}  // namespace sinergia::motion
