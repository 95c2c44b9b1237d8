#include "app/controllers/plan_run.h"

#include "core/common/error.h"
#include "core/planning/path_io.h"

namespace sinergia::app {

nlohmann::json planSettingsToJson(const PlanSettings& s)
{
    return {{"planner", s.planner}, {"params", s.params},  {"seed", s.seed},       {"time_limit_s", s.timeLimit}, {"simplify", s.simplify},
            {"threads", s.threads}, {"task", s.task},      {"basis", s.basis},     {"queries", s.queries},
            {"select", s.select},   {"goals", s.goals},        {"guidance", s.guidance},
            {"motion_order", planning::motionCheckOrderName(s.motionOrder)}, {"metric", planning::jointMetricName(s.metric)}};
}

PlanSettings planSettingsFromJson(const nlohmann::json& j)
{
    PlanSettings s;
    s.planner = j.value("planner", s.planner);
    s.params = j.value("params", s.params);
    s.seed = j.value("seed", s.seed);
    s.timeLimit = j.value("time_limit_s", s.timeLimit);
    s.simplify = j.value("simplify", s.simplify);
    s.threads = j.value("threads", s.threads);
    s.task = j.value("task", s.task);
    s.basis = j.value("basis", s.basis);
    s.queries = j.value("queries", s.queries);
    s.select = j.value("select", s.select);
    s.goals = j.value("goals", s.goals);
    s.guidance = j.value("guidance", s.guidance);
    // sessions saved before these were kept planned with the defaults
    s.motionOrder = planning::motionCheckOrderFromName(j.value("motion_order", std::string("halving")), "motion_order");
    s.metric = planning::jointMetricFromName(j.value("metric", std::string("radians")), "metric");
    return s;
}

nlohmann::json planRunToJson(const PlanRun& run)
{
    nlohmann::json j = {{"id", run.id},           {"settings", planSettingsToJson(run.settings)},
                        {"status", planning::planStatusName(run.status)}, {"message", run.message},
                        {"metrics", run.metrics}, {"eta", run.eta}};
    j["human_likeness"] = std::isfinite(run.humanLikeness) ? nlohmann::json(run.humanLikeness) : nlohmann::json(nullptr);
    if (!run.path.empty()) j["path"] = planning::pathToJson({run.path, {}});
    return j;
}

PlanRun planRunFromJson(const nlohmann::json& j, const std::string& source)
{
    if (!j.is_object() || !j.contains("id") || !j.contains("status"))
        throw InputError(source, 0, "runs", "a run needs an id and a status");
    PlanRun run;
    run.id = j.at("id").get<int>();
    run.settings = planSettingsFromJson(j.value("settings", nlohmann::json::object()));
    if (!j.at("status").is_string()) throw InputError(source, 0, "runs.status", "must be a status name");
    try {
        run.status = planning::planStatusFromName(j.at("status").get<std::string>());
    } catch (const InputError& e) {
        throw InputError(source, 0, "runs.status", e.message());
    }
    run.message = j.value("message", std::string());
    run.metrics = j.value("metrics", nlohmann::json::object());
    run.eta = j.value("eta", std::vector<double>());
    if (j.contains("human_likeness") && j["human_likeness"].is_number()) run.humanLikeness = j["human_likeness"].get<double>();
    if (j.contains("path")) run.path = planning::pathFromJson(j["path"], source).path;
    return run;
}

}  // namespace sinergia::app
