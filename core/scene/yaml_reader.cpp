#include "core/scene/yaml_reader.h"

#include "core/common/error.h"
#include "core/geometry/pose.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

namespace sinergia::scene {

YAML::Node loadYamlFile(const std::string& path)
{
    try {
        return YAML::LoadFile(path);
    } catch (const YAML::ParserException& e) {
        throw InputError(path, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
    } catch (const YAML::Exception& e) {
        throw InputError(path, 0, "", std::string("cannot read: ") + e.what());
    }
}

void YamlReader::fail(const YAML::Node& node, const std::string& path, const std::string& message) const
{
    const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw InputError(m_file, line, path, message);
}

YAML::Node YamlReader::require(const YAML::Node& map, const std::string& key, const std::string& path) const
{
    const std::string field = path.empty() ? key : path + "." + key;
    if (!map.IsMap()) fail(map, path, "expected a map with the field '" + key + "'");
    YAML::Node child = map[key];
    if (!child.IsDefined() || child.IsNull()) fail(map, field, "missing field");
    return child;
}

void YamlReader::rejectUnknownKeys(const YAML::Node& map, const std::vector<std::string>& known,
                                   const std::string& path) const
{
    if (!map.IsMap()) fail(map, path, "expected a map");
    for (const auto& entry : map) {
        const std::string key = entry.first.as<std::string>();
        if (std::find(known.begin(), known.end(), key) == known.end()) {
            std::string list;
            for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
            fail(entry.first, path.empty() ? key : path + "." + key, "unknown field (known: " + list + ")");
        }
    }
}

double YamlReader::number(const YAML::Node& node, const std::string& path) const
{
    if (!node.IsScalar()) fail(node, path, "expected a number");
    double value = 0.0;
    if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value))
        fail(node, path, "expected a finite number, got '" + node.Scalar() + "'");
    return value;
}

std::string YamlReader::text(const YAML::Node& node, const std::string& path) const
{
    if (!node.IsScalar()) fail(node, path, "expected a text value");
    return node.Scalar();
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& path) const
{
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
        fail(node, path, "expected true or false");
    return value;
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, const std::string& path, int size) const
{
    if (!node.IsSequence()) fail(node, path, "expected a list of numbers");
    if (size >= 0 && static_cast<int>(node.size()) != size)
        fail(node, path, "expected " + std::to_string(size) + " numbers, got " + std::to_string(node.size()));
    std::vector<double> values;
    for (size_t i = 0; i < node.size(); ++i)
        values.push_back(number(node[i], path + "[" + std::to_string(i) + "]"));
    return values;
}

Eigen::Vector3d YamlReader::vector3(const YAML::Node& node, const std::string& path) const
{
    auto v = numbers(node, path, 3);
    return {v[0], v[1], v[2]};
}

Eigen::Isometry3d YamlReader::pose(const YAML::Node& node, const std::string& path) const
{
    rejectUnknownKeys(node, {"position", "rpy", "axis_angle", "quaternion"}, path);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (node["position"]) pose.translation() = vector3(node["position"], path + ".position");
    int rotations = 0;
    if (node["rpy"]) {
        Eigen::Vector3d rpy = vector3(node["rpy"], path + ".rpy");
        pose.linear() = geometry::rotationFromRpy(rpy.x(), rpy.y(), rpy.z());
        ++rotations;
    }
    if (node["axis_angle"]) {
        auto aa = numbers(node["axis_angle"], path + ".axis_angle", 4);
        Eigen::Vector3d axis(aa[0], aa[1], aa[2]);
        if (axis.norm() < 1e-12) fail(node["axis_angle"], path + ".axis_angle", "axis is zero");
        pose.linear() = Eigen::AngleAxisd(aa[3], axis.normalized()).toRotationMatrix();
        ++rotations;
    }
    if (node["quaternion"]) {
        auto wxyz = numbers(node["quaternion"], path + ".quaternion", 4);
        Eigen::Quaterniond quaternion(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
        if (std::abs(quaternion.norm() - 1.0) > 1e-3)
            fail(node["quaternion"], path + ".quaternion", "not a unit quaternion");
        pose.linear() = quaternion.normalized().toRotationMatrix();
        ++rotations;
    }
    if (rotations > 1) fail(node, path, "give one of rpy, axis_angle or quaternion, not several");
    return pose;
}

}  // namespace sinergia::scene
