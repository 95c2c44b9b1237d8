#pragma once

#include "core/common/stop_token.h"
#include "core/demos/virtual_demonstrator.h"
#include "core/planning/motion_planner.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace sinergia::synergy {
struct SynergyBasis;
struct VelocityPartition;
}

namespace sinergia::planning {
class PlannerRegistry;
}

namespace sinergia::experiments {

/// One column of seed 001's Table II: a task solved in the full space ("none") or with the
/// PMDs of a basis.
struct BenchmarkCase {
    std::string task;
    std::string basis = "none";
    std::string planner = "RRTConnect";
    std::map<std::string, std::string> params;
    std::string name() const;  ///< "task/basis/planner"
};

/// A benchmark experiment (YAML): scene, tasks, bases, planners, runs, limits, seed.
struct Experiment {
    std::string name = "experiment";
    std::string path;       ///< the experiment file
    std::string scenePath;  ///< resolved against the experiment file
    int runs = 5;
    double timeLimit = 10.0;
    std::uint32_t seed = 1;
    int threads = 1;   ///< planner threads per run
    int jobs = 1;      ///< runs side by side
    int queries = 100;
    int select = 10;
    double motionResolution = 0.0;  ///< [rad] motions checked at this in every case; 0: the scene's
    planning::MotionCheckOrder motionOrder = planning::MotionCheckOrder::Halving;  ///< in every case
    planning::JointMetric metric = planning::JointMetric::Radians;                ///< in every case
    /// Bases by name: a basis file, or "" for one computed from the virtual demonstrator.
    std::map<std::string, std::string> basisFiles;
    demos::DemonstratorOptions demonstrations;
    std::vector<BenchmarkCase> cases;
    /// Global run indexes already done (a resumed bench): not run again.
    std::set<int> completedRuns;
};

/// Reads an experiment file:
///   name, scene, runs, time_limit, seed, threads, jobs, queries, select, motion_resolution,
///   motion_order (halving | in-order), metric (radians | ranges),
///   planners: [{name: RRTConnect, params: {range: 1.0}}],
///   bases: {assembly: file.json | demonstrate, ...}, demonstrations: {operators, executions, seed},
///   tasks: [assembly, pouring, box]   (each task x (none + every basis) x every planner)
/// @throws InputError naming the file, line and field.
Experiment readExperiment(const std::string& path);

/// The planner seed of run `run` of an experiment with `runs` runs per case: seed x S + run, S
/// the least power of ten of at least max(1000, runs) (seed 1's runs are 1000, 1001, ... up to
/// 1000 runs), so that the runs of two seeds never share a planner seed.
std::uint32_t runSeed(std::uint32_t seed, int run, int runs);
/// @throws InputError naming `file` and `field` when the last run's planner seed would not fit
/// in 32 bits (it would wrap round onto another seed's runs).
void checkRunSeeds(std::uint32_t seed, int runs, const std::string& file, const std::string& field);

/// One run of one case, as written to the JSON-lines records.
struct RunRecord {
    int index = 0;  ///< global run index (case-major), the unit of sharding
    BenchmarkCase benchCase;
    int run = 0;
    std::uint32_t seed = 0;
    std::string status;
    double timeSeconds = 0.0;   ///< wall clock of the run: planners and connecting segments (see planning::TaskPlanResult)
    double cpuSeconds = 0.0;    ///< CPU time of the run: planner threads and connecting segments
    double planningCpuSeconds = 0.0;  ///< CPU time of the planner threads alone
    double connectChecks = 0;   ///< checks of the connecting segments (included in collisionChecks)
    double iterations = 0, treeNodes = 0, collisionChecks = 0, totalCollisionChecks = 0;
    double validSegments = 0.0, lengthRad = 0.0, pathInSubspace = 0.0, peakMemoryMb = 0.0;
    /// [%] PlanMetrics::validMotions (extensions refused by their end count as failed); -1 in
    /// records written before it was kept
    double validMotions = -1.0;
    int dimension = 0, pmds = 0, winner = -1, threads = 1, jobs = 1, queriesKept = 0;
    /// Of the N_c sampled queries: with collision-free IK at start and goal; rejected as
    /// farther than the threshold, with c'_s or c'_g in collision, with a colliding c -> c' segment.
    int queriesValid = 0, queriesTooFar = 0, queriesProjectionInCollision = 0, queriesSegmentInCollision = 0;
    bool valid = false;
    double humanLikeness = -1.0;  ///< Q_P against the scene's Free-movement partition; -1 when none

    nlohmann::json toJson() const;
    /// @throws InputError naming `file` for a malformed record.
    static RunRecord fromJson(const nlohmann::json& json, const std::string& file);
};

struct Shard {
    int index = 0;  ///< K of --shard K/N
    int count = 1;  ///< N
    bool owns(int runIndex) const { return runIndex % count == index; }
};

struct BenchmarkProgress {
    int done = 0, total = 0;
    double elapsedSeconds = 0.0;
    std::string current;
    const RunRecord* record = nullptr;  ///< the run just finished (for callers that save as they go)
};

/// Runs the experiment's runs that the shard owns (all by default): bases loaded or
/// demonstrated once, then per case and run the task queries (seeded by the run) planned
/// with planning::planTask. The full-space case plans the same kind of queries as the task's own basis
/// would (IK combinations nearest its B_q when the task has a basis) from c_s to c_g, so that
/// the cases differ only in the space planned in. `progress` is called after every run.
/// When the scene names a velocity partition, solved paths get their human-likeness Q_P.
std::vector<RunRecord> runExperiment(const Experiment& experiment, const planning::PlannerRegistry& registry, const Shard& shard = {},
                                     const std::function<void(const BenchmarkProgress&)>& progress = {},
                                     const StopToken& stop = {});

/// Same, with the bases given (by name) instead of read or demonstrated.
/// Solved paths get Q_P against `partition` (when given).
std::vector<RunRecord> runExperimentWithBases(const Experiment& experiment, const planning::PlannerRegistry& registry,
                                              const std::map<std::string, synergy::SynergyBasis>& bases,
                                              const Shard& shard = {},
                                              const std::function<void(const BenchmarkProgress&)>& progress = {},
                                              const StopToken& stop = {},
                                              const synergy::VelocityPartition* partition = nullptr);

/// Table II: per case, success rate, and mean and median of the metrics over its runs.
struct CaseSummary {
    BenchmarkCase benchCase;
    int runs = 0, solved = 0, pmds = 0, dimension = 0;
    std::map<std::string, double> mean, median;  ///< time_ms, cpu_ms, tree_nodes, length_rad, valid_segments, valid_motions, collision_checks, path_in_subspace, human_likeness
};
std::vector<CaseSummary> summarize(const std::vector<RunRecord>& records);

/// The summary as Markdown (the layout of Table II: one column per case) and as CSV; the
/// run records as JSON lines; one OMPL benchmark log per case (Planner Arena and
/// ompl_benchmark_statistics.py read it), with the synergy properties as common properties.
void writeBenchmarkResults(const std::string& directory, const Experiment& experiment,
                           const std::vector<RunRecord>& records, const std::string& provenance);

/// Reads the run records of a results directory (records.jsonl). With `dropTornLastLine`, a
/// last line that does not parse and has no newline (a bench killed while writing it) is left out.
std::vector<RunRecord> readRunRecords(const std::string& directory, bool dropTornLastLine = false);

}  // namespace sinergia::experiments
