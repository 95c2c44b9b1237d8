#include "core/scene/scene_loader.h"

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/model/model_edit.h"
#include "core/model/urdf_loader.h"
#include "core/scene/kautham_problem.h"
#include "core/scene/yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <filesystem>

namespace sinergia::scene {
namespace fs = std::filesystem;
namespace {

std::string resolveRelative(const std::string& base, const std::string& path)
{
    fs::path p(path);
    return p.is_absolute() ? p.string() : (fs::path(base).parent_path() / p).lexically_normal().string();
}

geometry::Shape readShape(const YamlReader& reader, const YAML::Node& node, const std::string& path)
{
    geometry::Shape shape;
    const std::string kind = reader.text(reader.require(node, "shape", path), path + ".shape");
    if (kind == "box") {
        shape.kind = geometry::ShapeKind::Box;
        shape.size = reader.vector3(reader.require(node, "size", path), path + ".size");
        if ((shape.size.array() <= 0.0).any()) reader.fail(node["size"], path + ".size", "sides must be positive");
        shape.size = reader.vector3(node["size"], path + ".size", limits::kMinSize, limits::kMaxCoordinate);
    } else if (kind == "cylinder" || kind == "capsule") {
        shape.kind = kind == "cylinder" ? geometry::ShapeKind::Cylinder : geometry::ShapeKind::Capsule;
        shape.radius = reader.number(reader.require(node, "radius", path), path + ".radius");
        shape.length = reader.number(reader.require(node, "length", path), path + ".length");
        if (shape.radius <= 0.0 || shape.length < 0.0) reader.fail(node, path, "radius and length must be positive");
        shape.radius = reader.number(node["radius"], path + ".radius", limits::kMinSize, limits::kMaxCoordinate);
        shape.length = reader.number(node["length"], path + ".length", 0.0, limits::kMaxCoordinate);
    } else if (kind == "sphere") {
        shape.kind = geometry::ShapeKind::Sphere;
        shape.radius = reader.number(reader.require(node, "radius", path), path + ".radius");
        if (shape.radius <= 0.0) reader.fail(node["radius"], path + ".radius", "must be positive");
        shape.radius = reader.number(node["radius"], path + ".radius", limits::kMinSize, limits::kMaxCoordinate);
    } else if (kind == "mesh") {
        shape.kind = geometry::ShapeKind::Mesh;
        const YAML::Node file = reader.require(node, "file", path);
        shape.meshPath = resolveRelative(reader.file(), reader.text(file, path + ".file"));
        if (!fs::is_regular_file(shape.meshPath)) reader.fail(file, path + ".file", "no such file: " + shape.meshPath);
        if (node["scale"]) {
            shape.meshScale = reader.vector3(node["scale"], path + ".scale", -1e6, 1e6);
            if ((shape.meshScale.array().abs() < 1e-9).any()) reader.fail(node["scale"], path + ".scale", "a factor is zero");
        }
    } else {
        reader.fail(node["shape"], path + ".shape", "unknown shape '" + kind + "' (box, cylinder, capsule, sphere, mesh)");
    }
    return shape;
}

std::vector<SceneBody> readBodies(const YamlReader& reader, const YAML::Node& list, const std::string& key,
                                  bool graspable)
{
    std::vector<SceneBody> bodies;
    if (!list) return bodies;
    if (!list.IsSequence()) reader.fail(list, key, "expected a list");
    for (size_t i = 0; i < list.size(); ++i) {
        const std::string path = key + "[" + std::to_string(i) + "]";
        const YAML::Node node = list[i];
        reader.rejectUnknownKeys(node, {"name", "shape", "size", "radius", "length", "file", "scale", "pose", "color"}, path);
        SceneBody body;
        body.name = reader.name(reader.require(node, "name", path), path + ".name");
        body.graspable = graspable;
        body.shape.shape = readShape(reader, node, path);
        if (node["pose"]) body.shape.origin = reader.pose(node["pose"], path + ".pose");
        if (node["color"]) {
            auto c = reader.numbers(node["color"], path + ".color", 4);
            for (double v : c)
                if (v < 0.0 || v > 1.0) reader.fail(node["color"], path + ".color", "components must be in [0, 1]");
            body.shape.rgba = Eigen::Vector4f(float(c[0]), float(c[1]), float(c[2]), float(c[3]));
        }
        bodies.push_back(std::move(body));
    }
    return bodies;
}

Eigen::VectorXd readConfiguration(const YamlReader& reader, const YAML::Node& node, const std::string& path,
                                  const std::vector<SceneRobot>& robots)
{
    int dof = 0;
    for (const auto& r : robots) dof += r.model->dofCount();
    Eigen::VectorXd q(dof);
    if (node.IsSequence()) {
        auto values = reader.numbers(node, path, dof);
        q = Eigen::Map<Eigen::VectorXd>(values.data(), dof);
    } else if (node.IsMap()) {
        // per robot: {left: [...], right: [...]}, every robot given
        std::vector<std::string> names;
        for (const auto& r : robots) names.push_back(r.name);
        reader.rejectUnknownKeys(node, names, path);
        int offset = 0;
        for (const auto& r : robots) {
            auto values = reader.numbers(reader.require(node, r.name, path), path + "." + r.name, r.model->dofCount());
            for (int i = 0; i < r.model->dofCount(); ++i) q[offset + i] = values[i];
            offset += r.model->dofCount();
        }
    } else {
        reader.fail(node, path, "expected a list of joint values or a map from robot name to its values");
    }
    // within limits
    int offset = 0;
    for (const auto& r : robots) {
        for (int i = 0; i < r.model->dofCount(); ++i) {
            const auto& joint = r.model->joints()[r.model->dofJoint(i)];
            const double v = q[offset + i];
            if (v < joint.limits.lower - 1e-9 || v > joint.limits.upper + 1e-9)
                reader.fail(node, path, "joint '" + r.name + "/" + joint.name + "' = " + std::to_string(v) +
                                            " is outside its limits [" + std::to_string(joint.limits.lower) +
                                            ", " + std::to_string(joint.limits.upper) + "]");
        }
        offset += r.model->dofCount();
    }
    return q;
}

/// A robot's model as the scene changes it: `scale` (the whole robot about its root),
/// `base_joints` (a base that moves in the world: prismatic or revolute joints about axes of
/// the base frame, before the URDF's root) and `locked` (joints held at a value, out of the
/// configuration).
std::shared_ptr<const model::RobotModel> editRobot(const YamlReader& reader, const YAML::Node& node,
                                                   const std::string& field, const model::RobotModel& urdf,
                                                   model::RobotEdits& edits)
{
    std::shared_ptr<const model::RobotModel> robot;
    auto apply = [&](const YAML::Node& at, const std::string& key, auto&& edit) {
        try {
            robot = edit(robot ? *robot : urdf);
        } catch (const std::invalid_argument& e) {
            reader.fail(at, field + "." + key, e.what());
        }
    };
    if (const YAML::Node scale = node["scale"]) {
        const double factor = reader.number(scale, field + ".scale", 1e-6, 1e6);
        apply(scale, "scale", [&](const model::RobotModel& m) { return model::scaled(m, factor); });
        edits.scale = factor;
    }
    if (const YAML::Node list = node["base_joints"]) {
        if (!list.IsSequence()) reader.fail(list, field + ".base_joints", "expected a list of joints");
        if (list.size() > 6) reader.fail(list, field + ".base_joints", "at most 6 base joints");
        std::vector<model::BaseAxis> axes;
        for (size_t k = 0; k < list.size(); ++k) {
            const std::string path = field + ".base_joints[" + std::to_string(k) + "]";
            reader.rejectUnknownKeys(list[k], {"name", "type", "axis", "limits"}, path);
            model::BaseAxis axis;
            axis.name = reader.name(reader.require(list[k], "name", path), path + ".name");
            const std::string type = reader.text(reader.require(list[k], "type", path), path + ".type");
            if (type == "prismatic") axis.type = model::JointType::Prismatic;
            else if (type == "revolute") axis.type = model::JointType::Revolute;
            else reader.fail(list[k]["type"], path + ".type", "expected prismatic or revolute");
            axis.axis = reader.vector3(reader.require(list[k], "axis", path), path + ".axis", -1e3, 1e3);
            if (axis.axis.norm() < 1e-9) reader.fail(list[k]["axis"], path + ".axis", "axis is zero");
            auto range = reader.numbers(reader.require(list[k], "limits", path), path + ".limits", 2);
            for (double v : range)
                if (!finiteWithin(v, limits::kMaxCoordinate)) reader.fail(list[k]["limits"], path + ".limits", "values must be within [-1e6, 1e6]");
            if (range[0] > range[1]) reader.fail(list[k]["limits"], path + ".limits", "expected [lower, upper] with lower <= upper");
            axis.lower = range[0];
            axis.upper = range[1];
            axes.push_back(axis);
        }
        apply(list, "base_joints", [&](const model::RobotModel& m) { return model::withBaseJoints(m, axes); });
        edits.baseJoints = axes;
    }
    if (const YAML::Node locked = node["locked"]) {
        if (!locked.IsMap()) reader.fail(locked, field + ".locked", "expected a map from joint name to its value");
        std::vector<std::pair<std::string, double>> values;
        for (const auto& entry : locked) {
            const std::string joint = reader.text(entry.first, field + ".locked");
            values.emplace_back(joint, reader.number(entry.second, field + ".locked." + joint, -limits::kMaxCoordinate,
                                                     limits::kMaxCoordinate));
        }
        apply(locked, "locked", [&](const model::RobotModel& m) { return model::withLockedJoints(m, values); });
        edits.locked = values;
    }
    return robot ? robot : std::make_shared<const model::RobotModel>(urdf);
}

std::array<Eigen::Vector3d, 2> readHandPair(const YamlReader& reader, const YAML::Node& node, const std::string& path)
{
    reader.rejectUnknownKeys(node, {"left", "right"}, path);
    return {reader.vector3(reader.require(node, "left", path), path + ".left", -limits::kMaxCoordinate, limits::kMaxCoordinate),
            reader.vector3(reader.require(node, "right", path), path + ".right", -limits::kMaxCoordinate, limits::kMaxCoordinate)};
}

std::vector<TaskDefinition> readTasks(const YamlReader& reader, const YAML::Node& list)
{
    std::vector<TaskDefinition> tasks;
    if (!list) return tasks;
    if (!list.IsSequence()) reader.fail(list, "tasks", "expected a list");
    for (size_t i = 0; i < list.size(); ++i) {
        const std::string path = "tasks[" + std::to_string(i) + "]";
        const YAML::Node node = list[i];
        reader.rejectUnknownKeys(node, {"name", "description", "start", "goal", "start_area", "goal_area",
                                        "rotation_spread", "duration", "free_movement", "workspace_centre",
                                        "workspace_size", "demonstrated", "objects"},
                                 path);
        TaskDefinition task;
        task.name = reader.name(reader.require(node, "name", path), path + ".name");
        for (const auto& other : tasks)
            if (other.name == task.name) reader.fail(node["name"], path + ".name", "a task named '" + task.name + "' is given twice");
        if (node["description"]) task.description = reader.text(node["description"], path + ".description");
        if (node["free_movement"]) task.freeMovement = reader.boolean(node["free_movement"], path + ".free_movement");
        if (const YAML::Node objects = node["objects"]) {
            if (!objects.IsSequence()) reader.fail(objects, path + ".objects", "expected a list of object names");
            for (size_t k = 0; k < objects.size(); ++k)
                task.objects.push_back(reader.name(objects[k], path + ".objects[" + std::to_string(k) + "]"));
        }
        if (node["demonstrated"]) task.demonstrated = reader.boolean(node["demonstrated"], path + ".demonstrated");
        task.startConfiguration = reader.name(reader.require(node, "start", path), path + ".start");
        if (!task.freeMovement) task.goalConfiguration = reader.name(reader.require(node, "goal", path), path + ".goal");
        if (node["start_area"]) task.startArea = readHandPair(reader, node["start_area"], path + ".start_area");
        if (node["goal_area"]) task.goalArea = readHandPair(reader, node["goal_area"], path + ".goal_area");
        if (node["rotation_spread"])
            task.rotationSpread = reader.number(node["rotation_spread"], path + ".rotation_spread", 0.0, 2.0 * M_PI);
        if (node["duration"]) {
            auto d = reader.numbers(node["duration"], path + ".duration", 2);
            if (!(d[0] > 0.0 && d[0] <= d[1])) reader.fail(node["duration"], path + ".duration", "expected [min, max] with 0 < min <= max");
            // an execution is sampled at 50 Hz: an hour is 180 000 samples
            if (d[1] > 3600.0) reader.fail(node["duration"], path + ".duration", "at most 3600 s per execution");
            if (d[0] < 0.1) reader.fail(node["duration"], path + ".duration", "at least 0.1 s per execution");
            task.minDuration = d[0];
            task.maxDuration = d[1];
        }
        if (task.freeMovement) {
            task.workspaceCentre = readHandPair(reader, reader.require(node, "workspace_centre", path), path + ".workspace_centre");
            task.workspaceSize = readHandPair(reader, reader.require(node, "workspace_size", path), path + ".workspace_size");
        }
        tasks.push_back(std::move(task));
    }
    return tasks;
}

std::shared_ptr<const Scene> loadBareUrdf(const std::string& path)
{
    Scene::Description d;
    d.sourcePath = path;
    SceneRobot robot;
    robot.model = model::loadUrdf(path);
    robot.urdfPath = path;
    robot.name = robot.model->name().empty() ? fs::path(path).stem().string() : robot.model->name();
    d.name = robot.name;
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.model->dofCount());
    bool zeroWithin = true;
    for (int i = 0; i < robot.model->dofCount(); ++i) {
        const auto& l = robot.model->joints()[robot.model->dofJoint(i)].limits;
        zeroWithin = zeroWithin && l.lower <= 0.0 && 0.0 <= l.upper;
    }
    d.robots.push_back(std::move(robot));
    if (zeroWithin) d.configurations.emplace_back("zero", zero);
    return std::make_shared<const Scene>(std::move(d));
}

}  // namespace

namespace {
std::vector<std::string>& modelFolders()
{
    static std::vector<std::string> folders;
    return folders;
}
}  // namespace

void setKauthamModelFolders(std::vector<std::string> folders) { modelFolders() = std::move(folders); }
const std::vector<std::string>& kauthamModelFolders() { return modelFolders(); }

std::shared_ptr<const Scene> loadScene(const std::string& path)
{
    checkInputFile(path, limits::kMaxYamlBytes);
    std::string extension = fs::path(path).extension().string();
    for (auto& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension == ".urdf") return loadBareUrdf(path);
    if (isKauthamProblem(path)) return loadKauthamScene(path, modelFolders());

    const YAML::Node root = loadYamlFile(path);
    YamlReader reader(path);
    if (!root.IsMap()) throw InputError(path, 1, "", "a scene file is a YAML map (scene, robots, obstacles, ...)");
    if (root["arm"] && !root["robots"])
        reader.fail(root["arm"], "arm",
                    "this is an arm scene (seed 002's human-like IK), not a planning scene: `sinergia-cli arm ik|train` and "
                    "`reproduce --study human-like-ik` read it, and the window's Arm tab opens it (Open arm scene...)");
    // the project's other JSON files, passed where a scene is read
    if (const YAML::Node format = root["format"]; format && format.IsScalar() && format.Scalar() == "sinergia-session")
        reader.fail(format, "format",
                    "this is a Sinergia session, not a scene: the window opens it (`sinergia FILE`), and its `scene` field "
                    "names the scene the commands read");
    if (root["waypoints"] && root["joint_names"] && !root["robots"])
        reader.fail(root["waypoints"], "waypoints",
                    "this is a path file, not a scene: `validate SCENE FILE`, `humanlike SCENE FILE` and `export FILE` read it");
    reader.rejectUnknownKeys(root, {"scene", "description", "motion_resolution", "mesh_paths", "robots",
                                    "obstacles", "objects", "allowed_collisions", "configurations", "tasks", "velocity_partition"},
                             "");

    Scene::Description d;
    d.sourcePath = path;
    d.name = reader.name(reader.require(root, "scene", ""), "scene");
    if (root["motion_resolution"]) d.motionResolution = reader.number(root["motion_resolution"], "motion_resolution");
    if (!(d.motionResolution > 0.0)) reader.fail(root["motion_resolution"], "motion_resolution", "must be positive");
    // finer resolutions make one motion check millions of states (limits::kMaxMotionSteps)
    if (root["motion_resolution"])
        d.motionResolution = reader.number(root["motion_resolution"], "motion_resolution", limits::kMinMotionResolution, 10.0);

    model::MeshSearchPaths searchPaths;
    if (const YAML::Node paths = root["mesh_paths"]) {
        if (!paths.IsSequence()) reader.fail(paths, "mesh_paths", "expected a list of folders");
        for (size_t i = 0; i < paths.size(); ++i)
            searchPaths.directories.push_back(
                resolveRelative(path, reader.text(paths[i], "mesh_paths[" + std::to_string(i) + "]")));
    }

    const YAML::Node robots = reader.require(root, "robots", "");
    if (!robots.IsSequence() || robots.size() == 0) reader.fail(robots, "robots", "expected a non-empty list");
    if (robots.size() > 64) reader.fail(robots, "robots", "more than 64 robots (the limit)");
    int dofs = 0;
    for (size_t i = 0; i < robots.size(); ++i) {
        const std::string field = "robots[" + std::to_string(i) + "]";
        const YAML::Node node = robots[i];
        reader.rejectUnknownKeys(node, {"name", "urdf", "base", "scale", "base_joints", "locked"}, field);
        SceneRobot robot;
        robot.name = reader.name(reader.require(node, "name", field), field + ".name");
        if (robot.name.find('/') != std::string::npos) reader.fail(node["name"], field + ".name", "must not contain '/'");
        const YAML::Node urdf = reader.require(node, "urdf", field);
        robot.urdfPath = resolveRelative(path, reader.text(urdf, field + ".urdf"));
        try {
            robot.model = model::loadUrdf(robot.urdfPath, searchPaths);
        } catch (const InputError& e) {
            reader.fail(urdf, field + ".urdf", e.what());
        }
        if (node["base"]) robot.base = reader.pose(node["base"], field + ".base");
        robot.model = editRobot(reader, node, field, *robot.model, robot.edits);
        dofs += robot.model->dofCount();
        if (dofs > limits::kMaxJoints)
            reader.fail(node, field, "the scene's robots have more than " + std::to_string(limits::kMaxJoints) + " joints (the limit)");
        d.robots.push_back(std::move(robot));
    }

    d.obstacles = readBodies(reader, root["obstacles"], "obstacles", false);
    d.objects = readBodies(reader, root["objects"], "objects", true);

    if (const YAML::Node allowed = root["allowed_collisions"]) {
        if (!allowed.IsSequence()) reader.fail(allowed, "allowed_collisions", "expected a list of [name, name] pairs");
        for (size_t i = 0; i < allowed.size(); ++i) {
            const std::string field = "allowed_collisions[" + std::to_string(i) + "]";
            if (!allowed[i].IsSequence() || allowed[i].size() != 2) reader.fail(allowed[i], field, "expected [name, name]");
            d.allowedCollisions.emplace_back(reader.name(allowed[i][0], field), reader.name(allowed[i][1], field));
        }
    }

    if (const YAML::Node configurations = root["configurations"]) {
        if (!configurations.IsMap()) reader.fail(configurations, "configurations", "expected a map from name to joint values");
        for (const auto& entry : configurations) {
            const std::string name = reader.name(entry.first, "configurations");
            d.configurations.emplace_back(
                name, readConfiguration(reader, entry.second, "configurations." + name, d.robots));
        }
    }
    d.tasks = readTasks(reader, root["tasks"]);
    if (const YAML::Node partition = root["velocity_partition"]) {
        d.velocityPartitionPath = resolveRelative(path, reader.text(partition, "velocity_partition"));
        if (!fs::is_regular_file(d.velocityPartitionPath))
            reader.fail(partition, "velocity_partition", "no such file: " + d.velocityPartitionPath);
    }
    try {
        return std::make_shared<const Scene>(std::move(d));
    } catch (const InputError& e) {
        // the scene's own consistency checks: give the line of the section at fault
        const std::string section = e.field().substr(0, e.field().find('.'));
        const YAML::Node node = root[section];
        throw InputError(path, node && node.Mark().line >= 0 ? node.Mark().line + 1 : 0, e.field(), e.message());
    }
}

}  // namespace sinergia::scene
