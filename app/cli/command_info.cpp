#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/collision/collision_world.h"
#include "core/planning/planner_registry.h"
#include "core/scene/scene_loader.h"

#include <algorithm>
#include <iomanip>
#include <iostream>

namespace sinergia::cli {
namespace {

nlohmann::json poseJson(const Eigen::Isometry3d& pose)
{
    Eigen::Quaterniond q(pose.linear());
    return {{"position", toJson(pose.translation())}, {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
}

nlohmann::json bodyJson(const scene::SceneBody& body)
{
    nlohmann::json json = {{"name", body.name},
                           {"shape", geometry::shapeKindName(body.shape.shape.kind)},
                           {"graspable", body.graspable},
                           {"pose", poseJson(body.shape.origin)}};
    return json;
}

nlohmann::json infoJson(const scene::Scene& scene, const collision::CollisionWorld& world)
{
    nlohmann::json json;
    json["scene"] = scene.name();
    json["source"] = scene.sourcePath();
    json["dof"] = scene.dofCount();
    json["joint_names"] = scene.jointNames();
    json["motion_resolution"] = scene.motionResolution();
    json["robots"] = nlohmann::json::array();
    for (const auto& robot : scene.robots()) {
        nlohmann::json joints = nlohmann::json::array();
        for (int i = 0; i < robot.model->dofCount(); ++i) {
            const auto& joint = robot.model->joints()[robot.model->dofJoint(i)];
            joints.push_back({{"name", joint.name},
                              {"type", model::jointTypeName(joint.type)},
                              {"lower", joint.limits.lower},
                              {"upper", joint.limits.upper},
                              {"velocity", joint.limits.velocity}});
        }
        nlohmann::json visualCollision = nlohmann::json::array();
        for (const auto& link : robot.model->links())
            if (link.collidesWithVisual) visualCollision.push_back(link.name);
        json["robots"].push_back({{"name", robot.name},
                                  {"urdf", robot.urdfPath},
                                  {"model", robot.model->name()},
                                  {"base", poseJson(robot.base)},
                                  {"links", robot.model->links().size()},
                                  {"joints", joints},
                                  {"collides_with_visual", visualCollision}});
    }
    json["obstacles"] = nlohmann::json::array();
    for (const auto& b : scene.obstacles()) json["obstacles"].push_back(bodyJson(b));
    json["objects"] = nlohmann::json::array();
    for (const auto& b : scene.objects()) json["objects"].push_back(bodyJson(b));
    json["configurations"] = nlohmann::json::object();
    for (const auto& [name, q] : scene.namedConfigurations()) json["configurations"][name] = toJson(q);

    std::map<std::string, int> excluded;
    const int n = static_cast<int>(world.bodies().size());
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b)
            if (!world.checked(a, b)) ++excluded[collision::exclusionReasonName(world.exclusion(a, b))];
    json["collision"] = {{"bodies", n}, {"checked_pairs", world.checkedPairCount()}, {"excluded_pairs", excluded}};
    return json;
}

}  // namespace

int runInfo(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{}, {}, {"json"}, 1, 1, "sinergia-cli info SCENE [--json]"});
    auto scene = scene::loadScene(cli.positionals()[0]);
    collision::CollisionWorld world(scene);
    const nlohmann::json json = infoJson(*scene, world);
    if (cli.flag("json")) {
        printJson(json);
        return kExitSuccess;
    }
    std::cout << "scene " << scene->name() << " (" << scene->sourcePath() << "), " << scene->dofCount()
              << " joints, motion resolution " << scene->motionResolution() << " rad\n";
    for (const auto& robot : json["robots"]) {
        std::cout << "robot " << robot["name"].get<std::string>() << " (" << robot["model"].get<std::string>()
                  << ", " << robot["links"] << " links)\n";
        // the name column as wide as the longest name
        size_t width = 24;
        for (const auto& j : robot["joints"]) width = std::max(width, j["name"].get<std::string>().size() + 2);
        for (const auto& j : robot["joints"])
            std::cout << "  " << std::left << std::setw(int(width)) << j["name"].get<std::string>() << std::setw(11)
                      << j["type"].get<std::string>() << "[" << j["lower"].get<double>() << ", "
                      << j["upper"].get<double>() << "] " << (j["type"] == "prismatic" ? "m, " : "rad, ")
                      << j["velocity"].get<double>() << (j["type"] == "prismatic" ? " m/s\n" : " rad/s\n");
        if (!robot["collides_with_visual"].empty()) {
            std::cout << "  links without a collision element, colliding with their visual geometry:";
            for (const auto& link : robot["collides_with_visual"]) std::cout << " " << link.get<std::string>();
            std::cout << "\n";
        }
    }
    for (const auto* key : {"obstacles", "objects"})
        for (const auto& b : json[key])
            std::cout << (std::string(key) == "objects" ? "object   " : "obstacle ") << b["name"].get<std::string>()
                      << " (" << b["shape"].get<std::string>() << ")\n";
    for (const auto& [name, q] : scene->namedConfigurations()) {
        std::cout << "configuration " << name << ":";
        for (Eigen::Index i = 0; i < q.size(); ++i) std::cout << (i ? ", " : " ") << q[i];
        std::cout << "\n";
    }
    std::cout << "collision: " << json["collision"]["bodies"] << " bodies, " << json["collision"]["checked_pairs"]
              << " checked pairs\n";
    return kExitSuccess;
}

int runPlanners(const std::vector<std::string>& args, const Services& services)
{
    CliArgs cli(args, {{}, {}, {"json"}, 0, 0, "sinergia-cli planners [--json]"});
    nlohmann::json json = nlohmann::json::array();
    for (const auto& planner : services.planners.planners()) {
        nlohmann::json params = nlohmann::json::array();
        for (const auto& p : planner.params) {
            params.push_back({{"name", p.name}, {"type", planning::paramTypeName(p.type)}, {"min", p.minimum},
                              {"max", p.maximum}, {"default", p.defaultValue}, {"help", p.help}});
            if (!p.minimumMeans.empty()) params.back()["min_means"] = p.minimumMeans;
        }
        json.push_back({{"name", planner.name}, {"description", planner.description}, {"params", params}});
    }
    if (cli.flag("json")) {
        printJson(json);
        return kExitSuccess;
    }
    for (const auto& planner : json) {
        std::cout << planner["name"].get<std::string>() << ": " << planner["description"].get<std::string>() << "\n";
        for (const auto& p : planner["params"])
            std::cout << "  " << p["name"].get<std::string>() << " (" << p["type"].get<std::string>() << ", ["
                      << p["min"] << ", " << p["max"] << "], default " << p["default"] << "): "
                      << p["help"].get<std::string>() << "\n";
    }
    return kExitSuccess;
}

}  // namespace sinergia::cli
