#pragma once

#include "core/motion/ihmp.h"

#include <nlohmann/json.hpp>

#include <string>

namespace sinergia::motion {

/// A trained IHMP as a file: the planning levels' parameters, the decision model of each level
/// and the coupling network (IHMP), the pooled decision model (CMMP), the sets and frames per
/// model, what training reported, the arm it was trained for, and `provenance` (how the caller
/// made it: subjects, trials, seed, ...). JSON; numbers written so that they read back exactly,
/// so a loaded model solves as the trained one did.
struct IhmpModelFile {
    IhmpModel model;
    nlohmann::json provenance = nlohmann::json::object();
};

/// Writes `model` (trained for `arm`) to `path` atomically.
/// @throws InputError naming the path when it cannot be written.
void writeIhmpModel(const std::string& path, const ArmModel& arm, const IhmpModel& model,
                    const nlohmann::json& provenance = nlohmann::json::object());

/// The model as the JSON object writeIhmpModel writes.
nlohmann::json ihmpModelToJson(const ArmModel& arm, const IhmpModel& model, const nlohmann::json& provenance);

/// Reads a model file for `arm`.
/// @throws InputError naming the file and the field (e.g. `ihmp.decision.levels[1][0].marginals[2].rate`):
///         not JSON, another format, a missing or mistyped field, a value out of range (a
///         non-positive rate, an unknown primitive, sizes that disagree), or a model trained for
///         another arm (joint names, limits or DH table).
IhmpModelFile readIhmpModel(const std::string& path, const ArmModel& arm);

/// The same from a parsed document; `path` only names the source in errors.
IhmpModelFile ihmpModelFromJson(const nlohmann::json& json, const std::string& path, const ArmModel& arm);

}  // namespace sinergia::motion
