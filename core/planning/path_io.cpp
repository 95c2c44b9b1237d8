#include "core/planning/path_io.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/json_file.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace sinergia::planning {
namespace fs = std::filesystem;

nlohmann::json pathToJson(const PathFile& path)
{
    nlohmann::json json;
    json["joint_names"] = path.path.jointNames;
    nlohmann::json waypoints = nlohmann::json::array();
    for (const auto& w : path.path.waypoints) waypoints.push_back(std::vector<double>(w.data(), w.data() + w.size()));
    json["waypoints"] = std::move(waypoints);
    json["metadata"] = path.metadata;
    return json;
}

void writePathJson(const std::string& file, const PathFile& path)
{
    writeFileAtomically(file, dumpJson(pathToJson(path), 2) + "\n");
}

PathFile readPathJson(const std::string& file)
{
    return pathFromJson(readJsonFile(file), file);
}

PathFile pathFromJson(const nlohmann::json& json, const std::string& file)
{
    const JsonFields fields(file);
    if (!json.is_object()) fields.fail("", "a path file is a JSON object");
    PathFile result;
    result.path.jointNames = fields.names(fields.require(json, "joint_names", ""), "joint_names", size_t(limits::kMaxJoints));
    const auto& waypoints = fields.array(fields.require(json, "waypoints", ""), "waypoints", 10'000'000);
    const size_t n = result.path.jointNames.size();
    result.path.waypoints.reserve(waypoints.size());
    for (size_t i = 0; i < waypoints.size(); ++i) {
        const std::string field = "waypoints[" + std::to_string(i) + "]";
        const auto& w = waypoints[i];
        if (!w.is_array() || w.size() != n) fields.fail(field, "expected " + std::to_string(n) + " numbers");
        Eigen::VectorXd q(static_cast<Eigen::Index>(n));
        for (size_t j = 0; j < n; ++j) {
            if (!w[j].is_number()) fields.fail(field, "value " + std::to_string(j) + " is not a number");
            const double v = w[j].get<double>();
            if (!(std::abs(v) <= limits::kMaxCoordinate))
                fields.fail(field, "value " + std::to_string(j) + " is not finite or outside +-1e6");
            q[static_cast<Eigen::Index>(j)] = v;
        }
        result.path.waypoints.push_back(std::move(q));
    }
    if (json.contains("metadata") && !json["metadata"].is_null()) {  // sessions store paths with null metadata
        result.metadata = json["metadata"];
        if (!result.metadata.is_object()) fields.fail("metadata", "expected an object, got " + std::string(result.metadata.type_name()));
        // what the readers take from it: text where text is read
        for (const char* key : {"scene", "status", "task", "planner", "basis"})
            if (result.metadata.contains(key)) fields.text(result.metadata[key], std::string("metadata.") + key);
    }
    return result;
}

std::string absoluteScenePath(const std::string& scenePath)
{
    if (scenePath.empty()) return scenePath;
    std::error_code error;
    const fs::path absolute = fs::absolute(scenePath, error);
    return error ? scenePath : absolute.lexically_normal().string();
}

std::string resolveScenePath(const PathFile& path, const std::string& pathFile)
{
    const auto it = path.metadata.find("scene");
    if (it == path.metadata.end() || !it->is_string()) return {};
    const fs::path scene(it->get<std::string>());
    if (scene.empty() || scene.is_absolute()) return scene.string();
    // relative: to the path file's folder, or (older files) to the folder plan ran in
    const fs::path besideFile = (fs::path(pathFile).parent_path() / scene).lexically_normal();
    std::error_code error;
    if (fs::exists(besideFile, error)) return besideFile.string();
    return scene.string();
}

void writePathCsv(const std::string& file, const JointPath& path, const std::vector<double>* times)
{
    std::ostringstream out;
    out << std::setprecision(12);
    out << (times ? "time" : "index");
    for (const auto& name : path.jointNames) out << ',' << name;
    out << '\n';
    for (size_t i = 0; i < path.waypoints.size(); ++i) {
        if (times) out << (*times)[i];
        else out << i;
        for (Eigen::Index j = 0; j < path.waypoints[i].size(); ++j) out << ',' << path.waypoints[i][j];
        out << '\n';
    }
    writeFileAtomically(file, out.str());
}

}  // namespace sinergia::planning
