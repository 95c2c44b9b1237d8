#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/planning/path_io.h"
#include "core/planning/path_validator.h"
#include "core/scene/scene_loader.h"

namespace sinergia::cli {

int runValidate(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"resolution", "task"}, {}, {}, 2, 2,
                       "sinergia-cli validate SCENE path.json [--resolution RAD] [--task NAME]"});
    auto scene = scene::loadScene(cli.positionals()[0]);
    const planning::PathFile file = planning::readPathJson(cli.positionals()[1]);
    const double resolution = cli.number("resolution", scene->motionResolution(), limits::kMinMotionResolution, 10.0);
    // a task's path is checked in the task's scene (the objects it moves travel with the hands):
    // the task given, or the one the path file names
    if (file.path.waypoints.empty()) throw InputError(cli.positionals()[1], 0, "waypoints", "the path has no waypoints");
    std::string taskName = cli.option("task").value_or(file.metadata.value("task", std::string()));
    const scene::TaskDefinition* task = taskName.empty() ? nullptr : scene->task(taskName);
    if (!taskName.empty() && !task) {
        if (cli.option("task")) throw InputError("", 0, "--task", "no task '" + taskName + "' in the scene");
        throw InputError(cli.positionals()[1], 0, "metadata.task", "names task '" + taskName + "', which the scene has not (--task NAME overrides it)");
    }
    collision::CollisionWorld world(task ? scene->forTask(*task) : scene);
    planning::PathValidation validation;
    try {
        validation = planning::validatePath(world, file.path, resolution);
    } catch (const InputError& e) {
        throw inFile(e, cli.positionals()[1]);  // the path's joints are not the scene's
    }

    nlohmann::json json;
    json["valid"] = validation.valid;
    json["checked_states"] = validation.checkedStates;
    json["waypoints"] = file.path.waypoints.size();
    json["resolution"] = resolution;
    json["task"] = task ? nlohmann::json(task->name) : nlohmann::json(nullptr);
    if (validation.valid) {
        json["first_invalid_segment"] = nullptr;
    } else {
        json["first_invalid_segment"] = {{"index", validation.firstInvalidSegment},
                                         {"fraction", validation.firstInvalidFraction},
                                         {"reason", validation.reason}};
    }
    printJson(json);
    return validation.valid ? kExitSuccess : kExitFailed;
}

}  // namespace sinergia::cli
