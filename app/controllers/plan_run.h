#pragma once

#include "core/planning/joint_path.h"
#include "core/planning/motion_planner.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace sinergia {
class JsonFields;
}

namespace sinergia::app {

/// What a user asked a planning run to do: point to point (start -> goal), a task's queries, or
/// start -> any of several goals.
struct PlanSettings {
    std::string planner = "RRTConnect";
    std::map<std::string, std::string> params;  ///< as edited; checked by the registry
    std::uint32_t seed = 1;
    double timeLimit = 10.0;  ///< [s]
    bool simplify = false;    ///< shortcut the path after planning (kept only when not longer)
    int threads = 1;          ///< task runs: planner threads (any number gives the same result, planTask)
    std::string task;         ///< empty: point to point between the start and goal configurations
    std::string basis;        ///< name of a session basis to plan in its subspace, kMostAlike, or empty: full space
    int queries = 100;        ///< task runs: N_c
    int select = 10;          ///< task runs: n_c
    /// Grasp goals of the session (GraspSet) to plan to, any of them: a multi-goal run from the
    /// start (seed 000's grasps); empty: not. `task` and `basis` are not used then.
    std::vector<std::string> goals;
    std::string guidance = "proper";  ///< multi-goal SynergyRRTConnect runs: one of planning::kGuidanceNames
    planning::MotionCheckOrder motionOrder = planning::MotionCheckOrder::Halving;
    planning::JointMetric metric = planning::JointMetric::Radians;
};

/// PlanSettings::basis for the new-task procedure: plan with the "free" basis, then with the
/// library basis most alike to that path's virtual basis (seed 001, section VI-B).
inline const char* const kMostAlike = "(most alike)";

/// One run of this session, with its result.
struct PlanRun {
    int id = 0;
    PlanSettings settings;
    planning::PlanStatus status = planning::PlanStatus::Error;
    std::string message;
    nlohmann::json metrics = nlohmann::json::object();  ///< as `sinergia-cli plan` prints them
    planning::JointPath path;       ///< empty unless solved
    double humanLikeness = std::numeric_limits<double>::quiet_NaN();  ///< Q_P, NaN without a partition
    std::vector<double> eta;        ///< per path segment, empty without a partition
    bool solved() const { return status == planning::PlanStatus::Exact && !path.empty(); }
};

/// Refuses a member of `object` not in `known`, naming it under `field` ("" at the top) and
/// listing the known ones (the session's readers).
void rejectUnknownFields(const JsonFields& fields, const nlohmann::json& object, const std::string& field,
                         const std::set<std::string>& known);

nlohmann::json planSettingsToJson(const PlanSettings& settings);
/// @throws InputError naming `source` and the field under `field` for a wrong type, an unknown
/// field or a value out of range (as the CLI's options are bounded).
PlanSettings planSettingsFromJson(const nlohmann::json& json, const std::string& source = "",
                                  const std::string& field = "plan_settings");
nlohmann::json planRunToJson(const PlanRun& run);
/// The largest run id a session holds (its next run's id must still fit an int).
inline constexpr int kMaxRunId = std::numeric_limits<int>::max() - 1;
/// @throws InputError naming `source` and the field under `field` for a malformed run. Its path
/// is checked against a scene by the caller (Workbench::fromJson).
PlanRun planRunFromJson(const nlohmann::json& json, const std::string& source, const std::string& field = "runs[0]");

}  // namespace sinergia::app
