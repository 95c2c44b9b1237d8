#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/planning/plan_report.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/experiments/plan_query.h"
#include "core/planning/path_io.h"
#include "core/planning/planner_registry.h"
#include "core/scene/scene_loader.h"

#include <filesystem>

namespace sinergia::cli {

int runPlanNewTask(const std::vector<std::string>& args, const Services& services)
{
    CliArgs cli(args, {{"task", "free", "seed", "threads", "time-limit", "queries", "select", "planner", "out", "motion-order"},
                       {"library"},
                       {},
                       1,
                       1,
                       "sinergia-cli plan-new-task SCENE --task NAME --free BASIS --library BASIS [--library BASIS]... "
                       "[--planner NAME] [--seed N] [--threads N] [--time-limit S] [--queries 100] [--select 10] "
                       "[--motion-order halving|in-order] [--out path.json]"});
    const auto motionOrder = readMotionOrder(cli);
    auto scene = scene::loadScene(cli.positionals()[0]);
    const std::string taskName = cli.required("task");
    const scene::TaskDefinition* task = scene->task(taskName);
    if (!task) throw InputError("", 0, "--task", "no task '" + taskName + "' in the scene");
    const std::string freeFile = cli.required("free");
    synergy::SynergyBasis free = synergy::readBasisJson(freeFile);
    const std::string freeName = free.name.empty() ? std::filesystem::path(freeFile).stem().string() : free.name;
    std::vector<synergy::SynergyBasis> library;
    std::vector<std::string> names;
    for (const auto& file : cli.all("library")) {
        library.push_back(synergy::readBasisJson(file));
        names.push_back(library.back().name.empty() ? std::filesystem::path(file).stem().string() : library.back().name);
    }
    if (library.empty()) throw InputError("", 0, "--library", "give at least one demonstrated basis");

    experiments::PlanQuery query;
    query.plan.motionOrder = motionOrder;
    query.kind = experiments::PlanQuery::Kind::NewTask;
    query.task = taskName;
    query.free = &free;
    query.freeName = freeName;
    for (size_t i = 0; i < library.size(); ++i) library[i].name = names[i];
    query.library = library;
    query.plan.planner = cli.option("planner").value_or("RRTConnect");
    query.plan.seed = static_cast<std::uint32_t>(cli.integer("seed", 1, 0, limits::kMaxSeed));
    query.plan.timeLimit = cli.number("time-limit", 10.0, limits::kMinTimeLimit, limits::kMaxTimeLimit);
    query.threads = static_cast<int>(cli.integer("threads", 0, 0, limits::kMaxThreads));
    query.queries.sampled = static_cast<int>(cli.integer("queries", 100, 1, limits::kMaxQueries));
    query.queries.selected = static_cast<int>(cli.integer("select", 10, 1, limits::kMaxQueries));
    const experiments::PlanOutcome outcome = experiments::runPlanQuery(*scene, services.planners, query);
    const experiments::NewTaskResult& result = *outcome.newTask;
    nlohmann::json json;
    json["task"] = task->name;
    json["with_free"] = planning::taskPlanJson(result.withFree);
    json["with_free"]["basis"] = freeName;
    json["with_free"]["queries_kept"] = result.queriesFree;
    nlohmann::json ranking = nlohmann::json::array();
    for (const auto& r : result.ranking) ranking.push_back({{"basis", r.name}, {"likeness", r.likeness}, {"log_likeness", r.logLikeness}});
    json["likeness_to_virtual_basis"] = ranking;
    if (!result.chosen.empty()) {
        json["chosen"] = result.chosen;
        json["with_chosen"] = planning::taskPlanJson(result.withChosen);
        json["with_chosen"]["queries_kept"] = result.queriesChosen;
    }
    if (auto out = cli.option("out"); out && result.withChosen.result.solved()) {
        planning::PathFile file;
        file.path = result.withChosen.result.path;
        file.metadata = {{"scene", planning::absoluteScenePath(scene->sourcePath())}, {"task", task->name}, {"basis", result.chosen},
                         {"procedure", "new task (seed 001, VI-B)"}, {"seed", query.plan.seed},
                         {"planner", query.plan.planner}, {"status", "exact"},
                         {"metrics", planning::metricsJson(result.withChosen.result)}};
        planning::writePathJson(*out, file);
        json["out"] = *out;
    }
    printJson(json);
    return result.withChosen.result.solved() ? kExitSuccess : kExitFailed;
}

}  // namespace sinergia::cli
