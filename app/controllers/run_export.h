#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace sinergia::app {

class Workbench;
struct PlanRun;

/// Exports a session run to `file` in `format` (json, csv, ros-yaml, urscript) with the CLI's
/// code (trajectory::exportPath, timed): the path file's metadata come from the run and the
/// session's scene; `arm` selects one robot's joints (ros-yaml; required for urscript).
/// Returns the export's report (`collision_free` among its fields).
/// @throws InputError for a run without a path, an unknown format or a failed export.
nlohmann::json exportRun(const Workbench& workbench, const PlanRun& run, const std::string& file, const std::string& format,
                         const std::string& arm = {});

}  // namespace sinergia::app
