#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/demos/bvh.h"
#include "core/demos/mapping.h"
#include "core/demos/mapping_report.h"
#include "core/demos/recording.h"
#include "core/demos/virtual_demonstrator.h"
#include "core/scene/scene_loader.h"

#include <memory>

namespace sinergia::cli {
namespace {

const scene::TaskDefinition& findTask(const scene::Scene& scene, const std::string& name)
{
    if (const auto* task = scene.task(name)) return *task;
    std::string known;
    for (const auto& t : scene.tasks()) known += (known.empty() ? "" : ", ") + t.name;
    throw InputError("", 0, "--task", "no task '" + name + "' in the scene (tasks: " + (known.empty() ? "none" : known) + ")");
}

int runRecord(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"task", "operators", "executions", "seed", "out"}, {}, {}, 1, 1,
                       "sinergia-cli demo record SCENE --task NAME [--operators 3] [--executions 10] [--seed N] --out rec.csv"});
    auto scene = scene::loadScene(cli.positionals()[0]);
    const auto& task = findTask(*scene, cli.required("task"));
    demos::DemonstratorOptions options;
    options.operators = static_cast<int>(cli.integer("operators", 3, 1, limits::kMaxOperators));
    options.executions = static_cast<int>(cli.integer("executions", 10, 1, limits::kMaxExecutions));
    demos::checkDemonstratorCounts(options, "--executions");
    options.seed = static_cast<std::uint32_t>(cli.integer("seed", 1, 0, limits::kMaxSeed));
    const std::string out = cli.required("out");
    options.progress = stderrProgress("demo record: executions");
    const demos::Recording recording = demos::recordDemonstrations(*scene, task, options);
    demos::writeRecordingCsv(out, recording);
    printJson({{"task", task.name}, {"operators", options.operators}, {"executions", options.executions},
               {"seed", options.seed}, {"samples", recording.samples.size()}, {"out", out}});
    return kExitSuccess;
}

int runMap(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"out", "reference", "task", "max-joint-speed"}, {}, {"collision-aware", "drop-colliding"}, 2, 2,
                       "sinergia-cli demo map SCENE rec.csv [--reference NAME|q] [--collision-aware [--task NAME] "
                       "[--drop-colliding]] [--max-joint-speed 25] --out joints.csv"});
    auto scene = scene::loadScene(cli.positionals()[0]);
    const demos::Recording recording = demos::readRecordingCsv(cli.positionals()[1]);
    // the reference posture (the person's rest posture, whose IK branch every execution
    // starts from): given, or the scene's "home", or its first named configuration
    Eigen::VectorXd reference;
    if (auto text = cli.option("reference")) reference = scene->parseConfiguration(*text, "--reference");
    else if (auto home = scene->namedConfiguration("home")) reference = *home;
    else if (!scene->namedConfigurations().empty()) reference = scene->namedConfigurations().front().second;
    else throw InputError("", 0, "--reference", "the scene has no named configuration: give --reference");
    const std::string out = cli.required("out");
    // optionally, IK solutions chosen collision-free in the task's scene (the recorded task, or --task)
    demos::MappingOptions options;
    options.maxJointSpeed = cli.number("max-joint-speed", demos::kMaxJointSpeed, 1e-3, 1e6);
    std::unique_ptr<collision::CollisionWorld> world;
    if (cli.flag("collision-aware")) {
        const std::string taskName = cli.option("task").value_or(recording.task);
        const scene::TaskDefinition* task = scene->task(taskName);
        if (cli.option("task") && !task) throw InputError("", 0, "--task", "no task '" + taskName + "' in the scene");
        world = std::make_unique<collision::CollisionWorld>(task ? scene->forTask(*task) : scene);
        options.world = world.get();
        options.dropColliding = cli.flag("drop-colliding");
    }
    const demos::MappingResult result = demos::mapRecording(*scene, recording, reference, options);
    if (result.mapped == 0) throw InputError(cli.positionals()[1], 0, "", "no sample could be mapped onto the robot");
    synergy::writeJointCsv(out, result.joints);
    nlohmann::json json = demos::mappingSummaryJson(result);
    json["collision_checked"] = options.world != nullptr;
    json["colliding_dropped"] = options.dropColliding;
    json["max_joint_speed"] = options.maxJointSpeed;
    json["out"] = out;
    printJson(json);
    return kExitSuccess;
}

int runImportBvh(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"out", "rate"}, {}, {}, 2, 2, "sinergia-cli demo import-bvh SCENE FILE.bvh [--rate 50] --out rec.csv"});
    auto scene = scene::loadScene(cli.positionals()[0]);
    demos::BvhImportOptions options;
    options.rate = cli.number("rate", 50.0, 1.0, 10000.0);
    const demos::Recording recording = demos::importBvh(*scene, cli.positionals()[1], options);
    const std::string out = cli.required("out");
    demos::writeRecordingCsv(out, recording);
    printJson({{"samples", recording.samples.size()}, {"rate", options.rate}, {"out", out}});
    return kExitSuccess;
}

}  // namespace

int runDemo(const std::vector<std::string>& args, const Services&)
{
    if (asksForHelp(args)) throw HelpRequested("usage: sinergia-cli demo record|map|import-bvh ... (each with --help)");
    if (args.empty()) throw InputError("", 0, "", "usage: sinergia-cli demo record|map|import-bvh ...");
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "record") return runRecord(rest);
    if (args[0] == "map") return runMap(rest);
    if (args[0] == "import-bvh") return runImportBvh(rest);
    throw InputError("", 0, args[0], "unknown demo command (record, map, import-bvh)");
}

}  // namespace sinergia::cli
