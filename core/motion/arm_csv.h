#pragma once

#include "core/motion/arm_targets.h"

#include <string>
#include <vector>

namespace sinergia::motion {

/// Reads hand targets from a CSV file: columns x, y, z [m] in the arm's world frame, optionally
/// `time` [s] (else 0.01 s apart), and optionally an orientation as roll, pitch, yaw [rad]
/// (R = Rz(yaw) Ry(pitch) Rx(roll)) or as a unit quaternion qw, qx, qy, qz.
/// @throws InputError naming the file, line and column: a missing x/y/z column, an incomplete
///         orientation, a cell that is not a number, a quaternion far from unit norm, no rows.
std::vector<ArmTarget> readArmTargets(const std::string& path);

/// Writes targets in the format readArmTargets reads (time, x, y, z, roll, pitch, yaw).
void writeArmTargets(const std::string& path, const std::vector<ArmTarget>& targets);

/// Writes joints along a path: time, one column per joint [rad], then reached (0/1),
/// position_error_m, orientation_error_rad, level (0: none) and primitive ("" when none).
void writeArmIkResult(const std::string& path, const std::vector<std::string>& jointNames,
                      const std::vector<ArmTarget>& targets, const ArmIkResult& result);

/// Writes a joint table: time, one column per joint [rad] (the joint-space table of DESIGN.md).
void writeArmJoints(const std::string& path, const std::vector<std::string>& jointNames, const std::vector<double>& times,
                    const std::vector<ArmVector>& joints);

}  // namespace sinergia::motion
