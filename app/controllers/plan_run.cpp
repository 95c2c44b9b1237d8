#include "app/controllers/plan_run.h"

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/json_file.h"
#include "core/planning/path_io.h"
#include "core/planning/synergy_guidance.h"

#include <algorithm>
#include <iterator>

namespace sinergia::app {

void rejectUnknownFields(const JsonFields& fields, const nlohmann::json& object, const std::string& field,
                         const std::set<std::string>& known)
{
    for (const auto& item : object.items()) {
        if (known.count(item.key())) continue;
        std::string list;
        for (const std::string& name : known) list += (list.empty() ? "" : ", ") + name;
        fields.fail((field.empty() ? "" : field + ".") + item.key(), "unknown field (known: " + list + ")");
    }
}

nlohmann::json planSettingsToJson(const PlanSettings& s)
{
    return {{"planner", s.planner}, {"params", s.params},  {"seed", s.seed},       {"time_limit_s", s.timeLimit}, {"simplify", s.simplify},
            {"threads", s.threads}, {"task", s.task},      {"basis", s.basis},     {"queries", s.queries},
            {"select", s.select},   {"goals", s.goals},        {"guidance", s.guidance},
            {"motion_order", planning::motionCheckOrderName(s.motionOrder)}, {"metric", planning::jointMetricName(s.metric)}};
}

PlanSettings planSettingsFromJson(const nlohmann::json& j, const std::string& source, const std::string& field)
{
    const JsonFields fields(source);
    if (!j.is_object()) fields.fail(field, "expected an object");
    static const std::set<std::string> known = [] {
        const nlohmann::json defaults = planSettingsToJson(PlanSettings());
        std::set<std::string> keys;
        for (const auto& item : defaults.items()) keys.insert(item.key());
        return keys;
    }();
    rejectUnknownFields(fields, j, field, known);
    auto at = [&](const char* key) { return field + "." + key; };
    PlanSettings s;
    if (j.contains("planner")) s.planner = fields.text(j["planner"], at("planner"));
    if (j.contains("params")) {
        if (!j["params"].is_object()) fields.fail(at("params"), "expected an object of parameter values");
        s.params.clear();
        for (const auto& [key, value] : j["params"].items()) s.params[key] = fields.text(value, at("params") + "." + key);
    }
    if (j.contains("seed")) s.seed = std::uint32_t(fields.integer(j["seed"], at("seed"), 0, limits::kMaxSeed));
    if (j.contains("time_limit_s")) {
        s.timeLimit = fields.number(j["time_limit_s"], at("time_limit_s"));
        if (s.timeLimit < limits::kMinTimeLimit || s.timeLimit > limits::kMaxTimeLimit)
            fields.fail(at("time_limit_s"), "must be in [" + formatNumber(limits::kMinTimeLimit) + ", " + formatNumber(limits::kMaxTimeLimit) + "] s");
    }
    if (j.contains("simplify")) s.simplify = fields.boolean(j["simplify"], at("simplify"));
    if (j.contains("threads")) s.threads = int(fields.integer(j["threads"], at("threads"), 0, limits::kMaxThreads));
    if (j.contains("task")) s.task = fields.text(j["task"], at("task"));
    if (j.contains("basis")) s.basis = fields.text(j["basis"], at("basis"));
    if (j.contains("queries")) s.queries = int(fields.integer(j["queries"], at("queries"), 1, limits::kMaxQueries));
    if (j.contains("select")) s.select = int(fields.integer(j["select"], at("select"), 1, limits::kMaxQueries));
    if (j.contains("goals")) s.goals = fields.names(j["goals"], at("goals"), 1000);
    if (j.contains("guidance")) {
        s.guidance = fields.text(j["guidance"], at("guidance"));
        if (std::find(std::begin(planning::kGuidanceNames), std::end(planning::kGuidanceNames), s.guidance) == std::end(planning::kGuidanceNames))
            fields.fail(at("guidance"), "'" + s.guidance + "' is not one of proper, mismatched, none");
    }
    // sessions saved before these were kept planned with the defaults
    if (j.contains("motion_order")) s.motionOrder = planning::motionCheckOrderFromName(fields.text(j["motion_order"], at("motion_order")), at("motion_order"));
    if (j.contains("metric")) s.metric = planning::jointMetricFromName(fields.text(j["metric"], at("metric")), at("metric"));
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

PlanRun planRunFromJson(const nlohmann::json& j, const std::string& source, const std::string& field)
{
    const JsonFields fields(source);
    if (!j.is_object()) fields.fail(field, "expected an object (a run)");
    for (const char* key : {"id", "status"})
        if (!j.contains(key)) fields.fail(field + "." + key, "a run needs an id and a status");
    rejectUnknownFields(fields, j, field, {"id", "settings", "status", "message", "metrics", "eta", "human_likeness", "path"});
    PlanRun run;
    run.id = int(fields.integer(j["id"], field + ".id", 1, kMaxRunId));
    if (j.contains("settings")) run.settings = planSettingsFromJson(j["settings"], source, field + ".settings");
    try {
        run.status = planning::planStatusFromName(fields.text(j["status"], field + ".status"));
    } catch (const InputError& e) {
        if (!e.file().empty()) throw;
        fields.fail(field + ".status", e.message());
    }
    if (j.contains("message")) run.message = fields.text(j["message"], field + ".message");
    if (j.contains("metrics")) {
        if (!j["metrics"].is_object()) fields.fail(field + ".metrics", "expected an object");
        run.metrics = j["metrics"];
        // what the window reads of them
        for (const char* key : {"time_s", "length_rad"})
            if (run.metrics.contains(key) && fields.number(run.metrics[key], field + ".metrics." + key) < 0)
                fields.fail(field + ".metrics." + key, "must not be negative");
        for (const char* key : {"iterations", "tree_nodes", "collision_checks"})
            if (run.metrics.contains(key)) fields.integer(run.metrics[key], field + ".metrics." + key, 0, std::numeric_limits<long long>::max());
        if (run.metrics.contains("goal_index")) fields.integer(run.metrics["goal_index"], field + ".metrics.goal_index", -1, 1000);
    }
    if (j.contains("eta")) {
        const nlohmann::json& eta = fields.array(j["eta"], field + ".eta", 10'000'000);
        for (size_t k = 0; k < eta.size(); ++k) run.eta.push_back(fields.number(eta[k], field + ".eta[" + std::to_string(k) + "]"));
    }
    if (j.contains("human_likeness") && !j["human_likeness"].is_null()) {
        run.humanLikeness = fields.number(j["human_likeness"], field + ".human_likeness");
        if (run.humanLikeness < 0 || run.humanLikeness > 1) fields.fail(field + ".human_likeness", "must be in [0, 1]");
    }
    if (j.contains("path")) run.path = planning::pathFromJson(j["path"], source).path;
    return run;
}

}  // namespace sinergia::app
