// The benchmark runner: Table II from the run records, shards, OMPL logs.

#include "core/common/error.h"
#include "core/experiments/benchmark.h"
#include "core/planning/planner_registry.h"

#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sinergia::experiments {
namespace {

namespace fs = std::filesystem;

/// A small experiment: pouring in the full space and with its own PMDs, 3 runs.
Experiment smallExperiment()
{
    const std::string file = test::scratchDir("exp") + "/small.yaml";
    std::ofstream(file) << "name: small\nscene: " SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml\nruns: 3\ntime_limit: 3\n"
                           "seed: 5\nqueries: 12\nselect: 3\nbases: {pouring: demonstrate}\n"
                           "demonstrations: {operators: 1, executions: 3, seed: 2}\ntasks: [pouring]\n";
    return readExperiment(file);
}

const std::vector<RunRecord>& fullRun()
{
    static const std::vector<RunRecord> records = runExperiment(smallExperiment(), planning::PlannerRegistry::withOmplPlanners());
    return records;
}

// The experiment expands to task x (none + bases) x planners; unknown fields are errors.
TEST(Experiment, ReadsCasesAndRejectsUnknownFields)
{
    const Experiment e = smallExperiment();
    ASSERT_EQ(e.cases.size(), 2u);
    EXPECT_EQ(e.cases[0].name(), "pouring/none/RRTConnect");
    EXPECT_EQ(e.cases[1].name(), "pouring/pouring/RRTConnect");
    EXPECT_EQ(e.runs, 3);
    const std::string file = test::scratchDir("exp") + "/bad.yaml";
    std::ofstream(file) << "scene: x.yaml\ntasks: [a]\nruns: 3\nrunz: 4\n";
    EXPECT_THROW(readExperiment(file), InputError);
}

// Run seeds: seed x 1000 + run up to 1000 runs, then a larger power of ten, so that no two
// seeds' runs share a planner seed; a seed whose runs would pass 2^32 - 1 is refused, naming
// the file, line and field.
TEST(Experiment, RunSeedsNeverWrapOrOverlap)
{
    EXPECT_EQ(runSeed(1, 0, 20), 1000u);
    EXPECT_EQ(runSeed(1, 999, 1000), 1999u);
    EXPECT_EQ(runSeed(2, 0, 1000), 2000u);
    EXPECT_EQ(runSeed(1, 1000, 1001), 11000u) << "more runs than 1000: a stride of 10 000";
    EXPECT_NE(runSeed(1, 1000, 1001), runSeed(2, 0, 1001));
    EXPECT_NO_THROW(checkRunSeeds(4294967, 295, "", "seed"));
    EXPECT_THROW(checkRunSeeds(4294967, 297, "", "seed"), InputError);
    EXPECT_THROW(checkRunSeeds(536870913, 3, "", "seed"), InputError) << "536870913 x 1000 wraps onto seed 1's runs";
    const std::string file = test::scratchDir("exp") + "/wrap.yaml";
    std::ofstream(file) << "scene: x.yaml\ntasks: [pouring]\nruns: 3\nseed: 536870913\n";
    try {
        readExperiment(file);
        ADD_FAILURE() << "a wrapping seed was read";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "seed");
        EXPECT_EQ(e.line(), 4);
    }
}

// motion_order: halving by default, in-order on request (the same plans, each case's motions
// checked in order); any other value names the file, line and field.
TEST(Experiment, MotionOrder)
{
    EXPECT_EQ(smallExperiment().motionOrder, planning::MotionCheckOrder::Halving);
    const std::string dir = test::scratchDir("exp-order");
    const std::string head = "name: o\nscene: " SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml\nruns: 1\ntime_limit: 3\n"
                             "queries: 12\nselect: 2\ntasks: [pouring]\n";
    std::ofstream(dir + "/in_order.yaml") << head << "motion_order: in-order\n";
    const Experiment inOrder = readExperiment(dir + "/in_order.yaml");
    EXPECT_EQ(inOrder.motionOrder, planning::MotionCheckOrder::InOrder);
    std::ofstream(dir + "/bad.yaml") << head << "motion_order: sideways\n";
    try {
        readExperiment(dir + "/bad.yaml");
        FAIL() << "a bad motion_order was read";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 8);
        EXPECT_EQ(e.field(), "motion_order");
    }
    // the same plans either way: iterations, nodes and lengths equal, checks no fewer in order
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    Experiment halving = inOrder;
    halving.motionOrder = planning::MotionCheckOrder::Halving;
    const auto a = runExperiment(halving, registry);
    const auto b = runExperiment(inOrder, registry);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].status, b[i].status);
        EXPECT_EQ(a[i].iterations, b[i].iterations);
        EXPECT_EQ(a[i].treeNodes, b[i].treeNodes);
        EXPECT_EQ(a[i].lengthRad, b[i].lengthRad);
        EXPECT_LE(a[i].collisionChecks, b[i].collisionChecks);
    }
}

// metric: ranges reaches every case's planner; a bad value names the file's line and field
TEST(Experiment, Metric)
{
    EXPECT_EQ(smallExperiment().metric, planning::JointMetric::Radians);
    const std::string dir = test::scratchDir("exp-metric");
    const std::string head = "name: m\nscene: " SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml\nruns: 1\ntime_limit: 3\n"
                             "queries: 12\nselect: 2\ntasks: [pouring]\nplanners: [{name: RRTConnect, params: {range: 0.05}}]\n";
    std::ofstream(dir + "/ranges.yaml") << head << "metric: ranges\n";
    const Experiment ranges = readExperiment(dir + "/ranges.yaml");
    EXPECT_EQ(ranges.metric, planning::JointMetric::Ranges);
    std::ofstream(dir + "/bad.yaml") << head << "metric: normalized\n";
    try {
        readExperiment(dir + "/bad.yaml");
        FAIL() << "a bad metric was read";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 9);
        EXPECT_EQ(e.field(), "metric");
    }
    // the same experiment in radians plans differently at the same range
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    Experiment radians = ranges;
    radians.metric = planning::JointMetric::Radians;
    const auto a = runExperiment(radians, registry);
    const auto b = runExperiment(ranges, registry);
    ASSERT_EQ(a.size(), b.size());
    bool differ = false;
    for (size_t i = 0; i < a.size(); ++i) differ = differ || a[i].iterations != b[i].iterations || a[i].lengthRad != b[i].lengthRad;
    EXPECT_TRUE(differ) << "metric: ranges did not reach the planners";
}

// The summary is recomputed here from the run records.
TEST(Benchmark, SummaryRecomputedFromRecords)
{
    const auto& records = fullRun();
    ASSERT_EQ(records.size(), 6u);
    const auto summaries = summarize(records);
    ASSERT_EQ(summaries.size(), 2u);
    for (const auto& s : summaries) {
        std::vector<double> times;
        int solved = 0;
        for (const auto& r : records)
            if (r.benchCase.name() == s.benchCase.name() && r.status == "exact") {
                ++solved;
                times.push_back(1e3 * r.timeSeconds);
            }
        EXPECT_EQ(s.solved, solved);
        EXPECT_EQ(s.runs, 3);
        if (solved == 0) continue;
        double mean = 0.0;
        for (double t : times) mean += t / double(times.size());
        EXPECT_NEAR(s.mean.at("time_ms"), mean, 1e-9);
        std::sort(times.begin(), times.end());
        const double median = times.size() % 2 ? times[times.size() / 2]
                                               : 0.5 * (times[times.size() / 2 - 1] + times[times.size() / 2]);
        EXPECT_NEAR(s.median.at("time_ms"), median, 1e-9);
    }
    EXPECT_EQ(summaries[0].pmds, 0);
    EXPECT_EQ(summaries[0].dimension, 12);
    EXPECT_GT(summaries[1].pmds, 0);
}

// Shards 0/2 and 1/2 together are exactly the one run.
TEST(Benchmark, ShardsTogetherEqualOneRun)
{
    const Experiment e = smallExperiment();
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    auto a = runExperiment(e, registry, {0, 2});
    auto b = runExperiment(e, registry, {1, 2});
    EXPECT_EQ(a.size() + b.size(), fullRun().size());
    a.insert(a.end(), b.begin(), b.end());
    std::sort(a.begin(), a.end(), [](const RunRecord& x, const RunRecord& y) { return x.index < y.index; });
    for (size_t i = 0; i < a.size(); ++i) {
        const auto& full = fullRun()[i];
        EXPECT_EQ(a[i].index, full.index);
        EXPECT_EQ(a[i].seed, full.seed);
        EXPECT_EQ(a[i].status, full.status);
        if (full.status == "exact") {
            // threads = 1: the same seed gives the same path
            EXPECT_DOUBLE_EQ(a[i].lengthRad, full.lengthRad);
            EXPECT_EQ(a[i].treeNodes, full.treeNodes);
        }
    }
}

// Runs side by side (--jobs 2) give the records of one run after another.
TEST(Benchmark, JobsSideBySideGiveTheSameRecords)
{
    Experiment e = smallExperiment();
    e.jobs = 2;
    const auto records = runExperiment(e, planning::PlannerRegistry::withOmplPlanners());
    ASSERT_EQ(records.size(), fullRun().size());
    for (size_t i = 0; i < records.size(); ++i) {
        EXPECT_EQ(records[i].index, fullRun()[i].index);
        EXPECT_EQ(records[i].status, fullRun()[i].status);
        EXPECT_DOUBLE_EQ(records[i].lengthRad, fullRun()[i].lengthRad);
        EXPECT_EQ(records[i].jobs, 2);
    }
}

/// Parses an OMPL benchmark log as ompl_benchmark_statistics.py does; returns the number of runs.
int parseOmplLog(const std::string& file)
{
    std::ifstream in(file);
    std::string line;
    auto next = [&]() {
        if (!std::getline(in, line)) throw std::runtime_error("unexpected end of " + file);
        return line;
    };
    if (next().rfind("OMPL version ", 0) != 0) throw std::runtime_error("no version line");
    if (next().rfind("Experiment ", 0) != 0) throw std::runtime_error("no experiment line");
    if (next().rfind("Running on ", 0) != 0) throw std::runtime_error("no host line");
    if (next().rfind("Starting at ", 0) != 0) throw std::runtime_error("no date line");
    for (int block = 0; block < 2; ++block) {
        if (next() != "<<<|") throw std::runtime_error("no <<<| block");
        while (next() != "|>>>") {
        }
    }
    const char* counted[] = {" is the random seed", " seconds per run", " MB per run", " runs per planner",
                             " seconds spent to collect the data"};
    for (const char* suffix : counted)
        if (next().find(suffix) == std::string::npos) throw std::runtime_error(std::string("missing '") + suffix + "'");
    const int enums = std::stoi(next().substr(0, line.find(' ')));
    for (int i = 0; i < enums; ++i)
        if (next().find('|') == std::string::npos) throw std::runtime_error("bad enum line");
    const int planners = std::stoi(next().substr(0, line.find(' ')));
    int runs = 0;
    for (int p = 0; p < planners; ++p) {
        next();  // planner name
        const int common = std::stoi(next().substr(0, line.find(' ')));
        for (int i = 0; i < common; ++i)
            if (next().find(" = ") == std::string::npos) throw std::runtime_error("bad common property");
        const int properties = std::stoi(next().substr(0, line.find(' ')));
        for (int i = 0; i < properties; ++i) {
            const std::string type = next().substr(line.rfind(' ') + 1);
            if (type != "REAL" && type != "INTEGER" && type != "BOOLEAN" && type != "ENUM")
                throw std::runtime_error("bad property type " + type);
        }
        runs = std::stoi(next().substr(0, line.find(' ')));
        for (int r = 0; r < runs; ++r) {
            next();
            int fields = 0;
            for (char c : line) fields += c == ';';
            if (fields != properties || line.back() != ';') throw std::runtime_error("bad run line: " + line);
        }
        if (next() != ".") throw std::runtime_error("no closing '.'");
    }
    return runs;
}

// The written results: records, Table II in Markdown and CSV, OMPL logs that parse.
TEST(Benchmark, ResultsFilesAndOmplLogGrammar)
{
    const std::string dir = test::scratchDir("results");
    writeBenchmarkResults(dir, smallExperiment(), fullRun(), "made in a test");
    const auto back = readRunRecords(dir);
    ASSERT_EQ(back.size(), fullRun().size());
    EXPECT_EQ(back[3].toJson(), fullRun()[3].toJson());
    std::ifstream md(dir + "/summary.md");
    std::string text((std::istreambuf_iterator<char>(md)), {});
    for (const char* row : {"# of used PMDs", "Space dimension", "Success rate [%]", "Used time [ms]", "# of tree nodes",
                            "Solution length [rad]", "Valid segments [%]", "# of collision checks", "Path in B_q [%]"})
        EXPECT_NE(text.find(row), std::string::npos) << row;
    int logs = 0;
    for (const auto& entry : fs::directory_iterator(dir + "/logs")) {
        EXPECT_EQ(parseOmplLog(entry.path().string()), 3) << entry.path();
        ++logs;
    }
    EXPECT_EQ(logs, 2);
}

}  // namespace
}  // namespace sinergia::experiments
