#include "core/planning/path_io.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_file.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace sinergia::planning {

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
    writeFileAtomically(file, pathToJson(path).dump(2) + "\n");
}

PathFile readPathJson(const std::string& file)
{
    return pathFromJson(readJsonFile(file), file);
}

PathFile pathFromJson(const nlohmann::json& json, const std::string& file)
{
    if (!json.is_object()) throw InputError(file, 0, "", "a path file is a JSON object");
    PathFile result;
    if (!json.contains("joint_names") || !json["joint_names"].is_array())
        throw InputError(file, 0, "joint_names", "missing or not a list");
    for (const auto& name : json["joint_names"]) {
        if (!name.is_string()) throw InputError(file, 0, "joint_names", "names must be text");
        result.path.jointNames.push_back(name.get<std::string>());
    }
    if (!json.contains("waypoints") || !json["waypoints"].is_array())
        throw InputError(file, 0, "waypoints", "missing or not a list");
    const size_t n = result.path.jointNames.size();
    for (size_t i = 0; i < json["waypoints"].size(); ++i) {
        const auto& w = json["waypoints"][i];
        const std::string field = "waypoints[" + std::to_string(i) + "]";
        if (!w.is_array() || w.size() != n)
            throw InputError(file, 0, field, "expected " + std::to_string(n) + " numbers");
        Eigen::VectorXd q(static_cast<Eigen::Index>(n));
        for (size_t j = 0; j < n; ++j) {
            if (!w[j].is_number() || !std::isfinite(w[j].get<double>()))
                throw InputError(file, 0, field, "value " + std::to_string(j) + " is not a finite number");
            q[static_cast<Eigen::Index>(j)] = w[j].get<double>();
        }
        result.path.waypoints.push_back(q);
    }
    if (json.contains("metadata")) result.metadata = json["metadata"];
    return result;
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
