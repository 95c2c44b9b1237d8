#pragma once

#include "core/planning/path_io.h"
#include "core/trajectory/exporters.h"

#include <nlohmann/json.hpp>
#include <string>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::trajectory {

/// How a planned path goes to a controller file.
struct PathExportOptions {
    std::string format = "json";     ///< json, csv, ros-yaml, urscript
    bool timed = true;               ///< json and csv may also be written untimed, as planned
    double period = 0.008;           ///< [s]
    double velocityScale = 1.0;      ///< of the URDF velocity limits, in (0, 1]
    double acceleration = 2.0;       ///< [rad/s^2]
    double accelerationScale = 1.0;  ///< in (0, 1]
    bool timeOptimal = true;         ///< time-optimal through blends (trapezoids when it fails); false: trapezoids
    double maxDeviation = 0.05;      ///< [rad] of the blends at the waypoints
    std::string arm;                 ///< ros-yaml: one robot's joints (empty: all); urscript: required
    bool derivatives = false;        ///< csv: velocities and accelerations too
    bool allowApproximate = false;
    UrScriptOptions urscript;
};

/// Exports a path file: untimed (json, csv) as planned, or timed under the scene's limits (the
/// faster of the time-optimal timing and trapezoids), resampled at the period, checked for
/// collisions (in the task's scene when the path names a task) and written atomically; a timed
/// trajectory whose samples collide is not written. Shared by `sinergia-cli export` and the workbench.
/// @returns the report `sinergia-cli export` prints (out, format, samples, duration_s, method,
///          limit ratios, collision_free, written, collision, default_velocity_limit_joints, ...).
/// @throws InputError for an unknown format, an approximate path without allowApproximate, a
///         path of other joints than the scene's or outside their limits, a task the scene has not, a timed export without a scene, or a URScript export without an arm.
/// @param scene the scene the path was planned in (may be null for untimed exports)
nlohmann::json exportPath(const planning::PathFile& file, const scene::Scene* scene, const std::string& source,
                          const std::string& out, const PathExportOptions& options);

}  // namespace sinergia::trajectory
