#include "core/experiments/benchmark.h"
#include "core/experiments/plan_query.h"

#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/demos/task_basis.h"
#include "core/planning/planner_registry.h"
#include "core/planning/synergy_space.h"
#include "core/planning/task_planner.h"
#include "core/scene/scene_loader.h"
#include "core/scene/yaml_reader.h"
#include "core/synergy/human_likeness.h"
#include "core/synergy/synergy_basis.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

namespace sinergia::experiments {
namespace fs = std::filesystem;

std::string BenchmarkCase::name() const { return task + "/" + basis + "/" + planner; }

/// S of runSeed: the least power of ten of at least max(1000, runs).
static std::uint64_t runSeedStride(int runs)
{
    std::uint64_t stride = 1000;
    while (stride < std::uint64_t(std::max(runs, 1))) stride *= 10;
    return stride;
}

std::uint32_t runSeed(std::uint32_t seed, int run, int runs)
{
    return std::uint32_t(std::uint64_t(seed) * runSeedStride(runs) + std::uint64_t(run));
}

void checkRunSeeds(std::uint32_t seed, int runs, const std::string& file, const std::string& field)
{
    const std::uint64_t stride = runSeedStride(runs);
    const std::uint64_t last = std::uint64_t(seed) * stride + std::uint64_t(std::max(runs, 1) - 1);
    if (last > 0xffffffffULL)
        throw InputError(file, 0, field,
                         "seed " + std::to_string(seed) + " with " + std::to_string(runs) + " runs gives run seeds up to " +
                             std::to_string(last) + ", past 2^32 - 1 (run k's seed is seed x " + std::to_string(stride) +
                             " + k): give a seed of at most " + std::to_string((0xffffffffULL - std::uint64_t(runs - 1)) / stride));
}

Experiment readExperiment(const std::string& path)
{
    const YAML::Node root = scene::loadYamlFile(path);
    const scene::YamlReader reader(path);
    reader.rejectUnknownKeys(root, {"name", "scene", "runs", "time_limit", "seed", "threads", "jobs", "queries", "select",
                                    "motion_resolution", "motion_order", "metric", "planners", "bases", "demonstrations", "tasks"},
                             "");
    Experiment e;
    e.path = path;
    if (!root.IsMap()) reader.fail(root, "", "an experiment file is a YAML map (name, scene, tasks, ...)");
    if (root["name"]) e.name = reader.name(root["name"], "name");
    const std::string scene = reader.text(reader.require(root, "scene", ""), "scene");
    e.scenePath = fs::path(scene).is_absolute() ? scene : (fs::path(path).parent_path() / scene).lexically_normal().string();
    auto integer = [&](const char* key, int fallback, int lo, int hi) {
        if (!root[key]) return fallback;
        const double v = reader.number(root[key], key);
        if (v != std::floor(v) || v < lo || v > hi)
            reader.fail(root[key], key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        return int(v);
    };
    e.runs = integer("runs", 5, 1, 1000000);
    e.seed = std::uint32_t(integer("seed", 1, 0, 2147483647));
    try {
        checkRunSeeds(e.seed, e.runs, "", "seed");
    } catch (const InputError& error) {
        reader.fail(root["seed"], "seed", error.message());  // the default seed fits any runs
    }
    e.threads = integer("threads", 1, 0, 1024);
    e.jobs = integer("jobs", 1, 1, 1024);
    e.queries = integer("queries", 100, 1, 100000);
    e.select = integer("select", 10, 1, 1000);
    if (root["time_limit"]) e.timeLimit = reader.number(root["time_limit"], "time_limit", 1e-3, 1e6);
    if (!(e.timeLimit > 0)) reader.fail(root["time_limit"], "time_limit", "must be positive");
    if (root["motion_resolution"]) {
        e.motionResolution = reader.number(root["motion_resolution"], "motion_resolution");
        if (!(e.motionResolution >= 1e-4 && e.motionResolution <= 10.0))
            reader.fail(root["motion_resolution"], "motion_resolution", "expected a resolution in [1e-4, 10] rad");
    }
    // a key naming one of a few values: a bad one is the file's error at the key's line
    auto named = [&](const char* key, const auto& parse) {
        const YAML::Node node = root[key];
        if (!node) return;
        try {
            parse(reader.text(node, key));
        } catch (const InputError& error) {
            if (!error.file().empty()) throw;
            reader.fail(node, key, error.message());
        }
    };
    named("motion_order", [&](const std::string& t) { e.motionOrder = planning::motionCheckOrderFromName(t, "motion_order"); });
    named("metric", [&](const std::string& t) { e.metric = planning::jointMetricFromName(t, "metric"); });
    if (const YAML::Node d = root["demonstrations"]) {
        reader.rejectUnknownKeys(d, {"operators", "executions", "seed"}, "demonstrations");
        if (d["operators"])
            e.demonstrations.operators = int(reader.integer(d["operators"], "demonstrations.operators", 1, limits::kMaxOperators));
        if (d["executions"])
            e.demonstrations.executions =
                int(reader.integer(d["executions"], "demonstrations.executions", 1, limits::kMaxExecutions));
        if (e.demonstrations.operators * e.demonstrations.executions > limits::kMaxExecutions)
            reader.fail(d, "demonstrations", "operators x executions is more than " + std::to_string(limits::kMaxExecutions) +
                                                 " executions (the limit)");
        if (d["seed"]) e.demonstrations.seed = std::uint32_t(reader.integer(d["seed"], "demonstrations.seed", 0, 4294967295LL));
    }
    std::vector<std::string> bases;
    if (const YAML::Node b = root["bases"]) {
        if (!b.IsMap()) reader.fail(b, "bases", "expected a map from basis name to a file or 'demonstrate'");
        for (const auto& entry : b) {
            const std::string name = reader.name(entry.first, "bases");
            const std::string value = reader.text(entry.second, "bases." + name);
            if (name == "none") reader.fail(entry.first, "bases.none", "'none' is the full space: pick another name");
            e.basisFiles[name] = value == "demonstrate" ? std::string()
                                 : fs::path(value).is_absolute()
                                     ? value
                                     : (fs::path(path).parent_path() / value).lexically_normal().string();
            bases.push_back(name);
        }
    }
    std::vector<std::pair<std::string, std::map<std::string, std::string>>> planners;
    if (const YAML::Node p = root["planners"]) {
        if (!p.IsSequence()) reader.fail(p, "planners", "expected a list");
        for (size_t i = 0; i < p.size(); ++i) {
            const std::string field = "planners[" + std::to_string(i) + "]";
            reader.rejectUnknownKeys(p[i], {"name", "params"}, field);
            std::map<std::string, std::string> params;
            if (const YAML::Node ps = p[i]["params"]) {
                if (!ps.IsMap()) reader.fail(ps, field + ".params", "expected a map from parameter name to value");
                for (const auto& entry : ps) params[reader.name(entry.first, field + ".params")] = reader.text(entry.second, field + ".params");
            }
            planners.emplace_back(reader.name(reader.require(p[i], "name", field), field + ".name"), params);
        }
    } else {
        planners.emplace_back("RRTConnect", std::map<std::string, std::string>{});
    }
    const YAML::Node tasks = reader.require(root, "tasks", "");
    if (!tasks.IsSequence() || tasks.size() == 0) reader.fail(tasks, "tasks", "expected a non-empty list of task names");
    for (size_t i = 0; i < tasks.size(); ++i) {
        const std::string task = reader.name(tasks[i], "tasks[" + std::to_string(i) + "]");
        for (size_t k = 0; k < i; ++k)
            if (reader.text(tasks[k], "tasks") == task) reader.fail(tasks[i], "tasks[" + std::to_string(i) + "]", "task '" + task + "' is listed twice");
        for (const auto& [planner, params] : planners) {
            e.cases.push_back({task, "none", planner, params});
            for (const auto& basis : bases) e.cases.push_back({task, basis, planner, params});
        }
    }
    if (double(e.cases.size()) * double(e.runs) > double(limits::kMaxExperimentRuns))
        reader.fail(root["runs"] ? root["runs"] : tasks, "runs",
                    std::to_string(e.cases.size()) + " cases x " + std::to_string(e.runs) + " runs is more than " +
                        std::to_string(limits::kMaxExperimentRuns) + " runs (the limit)");
    return e;
}

std::vector<RunRecord> runExperiment(const Experiment& experiment, const planning::PlannerRegistry& registry, const Shard& shard,
                                     const std::function<void(const BenchmarkProgress&)>& progress, const StopToken& stop)
{
    if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
        throw InputError("", 0, "--shard", "expected K/N with 0 <= K < N");
    checkRunSeeds(experiment.seed, experiment.runs, experiment.path, "seed");
    const auto scene = scene::loadScene(experiment.scenePath);
    for (const auto& c : experiment.cases) {
        if (!scene->task(c.task)) throw InputError(experiment.path, 0, "tasks", "no task '" + c.task + "' in the scene");
        try {
            registry.resolveParams(c.planner, c.params);
        } catch (const InputError& e) {
            throw InputError(experiment.path, 0, "planners." + e.field(), e.message());
        }
    }
    // the bases, loaded or demonstrated once
    std::map<std::string, synergy::SynergyBasis> bases;
    for (const auto& [name, file] : experiment.basisFiles) {
        if (!file.empty()) {
            bases[name] = synergy::readBasisJson(file);
        } else {
            const scene::TaskDefinition* task = scene->task(name);
            if (!task) throw InputError(experiment.path, 0, "bases." + name, "'demonstrate' needs a scene task of that name");
            demos::DemonstratorOptions demonstrations = experiment.demonstrations;
            demonstrations.stop = stop;  // Ctrl-C while the bases are demonstrated, too
            if (stop.stopRequested()) return {};
            bases[name] = demos::demonstratedBasis(*scene, *task, demonstrations);
            if (stop.stopRequested()) return {};
        }
    }
    std::unique_ptr<synergy::VelocityPartition> partition;
    if (!scene->velocityPartitionPath().empty())
        partition = std::make_unique<synergy::VelocityPartition>(synergy::readVelocityPartition(scene->velocityPartitionPath()));
    return runExperimentWithBases(experiment, registry, bases, shard, progress, stop, partition.get());
}

std::vector<RunRecord> runExperimentWithBases(const Experiment& experiment, const planning::PlannerRegistry& registry,
                                              const std::map<std::string, synergy::SynergyBasis>& bases, const Shard& shard,
                                              const std::function<void(const BenchmarkProgress&)>& progress,
                                              const StopToken& stop, const synergy::VelocityPartition* partition)
{
    if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
        throw InputError("", 0, "--shard", "expected K/N with 0 <= K < N");
    const auto scene = scene::loadScene(experiment.scenePath);
    for (const auto& c : experiment.cases) {
        if (!scene->task(c.task)) throw InputError(experiment.path, 0, "tasks", "no task '" + c.task + "' in the scene");
        if (c.basis != "none" && !bases.count(c.basis)) throw InputError(experiment.path, 0, "bases", "no basis '" + c.basis + "'");
        registry.resolveParams(c.planner, c.params);
    }

    // every run the shard owns, in global order
    struct Job {
        int index;
        size_t caseIndex;
        int run;
    };
    std::vector<Job> jobs;
    int index = 0;
    for (size_t c = 0; c < experiment.cases.size(); ++c)
        for (int r = 0; r < experiment.runs; ++r, ++index)
            if (shard.owns(index) && !experiment.completedRuns.count(index)) jobs.push_back({index, c, r});

    std::vector<RunRecord> records(jobs.size());
    std::atomic<size_t> next{0};
    std::atomic<int> done{0};
    std::mutex progressMutex;
    const auto begin = std::chrono::steady_clock::now();
    auto work = [&] {
        for (size_t j; (j = next.fetch_add(1)) < jobs.size() && !stop.stopRequested();) {
            const BenchmarkCase& c = experiment.cases[jobs[j].caseIndex];
            RunRecord record;
            record.index = jobs[j].index;
            record.benchCase = c;
            record.run = jobs[j].run;
            record.seed = runSeed(experiment.seed, jobs[j].run, experiment.runs);
            record.threads = experiment.threads;
            record.jobs = experiment.jobs;
            // the task's queries through the one planning entry point; in the full space the
            // task's own basis picks the IK combinations, so every case starts comparably
            PlanQuery query;
            query.kind = PlanQuery::Kind::Task;
            query.task = c.task;
            const auto own = bases.find(c.task);
            query.basis = c.basis != "none" ? &bases.at(c.basis) : nullptr;
            query.queryBasis = c.basis == "none" && own != bases.end() ? &own->second : nullptr;
            query.plan.planner = c.planner;
            query.plan.params = c.params;
            query.plan.seed = record.seed;
            query.plan.timeLimit = experiment.timeLimit;
            query.threads = experiment.threads;
            query.queries.sampled = experiment.queries;
            query.queries.selected = experiment.select;
            query.motionResolution = experiment.motionResolution;
            query.plan.motionOrder = experiment.motionOrder;
            query.plan.metric = experiment.metric;
            query.partition = partition;
            const PlanOutcome outcome = runPlanQuery(*scene, registry, query, stop);
            const planning::TaskQuerySet& queries = *outcome.queries;
            record.queriesKept = queries.kept;
            record.queriesValid = queries.valid;
            record.queriesTooFar = queries.tooFar;
            record.queriesProjectionInCollision = queries.projectionInCollision;
            record.queriesSegmentInCollision = queries.segmentInCollision;
            record.dimension = query.basis ? planning::SynergySpace(*scene, *query.basis).dimension() : scene->dofCount();
            record.pmds = query.basis ? record.dimension : 0;
            if (!outcome.task) {
                record.status = planning::planStatusName(outcome.status);
            } else {
                const planning::TaskPlanResult& result = *outcome.task;
                const auto& m = result.result.metrics;
                // the planners' verdict; a path that fails validation is a solved run that is not valid
                record.status = planning::planStatusName(result.result.status);
                record.timeSeconds = m.timeSeconds;
                record.cpuSeconds = result.cpuSeconds;
                record.planningCpuSeconds = result.planningCpuSeconds;
                record.connectChecks = double(result.connectChecks);
                record.iterations = double(m.iterations);
                record.treeNodes = double(m.treeNodes);
                record.collisionChecks = double(m.collisionChecks);
                record.totalCollisionChecks = double(result.totalCollisionChecks);
                record.validSegments = m.validSegments;
                record.validMotions = m.validMotions;
                record.lengthRad = m.lengthRad;
                record.peakMemoryMb = m.peakMemoryMb;
                record.pathInSubspace = result.pathInSubspace;
                record.dimension = result.dimension;
                record.pmds = result.pmds;
                record.winner = result.winner;
                record.threads = result.threads;
                record.valid = result.result.solved() && result.validation.valid;
                if (outcome.humanLikeness) record.humanLikeness = outcome.humanLikeness->index;
            }
            records[j] = record;
            const int finished = ++done;
            if (progress) {
                std::lock_guard<std::mutex> lock(progressMutex);
                progress({finished, int(jobs.size()),
                          std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(), c.name(),
                          &records[j]});
            }
        }
    };
    std::vector<std::thread> workers;
    for (int w = 1; w < experiment.jobs; ++w) workers.emplace_back(work);
    work();
    for (auto& t : workers) t.join();
    // runs not reached (cancelled) have no status: drop them
    records.erase(std::remove_if(records.begin(), records.end(), [](const RunRecord& r) { return r.status.empty(); }),
                  records.end());
    return records;
}

}  // namespace sinergia::experiments
