#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/version.h"
#include "core/experiments/plan_query.h"
#include "core/planning/path_io.h"
#include "core/interop/kautham_import.h"
#include "core/planning/planner_registry.h"
#include "core/scene/kautham_problem.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/sector_partition.h"
#include "core/synergy/synergy_basis.h"
#include "core/synergy/velocity_partition.h"

#include <iostream>
#include <memory>
#include <optional>
#include <thread>
#include <tuple>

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


/// --partition, or the scene's Free-movement partition; empty when neither.
std::optional<synergy::VelocityPartition> partitionFor(const CliArgs& cli, const scene::Scene& scene)
{
    const std::string file = cli.option("partition").value_or(scene.velocityPartitionPath());
    if (file.empty()) return std::nullopt;
    synergy::VelocityPartition partition = synergy::readVelocityPartition(file);
    if (!synergy::partitionMatches(partition, scene.jointNames()))
        throw InputError(file, 0, "joint_names", "the partition's joints are not the scene's (another robot or another order)");
    return partition;
}

}  // namespace

planning::MotionCheckOrder readMotionOrder(const CliArgs& cli)
{
    return planning::motionCheckOrderFromName(cli.option("motion-order").value_or("halving"), "--motion-order");
}

planning::JointMetric readMetric(const CliArgs& cli, planning::JointMetric fallback)
{
    const auto name = cli.option("metric");
    return name ? planning::jointMetricFromName(*name, "--metric") : fallback;
}

int runPlan(const std::vector<std::string>& args, const Services& services)
{
    CliArgs cli(args, {{"start", "goal", "planner", "seed", "time-limit", "out", "task", "basis", "pmds", "queries",
                        "select", "threads", "partition", "resolution", "motion-order", "metric", "sectors", "sector-draw", "kernel-width", "query"},
                       {"param"},
                       {"simplify"},
                       1,
                       1,
                       "sinergia-cli plan SCENE --start NAME|q --goal NAME|q [--basis basis.json [--pmds Q] | --sectors sectors.json [--sector-draw demonstrations|gaussian|uniform] [--kernel-width 1]] [--planner NAME] "
                       "[--param k=v]... [--seed N] [--time-limit S] [--simplify] [--resolution RAD] "
                       "[--motion-order halving|in-order] [--metric radians|ranges] [--partition velocity.json] [--out path.json]\n"
                       "   or: sinergia-cli plan SCENE --task NAME [--basis basis.json] [--pmds Q] [--queries 100] "
                       "[--select 10] [--threads N] [--planner NAME] [--param k=v]... [--seed N] [--time-limit S] "
                       "[--resolution RAD] [--motion-order halving|in-order] [--metric radians|ranges] [--partition velocity.json] [--out path.json]\n"
                       "   or: sinergia-cli plan PROBLEM.xml --query N [--planner NAME] [--param k=v]... [--seed N] "
                       "[--time-limit S] [--resolution RAD] [--motion-order halving|in-order] [--metric radians|ranges] [--out path.json]   (a Kautham "
                       "problem's query N: its planner, parameters and controls unless given)\n"
                       "  --metric: the distance of nearest nodes and of a planner's range: radians (default), or ranges (each joint or\n"
                       "  coordinate divided by its range: every coordinate a unit interval)"});
    experiments::PlanQuery query;
    query.plan.planner = cli.option("planner").value_or("RRTConnect");
    query.plan.params = parseParams(cli.all("param"));
    query.plan.seed = static_cast<std::uint32_t>(cli.integer("seed", 1, 0, limits::kMaxSeed));
    query.plan.timeLimit = cli.number("time-limit", 10.0, limits::kMinTimeLimit, limits::kMaxTimeLimit);
    query.plan.simplify = cli.flag("simplify");
    query.motionResolution =
        cli.option("resolution") ? cli.number("resolution", 0.02, limits::kMinMotionResolution, limits::kMaxMotionResolution) : 0.0;
    query.plan.motionOrder = readMotionOrder(cli);
    query.plan.metric = readMetric(cli);
    std::optional<synergy::SynergyBasis> basis;
    std::shared_ptr<const scene::Scene> scene;
    nlohmann::json kautham;
    std::shared_ptr<const synergy::VelocityPartition> kauthamTree;  // the problem's SynergyTree
    if (cli.option("query")) {
        // a Kautham problem's query, planned as Kautham plans it: its planner and its controls
        for (const char* other : {"task", "start", "goal", "sectors", "basis"})
            if (cli.option(other)) throw InputError("", 0, "--query", std::string("plans the problem's query: drop --") + other);
        const std::string path = cli.positionals()[0];
        if (!scene::isKauthamProblem(path)) throw InputError(path, 0, "--query", "needs a Kautham problem (.xml)");
        const interop::KauthamPlan prepared =
            interop::prepareKauthamPlan(scene::readKauthamProblem(path, scene::kauthamModelFolders()), services.planners);
        const int n = static_cast<int>(cli.integer("query", 1, 1, 1 << 30));
        std::tie(query.start, query.goal) = prepared.query(n);
        for (const auto& w : prepared.warnings) std::cerr << "warning: " << w << "\n";
        const auto& settings = prepared.settings;
        if (!cli.option("planner")) {
            query.plan.planner = settings.plan.planner;
            for (const auto& [k, v] : settings.plan.params) query.plan.params.emplace(k, v);  // --param wins
        }
        if (!cli.option("time-limit")) query.plan.timeLimit = settings.plan.timeLimit;
        if (!cli.flag("simplify")) query.plan.simplify = settings.plan.simplify;
        scene = prepared.scene;
        basis = prepared.basis;
        kauthamTree = prepared.synergyTree;
        kautham = {{"problem", path},
                    {"query", n},
                    {"planner", settings.mapping},
                    {"controls", basis ? "synergy subspace of the controls" : prepared.controlsNote},
                    {"kautham_motion_step", prepared.kauthamMotionStep}};
    } else {
        scene = scene::loadScene(cli.positionals()[0]);
        if (auto file = cli.option("basis")) basis = synergy::readBasisJson(*file);
    }
    services.planners.resolveParams(query.plan.planner, query.plan.params);  // bad input before any work
    query.basis = basis ? &*basis : nullptr;
    query.pmds = static_cast<int>(cli.integer("pmds", 0, 0, limits::kMaxJoints));
    if (cli.option("pmds") && !basis) throw InputError("", 0, "--pmds", "chooses the PMDs of a basis: give --basis");
    // a mobile base: the arms in the synergies of the annular sector the base is in (seed 000)
    std::optional<synergy::SectorPartition> sectors;
    if (auto file = cli.option("sectors")) {
        if (basis) throw InputError("", 0, "--sectors", "plans in the sectors' bases: drop --basis");
        if (cli.option("task")) throw InputError("", 0, "--sectors", "plans start -> goal: drop --task");
        sectors = synergy::readSectorPartitionJson(*file);
        try {
            const planning::SectorSpace fits(*scene, *sectors);  // the partition's base and arm joints are the scene's
        } catch (const InputError& e) {
            throw inFile(e, *file);
        }
    }
    query.sectors = sectors ? &*sectors : nullptr;
    if (const auto draw = cli.option("sector-draw")) {
        if (!sectors) throw InputError("", 0, "--sector-draw", "draws from the sectors' boxes: give --sectors");
        query.sectorDraw = planning::sectorDrawFromName(*draw, "--sector-draw");
    }
    if (cli.option("kernel-width") && !sectors) throw InputError("", 0, "--kernel-width", "widens the draw from the sectors' demonstrations: give --sectors");
    query.sectorKernelWidth = readKernelWidth(cli, query.sectorDraw);
    if (cli.option("kernel-width") && sectors &&
        planning::effectiveSectorDraw(query.sectorDraw, *sectors) != planning::SectorDraw::Demonstrations)
        throw InputError(*cli.option("sectors"), 0, "--kernel-width",
                         "the partition keeps no demonstrated points (written before them), so its draw is the Gaussian's, which has no kernel");
    const std::optional<synergy::VelocityPartition> partition = partitionFor(cli, *scene);
    query.partition = partition ? &*partition : kauthamTree.get();
    const bool task = cli.option("task").has_value();
    if (task) {
        query.kind = experiments::PlanQuery::Kind::Task;
        query.task = *cli.option("task");
        if (!scene->task(query.task)) throw InputError("", 0, "--task", "no task '" + query.task + "' in the scene");
        query.threads = static_cast<int>(cli.integer("threads", 0, 0, limits::kMaxThreads));
        query.queries.sampled = static_cast<int>(cli.integer("queries", 100, 1, limits::kMaxQueries));
        query.queries.selected = static_cast<int>(cli.integer("select", 10, 1, limits::kMaxQueries));
        query.queries.progress = stderrProgress("plan: task queries sampled");
    } else if (kautham.is_null()) {
        query.start = scene->parseConfiguration(cli.required("start"), "--start");
        query.goal = scene->parseConfiguration(cli.required("goal"), "--goal");
        query.threads = 1;
    }
    const experiments::PlanOutcome outcome = experiments::runPlanQuery(*scene, services.planners, query);

    nlohmann::json json = outcome.metrics;
    json["status"] = planning::planStatusName(outcome.status);
    if (!outcome.message.empty()) json["message"] = outcome.message;
    json["planner"] = query.plan.planner;
    json["seed"] = query.plan.seed;
    json["time_limit_s"] = query.plan.timeLimit;
    json["motion_order"] = planning::motionCheckOrderName(query.plan.motionOrder);
    json["metric"] = planning::jointMetricName(query.plan.metric);
    json["basis"] = basis ? nlohmann::json(basis->name.empty() ? *cli.option("basis") : basis->name) : nlohmann::json(nullptr);
    if (!kautham.is_null()) json["kautham"] = kautham;
    if (sectors) {
        json["sectors"] = *cli.option("sectors");
        // what was drawn: a partition without the demonstrated points draws from the Gaussians
        const planning::SectorDraw drawn = planning::effectiveSectorDraw(query.sectorDraw, *sectors);
        json["sector_draw"] = planning::sectorDrawName(drawn);
        if (drawn == planning::SectorDraw::Demonstrations) json["kernel_width"] = query.sectorKernelWidth;
    }
    if (task) json["task"] = query.task;
    else {
        json["waypoints"] = outcome.path.waypoints.size();
        json["simplified"] = query.plan.simplify;
    }
    if (outcome.solved() && !json.contains("human_likeness")) json["human_likeness"] = nullptr;
    // the path of a solved run; point to point also keeps an approximate one (export refuses it unless asked)
    const bool keep = outcome.solved() || (!task && !basis && !sectors && outcome.status == planning::PlanStatus::Approximate);
    if (auto out = cli.option("out"); out && keep && !outcome.path.empty()) {
        planning::PathFile file;
        file.path = outcome.path;
        file.metadata = {{"scene", planning::absoluteScenePath(scene->sourcePath())},
                         {"scene_name", scene->name()},
                         {"planner", query.plan.planner},
                         {"parameters", outcome.usedParams},
                         {"seed", query.plan.seed},
                         {"time_limit_s", query.plan.timeLimit},
                         {"motion_resolution", outcome.motionResolution},
                         {"motion_order", planning::motionCheckOrderName(query.plan.motionOrder)},
                         {"metric", planning::jointMetricName(query.plan.metric)},
                         {"simplified", query.plan.simplify},
                         {"status", planning::planStatusName(outcome.status)},
                         {"metrics", outcome.metrics},
                         {"space", outcome.space},
                         {"program", "sinergia-cli"},
                         {"version", kVersion},
                         {"hardware_threads", std::thread::hardware_concurrency()}};
        if (task) file.metadata["task"] = query.task;
        if (basis) file.metadata["basis"] = json["basis"];
        if (sectors) file.metadata["sectors"] = json["sectors"];
        if (outcome.task) {
            file.metadata["pmds"] = outcome.task->pmds;
            file.metadata["winner"] = outcome.task->winner;
            file.metadata["threads"] = outcome.task->threads;
            file.metadata["path_in_subspace"] = outcome.task->pathInSubspace;
        }
        planning::writePathJson(*out, file);
        json["out"] = *out;
    }
    printJson(json);
    return outcome.solved() ? kExitSuccess : kExitFailed;
}

}  // namespace sinergia::cli
