#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/planning/plan_report.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/version.h"
#include "core/planning/motion_planner.h"
#include "core/planning/path_io.h"
#include "core/planning/planner_registry.h"
#include "core/planning/planning_space.h"
#include "core/planning/synergy_space.h"
#include "core/planning/scene_task_plan.h"
#include "core/synergy/human_likeness.h"
#include "core/synergy/synergy_basis.h"
#include "core/scene/scene_loader.h"

#include <memory>
#include <optional>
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


nlohmann::json pathMetadata(const scene::Scene& scene, const planning::PlanRequest& request,
                            const planning::PlanResult& result, const char* space)
{
    return {{"scene", planning::absoluteScenePath(scene.sourcePath())},
            {"scene_name", scene.name()},
            {"planner", request.planner},
            {"parameters", result.usedParams},
            {"seed", request.seed},
            {"time_limit_s", request.timeLimit},
            {"motion_resolution", result.motionResolution},
            {"simplified", request.simplify},
            {"status", planning::planStatusName(result.status)},
            {"metrics", planning::metricsJson(result)},
            {"space", space},
            {"program", "sinergia-cli"},
            {"version", kVersion},
            {"hardware_threads", std::thread::hardware_concurrency()}};
}

/// Q_P of a solved path against --partition, or the scene's Free-movement partition; null when neither.
nlohmann::json humanLikenessOf(const CliArgs& cli, const scene::Scene& scene, const planning::JointPath& path)
{
    std::string file = cli.option("partition").value_or(scene.velocityPartitionPath());
    if (file.empty() || path.waypoints.size() < 2 || !(path.lengthL1() > 0)) return nullptr;
    const synergy::VelocityPartition partition = synergy::readPartitionJson(file);
    return synergy::humanLikeness(partition, path.waypoints, path.jointNames).index;
}

planning::PlanRequest planRequest(const CliArgs& cli, const planning::PlannerRegistry& planners)
{
    planning::PlanRequest request;
    request.planner = cli.option("planner").value_or("RRTConnect");
    request.params = parseParams(cli.all("param"));
    request.seed = static_cast<std::uint32_t>(cli.integer("seed", 1, 0, 4294967295LL));
    request.timeLimit = cli.number("time-limit", 10.0, 1e-3, 1e6);
    request.simplify = cli.flag("simplify");
    planners.resolveParams(request.planner, request.params);  // bad input before any work
    return request;
}

/// plan --task: task queries near the basis's subspace (or in the full space), planned in parallel.
int runTaskPlan(const CliArgs& cli, const Services& services)
{
    auto scene = scene::loadScene(cli.positionals()[0]);
    const std::string taskName = cli.required("task");
    const scene::TaskDefinition* task = scene->task(taskName);
    if (!task) throw InputError("", 0, "--task", "no task '" + taskName + "' in the scene");
    const planning::PlanRequest request = planRequest(cli, services.planners);
    planning::TaskPlanRequest taskRequest;
    taskRequest.plan = request;
    taskRequest.threads = static_cast<int>(cli.integer("threads", 0, 0, 1024));
    planning::TaskQueryOptions options;
    options.sampled = static_cast<int>(cli.integer("queries", 100, 1, 100000));
    options.selected = static_cast<int>(cli.integer("select", 10, 1, 100000));
    options.seed = request.seed;

    std::optional<synergy::SynergyBasis> basis;
    if (auto file = cli.option("basis")) basis = synergy::readBasisJson(*file);
    const planning::SceneTaskPlan plan =
        planning::planSceneTask(*scene, taskName, basis ? &*basis : nullptr, static_cast<int>(cli.integer("pmds", 0, 0, 1000)),
                                options, taskRequest, services.planners);
    const planning::TaskQuerySet& queries = plan.queries;

    nlohmann::json json;
    json["task"] = task->name;
    json["basis"] = basis ? nlohmann::json(basis->name.empty() ? *cli.option("basis") : basis->name) : nlohmann::json(nullptr);
    json["queries_sampled"] = queries.sampled;
    json["queries_valid"] = queries.valid;
    json["queries_kept"] = queries.kept;
    json["queries_planned"] = queries.queries.size();
    json["queries_rejected"] = {{"too_far", queries.tooFar}, {"projection_in_collision", queries.projectionInCollision},
                                {"segment_in_collision", queries.segmentInCollision}};
    json["mean_distance_to_subspace"] = queries.meanDistance;
    json["planner"] = request.planner;
    json["seed"] = request.seed;
    json["time_limit_s"] = request.timeLimit;
    if (!plan.result) {
        json["status"] = "no_query";
        json["message"] = "no sampled query was collision-free (with its projections) near the subspace";
        printJson(json);
        return kExitFailed;
    }
    const planning::TaskPlanResult& result = *plan.result;
    json.update(planning::taskPlanJson(result));
    json["motion_resolution"] = result.result.motionResolution;
    if (result.result.solved() && !result.validation.valid) json["invalid_reason"] = result.validation.reason;
    if (result.result.solved()) json["human_likeness"] = humanLikenessOf(cli, *scene, result.result.path);
    if (auto out = cli.option("out"); out && result.result.solved()) {
        planning::PathFile file;
        file.path = result.result.path;
        file.metadata = pathMetadata(*scene, request, result.result, plan.spaceKind);
        file.metadata["task"] = task->name;
        file.metadata["basis"] = json["basis"];
        file.metadata["pmds"] = result.pmds;
        file.metadata["winner"] = result.winner;
        file.metadata["threads"] = result.threads;
        file.metadata["path_in_subspace"] = result.pathInSubspace;
        planning::writePathJson(*out, file);
        json["out"] = *out;
    }
    printJson(json);
    return result.result.solved() && result.validation.valid ? kExitSuccess : kExitFailed;
}

}  // namespace

int runPlan(const std::vector<std::string>& args, const Services& services)
{
    CliArgs cli(args, {{"start", "goal", "planner", "seed", "time-limit", "out", "task", "basis", "pmds", "queries",
                        "select", "threads", "partition"},
                       {"param"},
                       {"simplify"},
                       1,
                       1,
                       "sinergia-cli plan SCENE --start NAME|q --goal NAME|q [--planner NAME] [--param k=v]... "
                       "[--seed N] [--time-limit S] [--simplify] [--partition velocity.json] [--out path.json]\n"
                       "   or: sinergia-cli plan SCENE --task NAME [--basis basis.json] [--pmds Q] [--queries 100] "
                       "[--select 10] [--threads N] [--planner NAME] [--seed N] [--time-limit S] [--out path.json]"});
    if (cli.option("task")) return runTaskPlan(cli, services);
    auto scene = scene::loadScene(cli.positionals()[0]);
    const Eigen::VectorXd start = scene->parseConfiguration(cli.required("start"), "--start");
    const Eigen::VectorXd goal = scene->parseConfiguration(cli.required("goal"), "--goal");

    const planning::PlanRequest request = planRequest(cli, services.planners);

    collision::CollisionWorld world(scene);
    planning::JointSpace space(*scene);
    const planning::PlanResult result = planning::planMotion(world, space, services.planners, start, goal, request);

    nlohmann::json json = planning::metricsJson(result);
    json["status"] = planning::planStatusName(result.status);
    if (!result.message.empty()) json["message"] = result.message;
    json["planner"] = request.planner;
    json["seed"] = request.seed;
    json["time_limit_s"] = request.timeLimit;
    json["motion_resolution"] = result.motionResolution;
    json["waypoints"] = result.path.waypoints.size();
    json["simplified"] = request.simplify;
    if (result.solved()) json["human_likeness"] = humanLikenessOf(cli, *scene, result.path);

    if (auto out = cli.option("out"); out && !result.path.empty()) {
        planning::PathFile file;
        file.path = result.path;
        file.metadata = pathMetadata(*scene, request, result, space.kind());
        planning::writePathJson(*out, file);
        json["out"] = *out;
    }
    printJson(json);
    return result.solved() ? kExitSuccess : kExitFailed;
}

}  // namespace sinergia::cli
