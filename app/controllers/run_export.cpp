#include "app/controllers/run_export.h"

#include "app/controllers/plan_run.h"
#include "app/controllers/workbench.h"
#include "core/common/error.h"
#include "core/planning/path_io.h"
#include "core/scene/scene.h"
#include "core/trajectory/path_export.h"

namespace sinergia::app {

nlohmann::json exportRun(const Workbench& workbench, const PlanRun& run, const std::string& file, const std::string& format,
                         const std::string& arm)
{
    if (run.path.empty() || !workbench.scene()) throw InputError("", 0, "run", "select a solved run first");
    planning::PathFile path{run.path, nlohmann::json::object()};
    path.metadata["status"] = planning::planStatusName(run.status);
    path.metadata["planner"] = run.settings.planner;
    path.metadata["seed"] = run.settings.seed;
    path.metadata["scene"] = planning::absoluteScenePath(workbench.scene()->sourcePath());
    if (!run.settings.task.empty()) path.metadata["task"] = run.settings.task;
    trajectory::PathExportOptions options;
    options.format = format;
    options.timed = true;
    options.arm = arm;
    return trajectory::exportPath(path, workbench.scene().get(), "session run " + std::to_string(run.id), file, options);
}

}  // namespace sinergia::app
