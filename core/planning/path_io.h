#pragma once

#include "core/planning/joint_path.h"

#include <nlohmann/json.hpp>
#include <string>

namespace sinergia::planning {

/// A path file: joint names, waypoints and free-form metadata (scene, planner, seed, ...).
struct PathFile {
    JointPath path;
    nlohmann::json metadata = nlohmann::json::object();
};

/// {"joint_names": [...], "waypoints": [[...], ...], "metadata": {...}}, written atomically.
void writePathJson(const std::string& file, const PathFile& path);

/// @throws InputError naming the file and field for a missing field, a waypoint of the
///         wrong size or a value that is not a finite number.
PathFile readPathJson(const std::string& file);

/// The path file's JSON object, and back (errors name `source` as the file).
nlohmann::json pathToJson(const PathFile& path);
PathFile pathFromJson(const nlohmann::json& json, const std::string& source);

/// `scenePath` made absolute (for metadata.scene: a path file opens from any folder).
std::string absoluteScenePath(const std::string& scenePath);

/// metadata.scene of a path read from `pathFile`, as a path to open: absolute as it is;
/// relative, against the path file's folder (or, for older files, the working folder when
/// nothing is there); "" when the metadata names no scene.
std::string resolveScenePath(const PathFile& path, const std::string& pathFile);

/// CSV: header "index" (or "time" when `times` is given), then the joint names; one row per
/// waypoint; values in SI units (rad, m, s). Written atomically.
void writePathCsv(const std::string& file, const JointPath& path, const std::vector<double>* times = nullptr);

}  // namespace sinergia::planning
