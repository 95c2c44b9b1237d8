#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/version.h"
#include "core/planning/motion_planner.h"
#include "core/planning/path_io.h"
#include "core/planning/planner_registry.h"
#include "core/planning/planning_space.h"
#include "core/scene/scene_loader.h"

#include <thread>

namespace sinergia::cli {
namespace {

std::map<std::string, std::string> parseParams(const std::vector<std::string>& items)
{
    std::map<std::string, std::string> params;
    for (const auto& item : items) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError("", 0, "--param", "expected key=value, got '" + item + "'");
        params[item.substr(0, eq)] = item.substr(eq + 1);
    }
    return params;
}

nlohmann::json metricsJson(const planning::PlanResult& result)
{
    const auto& m = result.metrics;
    return {{"time_s", m.timeSeconds},
            {"iterations", m.iterations},
            {"tree_nodes", m.treeNodes},
            {"collision_checks", m.collisionChecks},
            {"motion_checks", m.motionChecks},
            {"valid_segments", m.validSegments},
            {"length_rad", m.lengthRad},
            {"peak_memory_mb", m.peakMemoryMb},
            {"simplify_time_s", m.simplifySeconds},
            {"simplify_collision_checks", m.simplifyChecks},
            {"length_before_simplify_rad", m.lengthBeforeSimplifyRad}};
}

}  // namespace

int runPlan(const std::vector<std::string>& args, const Services& services)
{
    CliArgs cli(args, {{"start", "goal", "planner", "seed", "time-limit", "out"},
                       {"param"},
                       {"simplify"},
                       1,
                       1,
                       "sinergia-cli plan SCENE --start NAME|q --goal NAME|q [--planner NAME] [--param k=v]... "
                       "[--seed N] [--time-limit S] [--simplify] [--out path.json]"});
    auto scene = scene::loadScene(cli.positionals()[0]);
    const Eigen::VectorXd start = scene->parseConfiguration(cli.required("start"), "--start");
    const Eigen::VectorXd goal = scene->parseConfiguration(cli.required("goal"), "--goal");

    planning::PlanRequest request;
    request.planner = cli.option("planner").value_or("RRTConnect");
    request.params = parseParams(cli.all("param"));
    request.seed = static_cast<std::uint32_t>(cli.integer("seed", 1, 0, 4294967295LL));
    request.timeLimit = cli.number("time-limit", 10.0, 1e-3, 1e6);
    request.simplify = cli.flag("simplify");
    services.planners.resolveParams(request.planner, request.params);  // bad input before any work

    collision::CollisionWorld world(scene);
    planning::JointSpace space(*scene);
    const planning::PlanResult result = planning::planMotion(world, space, services.planners, start, goal, request);

    nlohmann::json json = metricsJson(result);
    json["status"] = planning::planStatusName(result.status);
    if (!result.message.empty()) json["message"] = result.message;
    json["planner"] = request.planner;
    json["seed"] = request.seed;
    json["time_limit_s"] = request.timeLimit;
    json["motion_resolution"] = result.motionResolution;
    json["waypoints"] = result.path.waypoints.size();
    json["simplified"] = request.simplify;

    if (auto out = cli.option("out"); out && !result.path.empty()) {
        planning::PathFile file;
        file.path = result.path;
        file.metadata = {{"scene", scene->sourcePath()},
                         {"scene_name", scene->name()},
                         {"planner", request.planner},
                         {"parameters", result.usedParams},
                         {"seed", request.seed},
                         {"time_limit_s", request.timeLimit},
                         {"motion_resolution", result.motionResolution},
                         {"simplified", request.simplify},
                         {"status", planning::planStatusName(result.status)},
                         {"metrics", metricsJson(result)},
                         {"space", space.kind()},
                         {"program", "sinergia-cli"},
                         {"version", kVersion},
                         {"hardware_threads", std::thread::hardware_concurrency()}};
        planning::writePathJson(*out, file);
        json["out"] = *out;
    }
    printJson(json);
    return result.solved() ? kExitSuccess : kExitFailed;
}

}  // namespace sinergia::cli
