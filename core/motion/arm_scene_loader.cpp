#include "core/motion/arm_scene_loader.h"

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/scene/yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>

namespace sinergia::motion {
namespace {

namespace fs = std::filesystem;

DhRow readRow(const scene::YamlReader& reader, const YAML::Node& node, const std::string& path, bool tool)
{
    DhRow row;
    row.alpha = reader.number(reader.require(node, "alpha", path), path + ".alpha");
    row.a = reader.number(reader.require(node, "a", path), path + ".a");
    row.d = reader.number(reader.require(node, "d", path), path + ".d");
    if (node["offset"]) row.offset = reader.number(node["offset"], path + ".offset");
    if (tool) reader.rejectUnknownKeys(node, {"alpha", "a", "d", "offset"}, path);
    return row;
}

ArmModel readArm(const scene::YamlReader& reader, const YAML::Node& root)
{
    reader.rejectUnknownKeys(root, {"arm", "base", "dh", "tool", "masses"}, "");
    const std::string name = reader.text(reader.require(root, "arm", ""), "arm");
    const Eigen::Isometry3d base = root["base"] ? reader.pose(root["base"], "base") : Eigen::Isometry3d::Identity();
    const YAML::Node dh = reader.require(root, "dh", "");
    if (!dh.IsSequence() || int(dh.size()) != kArmDof)
        reader.fail(dh, "dh", "expected " + std::to_string(kArmDof) + " DH rows, one per joint");
    std::array<DhRow, kArmDof> rows;
    std::array<ArmJoint, kArmDof> joints;
    for (int i = 0; i < kArmDof; ++i) {
        const std::string path = "dh[" + std::to_string(i) + "]";
        const YAML::Node node = dh[size_t(i)];
        reader.rejectUnknownKeys(node, {"joint", "alpha", "a", "d", "offset", "lower", "upper"}, path);
        rows[size_t(i)] = readRow(reader, node, path, false);
        auto& j = joints[size_t(i)];
        j.name = reader.text(reader.require(node, "joint", path), path + ".joint");
        j.lower = reader.number(reader.require(node, "lower", path), path + ".lower");
        j.upper = reader.number(reader.require(node, "upper", path), path + ".upper");
        if (!(j.lower < j.upper)) reader.fail(node, path, "lower must be below upper");
    }
    const DhRow tool = root["tool"] ? readRow(reader, root["tool"], "tool", true) : DhRow{};
    std::array<double, 3> masses = {0.30, 0.20, 0.15};
    if (root["masses"]) {
        const auto m = reader.numbers(root["masses"], "masses", 3);
        for (size_t i = 0; i < 3; ++i) {
            if (!(m[i] > 0)) reader.fail(root["masses"], "masses", "masses must be positive");
            masses[i] = m[i];
        }
    }
    return ArmModel(name, base, rows, tool, joints, masses);
}

}  // namespace

ArmModel loadArmModel(const std::string& path)
{
    const YAML::Node root = scene::loadYamlFile(path);
    return readArm(scene::YamlReader(path), root);
}

ArmScene loadArmScene(const std::string& path)
{
    const YAML::Node root = scene::loadYamlFile(path);
    const scene::YamlReader reader(path);
    if (!root.IsMap()) reader.fail(root, "", "expected a map");
    if (!root["scene"]) {
        // a bare arm file: S6.8's task
        ArmScene s{fs::path(path).stem().string(), path, readArm(reader, root), {}, pepperHangingPosture(), Eigen::Vector3d(0.01, 1.0, 1.0)};
        s.circle = defaultCircleTask(s.model);
        s.hanging = s.model.clamped(s.hanging);
        return s;
    }
    reader.rejectUnknownKeys(root, {"scene", "arm", "hanging", "wall", "circle"}, "");
    const std::string armFile = reader.text(reader.require(root, "arm", ""), "arm");
    const fs::path armPath = fs::path(path).parent_path() / armFile;
    std::error_code missing;
    if (!fs::exists(armPath, missing)) reader.fail(root["arm"], "arm", "no arm file " + armPath.string());
    ArmScene s{reader.text(root["scene"], "scene"), path, loadArmModel(armPath.string()), {}, ArmVector::Zero(),
               Eigen::Vector3d(0.01, 1.0, 1.0)};
    s.circle = defaultCircleTask(s.model);
    const auto hanging = reader.numbers(reader.require(root, "hanging", ""), "hanging", kArmDof);
    for (int i = 0; i < kArmDof; ++i) s.hanging[i] = hanging[size_t(i)];
    if (!s.model.withinLimits(s.hanging)) reader.fail(root["hanging"], "hanging", "outside the arm's joint limits");
    if (root["wall"]) {
        const YAML::Node wall = root["wall"];
        reader.rejectUnknownKeys(wall, {"distance", "size"}, "wall");
        s.circle.wallDistance = reader.number(reader.require(wall, "distance", "wall"), "wall.distance");
        if (wall["size"]) s.wallSize = reader.vector3(wall["size"], "wall.size");
    }
    if (root["circle"]) {
        const YAML::Node c = root["circle"];
        reader.rejectUnknownKeys(c, {"centre", "radius", "period", "rate"}, "circle");
        s.circle.centre = reader.vector3(reader.require(c, "centre", "circle"), "circle.centre");
        s.circle.radius = reader.number(reader.require(c, "radius", "circle"), "circle.radius");
        if (c["period"]) s.circle.period = reader.number(c["period"], "circle.period");
        if (c["rate"]) s.circle.rate = reader.number(c["rate"], "circle.rate");
        if (!(s.circle.radius > 0)) reader.fail(c, "circle.radius", "must be positive");
        if (!(s.circle.period > 0)) reader.fail(c, "circle.period", "must be positive");
        if (!(s.circle.rate > 0)) reader.fail(c, "circle.rate", "must be positive");
        if (s.circle.period > limits::kMaxRecordingSeconds)
            reader.fail(c, "circle.period", "more than a day (" + std::to_string(limits::kMaxRecordingSeconds) + " s)");
        if (s.circle.rate > 1.0 / limits::kMinTrajectoryPeriod)
            reader.fail(c, "circle.rate", "above " + std::to_string(1.0 / limits::kMinTrajectoryPeriod) + " Hz");
        if (s.circle.rate * s.circle.period > double(limits::kMaxTrajectorySamples))
            reader.fail(c, "circle", "more than " + std::to_string(limits::kMaxTrajectorySamples) + " samples (period x rate)");
    }
    return s;
}

}  // namespace sinergia::motion
