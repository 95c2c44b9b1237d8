#include "core/scene/yaml_reader.h"

#include "core/common/error.h"
#include "core/geometry/pose.h"

#include <yaml-cpp/yaml.h>

#include "core/common/atomic_file.h"
#include "core/common/input_limits.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_set>
#include <sstream>
#include <utility>

namespace sinergia::scene {

namespace {

int lineOf(const YAML::Node& node) { return node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

/// Walks the whole document once (iteratively): map keys must be plain text and appear once
/// per map, nesting stays within limits::kMaxNestingDepth, at most kMaxNodes nodes. An alias is
/// the node it names (the same place in the text): walked once, so that aliases of aliases
/// (a "billion laughs" document) cost no more than their text.
void checkStructure(const YAML::Node& root, const std::string& path)
{
    constexpr long long kMaxNodes = 2'000'000;
    long long visited = 0;
    std::unordered_set<int> walked;  // text positions of the maps and lists walked
    std::vector<std::pair<YAML::Node, int>> stack{{root, 1}};
    while (!stack.empty()) {
        auto [node, depth] = stack.back();
        stack.pop_back();
        if ((node.IsMap() || node.IsSequence()) && node.Mark().pos >= 0 && !walked.insert(node.Mark().pos).second) continue;
        if (++visited > kMaxNodes)
            throw InputError(path, lineOf(node), "", "more than " + std::to_string(kMaxNodes) + " values");
        if (depth > limits::kMaxNestingDepth)
            throw InputError(path, lineOf(node), "", "nested deeper than " + std::to_string(limits::kMaxNestingDepth) + " levels");
        if (node.IsMap()) {
            std::set<std::string> keys;
            for (const auto& entry : node) {
                if (!entry.first.IsScalar())
                    throw InputError(path, lineOf(entry.first), "", "a key must be plain text, not a list or a map");
                const std::string& key = entry.first.Scalar();
                if (!keys.insert(key).second)
                    throw InputError(path, lineOf(entry.first), key, "given twice in the same map");
                stack.emplace_back(entry.second, depth + 1);
            }
        } else if (node.IsSequence()) {
            for (const auto& item : node) stack.emplace_back(item, depth + 1);
        }
    }
}

}  // namespace

YAML::Node loadYamlFile(const std::string& path, std::uintmax_t maxBytes)
{
    const std::string text = readTextFile(path, maxBytes);
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw InputError(path, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
    } catch (const YAML::Exception& e) {
        throw InputError(path, 0, "", std::string("cannot read: ") + e.what());
    }
    checkStructure(root, path);
    return root;
}

std::string formatLimit(double value)
{
    std::ostringstream text;
    text << value;
    return text.str();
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
        if (!entry.first.IsScalar()) fail(entry.first, path, "a key must be plain text");
        const std::string key = entry.first.Scalar();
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

double YamlReader::number(const YAML::Node& node, const std::string& path, double minimum, double maximum) const
{
    const double value = number(node, path);
    if (value < minimum || value > maximum)
        fail(node, path, node.Scalar() + " is outside [" + formatLimit(minimum) + ", " + formatLimit(maximum) + "]");
    return value;
}

long long YamlReader::integer(const YAML::Node& node, const std::string& path, long long minimum, long long maximum) const
{
    const double value = number(node, path);
    if (value != std::floor(value) || value < double(minimum) || value > double(maximum))
        fail(node, path, "expected a whole number in [" + std::to_string(minimum) + ", " + std::to_string(maximum) +
                             "], got '" + node.Scalar() + "'");
    return static_cast<long long>(value);
}

std::string YamlReader::text(const YAML::Node& node, const std::string& path) const
{
    if (!node.IsScalar()) fail(node, path, "expected a text value");
    if (!isValidUtf8(node.Scalar())) fail(node, path, "is not valid UTF-8 text");
    return node.Scalar();
}

std::string YamlReader::name(const YAML::Node& node, const std::string& path) const
{
    std::string value = text(node, path);
    if (value.empty()) fail(node, path, "must not be empty");
    if (value.size() > 256) fail(node, path, "is longer than 256 characters");
    return value;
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

Eigen::Vector3d YamlReader::vector3(const YAML::Node& node, const std::string& path, double minimum, double maximum) const
{
    const Eigen::Vector3d v = vector3(node, path);
    for (int k = 0; k < 3; ++k)
        if (v[k] < minimum || v[k] > maximum)
            fail(node, path + "[" + std::to_string(k) + "]",
                 formatLimit(v[k]) + " is outside [" + formatLimit(minimum) + ", " + formatLimit(maximum) + "]");
    return v;
}

Eigen::Isometry3d YamlReader::pose(const YAML::Node& node, const std::string& path) const
{
    rejectUnknownKeys(node, {"position", "rpy", "axis_angle", "quaternion"}, path);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    // larger coordinates break the collision library's arithmetic
    if (node["position"])
        pose.translation() = vector3(node["position"], path + ".position", -limits::kMaxCoordinate, limits::kMaxCoordinate);
    int rotations = 0;
    if (node["rpy"]) {
        Eigen::Vector3d rpy = vector3(node["rpy"], path + ".rpy", -1e3, 1e3);
        pose.linear() = geometry::rotationFromRpy(rpy.x(), rpy.y(), rpy.z());
        ++rotations;
    }
    if (node["axis_angle"]) {
        auto aa = numbers(node["axis_angle"], path + ".axis_angle", 4);
        for (double v : aa)
            if (!finiteWithin(v, 1e3)) fail(node["axis_angle"], path + ".axis_angle", "values must be within [-1000, 1000]");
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
