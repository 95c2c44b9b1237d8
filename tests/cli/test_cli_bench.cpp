// End-to-end: task planning, benchmarks with shards, the new-task procedure and reproduce,
// through the real sinergia-cli binary, in short configurations.

#include "tests/cli/cli_runner.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace sinergia::test {
namespace {

const std::string kDual = "scenes/dual_arm/scene.yaml";

std::string readText(const std::string& path)
{
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

/// A basis of the pouring task from a short demonstration.
std::string pouringBasis(const std::string& dir)
{
    EXPECT_EQ(runCli("demo record " + kDual + " --task pouring --operators 1 --executions 3 --out " + dir + "/p.rec.csv").exitCode, 0);
    EXPECT_EQ(runCli("demo map " + kDual + " " + dir + "/p.rec.csv --collision-aware --drop-colliding --out " + dir + "/p.csv").exitCode, 0);
    EXPECT_EQ(runCli("synergies compute " + dir + "/p.csv --name pouring --out " + dir + "/pouring.json").exitCode, 0);
    return dir + "/pouring.json";
}

// plan --task in B_q of the task's basis: the path is valid end to end, mostly inside B_q.
TEST(CliTaskPlan, PlansInTheSubspaceAndInTheFullSpace)
{
    const std::string dir = scratchDir("task-plan");
    const std::string basis = pouringBasis(dir);
    CliRun sub = runCli("plan " + kDual + " --task pouring --basis " + basis + " --queries 20 --select 3 --threads 1 --seed 2 --out " + dir + "/sub.json");
    ASSERT_EQ(sub.exitCode, 0) << sub.out << sub.err;
    auto s = sub.json();
    EXPECT_EQ(s["status"], "exact");
    EXPECT_TRUE(s["valid"].get<bool>());
    EXPECT_GT(s["pmds"].get<int>(), 0);
    EXPECT_EQ(s["dimension"], s["pmds"]);
    EXPECT_GT(s["path_in_subspace"].get<double>(), 0.0);
    for (const char* key : {"queries_sampled", "queries_kept", "winner", "threads", "time_s", "collision_checks"})
        EXPECT_TRUE(s.contains(key)) << key;
    EXPECT_EQ(runCli("validate " + kDual + " " + dir + "/sub.json").exitCode, 0);

    CliRun full = runCli("plan " + kDual + " --task pouring --queries 10 --select 2 --threads 1");
    ASSERT_EQ(full.exitCode, 0) << full.err;
    EXPECT_EQ(full.json()["dimension"], 12);
    EXPECT_EQ(full.json()["pmds"], 0);
    EXPECT_EQ(runCli("plan " + kDual + " --task free").exitCode, 2) << "free movement has no goal";
}

// bench: shards 0/2 and 1/2 merged give the tables one run gives.
TEST(CliBench, ShardsMergeToOneRun)
{
    const std::string dir = scratchDir("bench");
    const std::string basis = pouringBasis(dir);
    std::ofstream(dir + "/exp.yaml") << "name: cli\nscene: " SINERGIA_SOURCE_DIR "/" + kDual + "\nruns: 2\ntime_limit: 3\nseed: 3\n"
                                        "queries: 10\nselect: 2\nbases: {pouring: " + basis + "}\ntasks: [pouring]\n";
    ASSERT_EQ(runCli("bench " + dir + "/exp.yaml --out " + dir + "/all --quiet").exitCode, 0);
    // a bench killed after its first run, in the middle of writing the second record: a re-run
    // with the same --out resumes, and keeps the finished run
    {
        std::filesystem::create_directories(dir + "/killed");
        std::filesystem::copy_file(dir + "/all/experiment.json", dir + "/killed/experiment.json");
        std::ifstream all(dir + "/all/records.jsonl");
        std::string first, second;
        std::getline(all, first);
        std::getline(all, second);
        std::ofstream(dir + "/killed/records.jsonl") << first << "\n" << second.substr(0, second.size() / 2);
        CliRun resumed = runCli("bench " + dir + "/exp.yaml --out " + dir + "/killed --quiet");
        ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
        EXPECT_EQ(resumed.json()["resumed_runs"], 1);
        EXPECT_EQ(resumed.json()["runs"], 4);  // 2 cases x 2 runs, one kept
        EXPECT_EQ(readText(dir + "/killed/records.jsonl").substr(0, first.size()), first);
        // records repeated (concatenated by hand) are one run each
        std::ofstream(dir + "/killed/records.jsonl", std::ios::app) << first << "\n" << first << "\n";
        CliRun repeated = runCli("bench " + dir + "/exp.yaml --out " + dir + "/killed --quiet");
        ASSERT_EQ(repeated.exitCode, 0) << repeated.err;
        EXPECT_EQ(repeated.json()["runs"], 4);
        EXPECT_NE(repeated.err.find("2 repeated run records dropped"), std::string::npos) << repeated.err;
        // a folder another process writes is refused, not shared: each would lose the other's runs
        {
            const int held = ::open((dir + "/killed/.lock").c_str(), O_RDWR | O_CREAT, 0666);
            ASSERT_GE(held, 0);
            ASSERT_EQ(::flock(held, LOCK_EX | LOCK_NB), 0);
            CliRun locked = runCli("bench " + dir + "/exp.yaml --out " + dir + "/killed --quiet");
            EXPECT_EQ(locked.exitCode, 2);
            EXPECT_NE(locked.err.find("another process"), std::string::npos) << locked.err;
            ::close(held);
        }
        // another experiment's folder is refused, and left as it was
        CliRun other = runCli("bench " + dir + "/exp.yaml --runs 1 --out " + dir + "/killed --quiet");
        EXPECT_EQ(other.exitCode, 2);
        EXPECT_NE(other.err.find("another experiment"), std::string::npos) << other.err;
        EXPECT_NE(other.err.find("'runs' is 2 there and 1 here"), std::string::npos) << other.err << ": it names the setting";
        // a file as --out
        std::ofstream(dir + "/file") << "x";
        EXPECT_EQ(runCli("bench " + dir + "/exp.yaml --out " + dir + "/file --quiet").exitCode, 2);
    }
    // a folder from before the motion order was recorded counted its checks in order: it resumes
    // with --motion-order in-order, and not with the default
    {
        std::filesystem::create_directories(dir + "/old");
        auto experiment = nlohmann::json::parse(readText(dir + "/all/experiment.json"));
        EXPECT_EQ(experiment["motion_order"], "halving");
        experiment.erase("motion_order");
        std::ofstream(dir + "/old/experiment.json") << experiment.dump(2);
        std::filesystem::copy_file(dir + "/all/records.jsonl", dir + "/old/records.jsonl");
        CliRun refused = runCli("bench " + dir + "/exp.yaml --out " + dir + "/old --quiet");
        EXPECT_EQ(refused.exitCode, 2);
        EXPECT_NE(refused.err.find("--motion-order in-order resumes it"), std::string::npos) << refused.err;
        CliRun resumed = runCli("bench " + dir + "/exp.yaml --out " + dir + "/old --quiet --motion-order in-order");
        ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
        EXPECT_EQ(resumed.json()["resumed_runs"], 4);
        // merged, it says how its checks were counted
        ASSERT_EQ(runCli("bench merge " + dir + "/old --out " + dir + "/old_merged").exitCode, 0);
        EXPECT_EQ(nlohmann::json::parse(readText(dir + "/old_merged/experiment.json"))["motion_order"], "in-order");
        EXPECT_NE(readText(dir + "/old_merged/summary.md").find("motions checked in order"), std::string::npos);
        EXPECT_EQ(runCli("bench " + dir + "/exp.yaml --out " + dir + "/x --motion-order sideways --quiet").exitCode, 2);
    }
    // a folder from before the winner rule was recorded raced its task queries on the wall clock:
    // not resumed with runs of the clock of samples
    {
        std::filesystem::create_directories(dir + "/raced");
        auto experiment = nlohmann::json::parse(readText(dir + "/all/experiment.json"));
        EXPECT_EQ(experiment["winner"], "fewest-samples");
        experiment.erase("winner");
        std::ofstream(dir + "/raced/experiment.json") << experiment.dump(2);
        CliRun refused = runCli("bench " + dir + "/exp.yaml --out " + dir + "/raced --quiet");
        EXPECT_EQ(refused.exitCode, 2);
        EXPECT_NE(refused.err.find("'winner' is \"wall-clock\" there"), std::string::npos) << refused.err;
    }
    // the motion resolution is part of the experiment: a folder checked at another one is refused,
    // naming the resolution that resumes it
    {
        auto experiment = nlohmann::json::parse(readText(dir + "/all/experiment.json"));
        EXPECT_EQ(experiment["motion_resolution"], 0.0);  // the scene's
        CliRun finer = runCli("bench " + dir + "/exp.yaml --out " + dir + "/all --resolution 0.01 --quiet");
        EXPECT_EQ(finer.exitCode, 2);
        EXPECT_NE(finer.err.find("leave out --resolution"), std::string::npos) << finer.err;
        ASSERT_EQ(runCli("bench " + dir + "/exp.yaml --runs 1 --out " + dir + "/fine --resolution 0.01 --quiet").exitCode, 0);
        EXPECT_EQ(nlohmann::json::parse(readText(dir + "/fine/experiment.json"))["motion_resolution"], 0.01);
        EXPECT_NE(readText(dir + "/fine/summary.md").find("every 0.01 rad"), std::string::npos);
        CliRun coarse = runCli("bench " + dir + "/exp.yaml --runs 1 --out " + dir + "/fine --quiet");
        EXPECT_EQ(coarse.exitCode, 2);
        EXPECT_NE(coarse.err.find("--resolution 0.01 resumes it"), std::string::npos) << coarse.err;
    }
    // how runs are spread over processes (--jobs) and the path the experiment is read through (a
    // link) are not settings: shards made either way merge
    std::filesystem::create_directory_symlink(dir, dir + "/link");
    ASSERT_EQ(runCli("bench " + dir + "/exp.yaml --out " + dir + "/s0 --shard 0/2 --jobs 2 --quiet").exitCode, 0);
    ASSERT_EQ(runCli("bench " + dir + "/link/exp.yaml --out " + dir + "/s1 --shard 1/2 --quiet").exitCode, 0);
    // one shard alone merges, and its summary says what is missing
    CliRun half = runCli("bench merge " + dir + "/s0 --out " + dir + "/half");
    EXPECT_EQ(half.exitCode, 1) << half.err;
    EXPECT_FALSE(half.json()["complete"].get<bool>());
    EXPECT_NE(readText(dir + "/half/summary.md").find("Incomplete: 2 of 4 runs merged"), std::string::npos)
        << readText(dir + "/half/summary.md");
    CliRun merge = runCli("bench merge " + dir + "/s0 " + dir + "/s1 --out " + dir + "/merged");
    ASSERT_EQ(merge.exitCode, 0) << merge.err;
    EXPECT_TRUE(merge.json()["complete"].get<bool>());
    // the same records, hence the same tables, timings aside
    std::ifstream a(dir + "/all/records.jsonl"), b(dir + "/merged/records.jsonl");
    std::string la, lb;
    int lines = 0;
    while (std::getline(a, la) && std::getline(b, lb)) {
        auto ja = nlohmann::json::parse(la), jb = nlohmann::json::parse(lb);
        for (auto* j : {&ja, &jb})
            for (const char* k : {"time_s", "cpu_s", "planning_cpu_s", "peak_memory_mb", "jobs"}) j->erase(k);
        EXPECT_EQ(ja, jb);
        ++lines;
    }
    EXPECT_EQ(lines, 4);
    for (const char* file : {"summary.md", "summary.csv", "records.jsonl", "experiment.json"})
        EXPECT_TRUE(std::filesystem::exists(dir + "/merged/" + file)) << file;
    EXPECT_NE(readText(dir + "/merged/summary.md").find("Success rate [%]"), std::string::npos);
    EXPECT_EQ(runCli("bench " + dir + "/exp.yaml --out " + dir + "/x --shard 2/2").exitCode, 2);
}

// plan-new-task ranks the library by likeness to the virtual basis of the Free-movement plan.
TEST(CliNewTask, RanksTheLibraryAndReplans)
{
    const std::string dir = scratchDir("new-task");
    const std::string basis = pouringBasis(dir);
    // the pouring basis plays both roles here: the procedure's mechanics, in a few seconds
    CliRun run = runCli("plan-new-task " + kDual + " --task pouring --free " + basis + " --library " + basis +
                        " --queries 20 --select 3 --threads 1 --time-limit 5");
    auto j = run.json();
    ASSERT_TRUE(j.contains("with_free")) << run.out;
    EXPECT_EQ(j["with_free"]["status"], "exact");
    EXPECT_TRUE(j["likeness_to_virtual_basis"].empty()) << "the Free-movement basis is left out of the ranking";
    EXPECT_EQ(run.exitCode, 1) << "no basis left to re-plan with";
}

// reproduce writes the report with every table and figure (a very short configuration).
TEST(CliReproduce, WritesTheReport)
{
    const std::string dir = scratchDir("reproduce");
    CliRun run = runCli("reproduce --out " + dir + " --runs 1 --time-limit 1 --operators 1 --executions 2 --queries 10 --select 2");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(run.json()["complete"].get<bool>());
    EXPECT_FALSE(std::filesystem::exists(dir + "/INCOMPLETE.md")) << "a finished report is not marked incomplete";
    const std::string report = readText(dir + "/README.md");
    for (const char* heading : {"Table I", "Table III", "Fig. 6", "Table II", "Fig. 7", "Table IV", "The Bottle plan"})
        EXPECT_NE(report.find(heading), std::string::npos) << heading;
    for (const char* file : {"fig5_free.png", "table3_likeness.png", "fig6_taskmap.png", "likeness.json", "taskmap.json",
                             "table2/summary.csv"})
        EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
    EXPECT_NE(report.find("runs per case"), std::string::npos) << "tables say how they were made";
    // the Bottle plans the report names are there, and valid in the task's scene (with the
    // Free-movement PMDs, Bottle plans in this configuration)
    EXPECT_NE(report.find("bottle_free.path.json"), std::string::npos);
    for (const std::string basis : {"free", "assembly", "pouring", "box"}) {
        const std::string file = "bottle_" + basis + ".path.json";
        if (report.find(file) == std::string::npos) continue;
        CliRun check = runCli("validate " + kDual + " " + dir + "/" + file);
        EXPECT_EQ(check.exitCode, 0) << file << ": " << check.out;
        EXPECT_TRUE(std::filesystem::exists(dir + "/bottle_path.png"));
    }
}

}  // namespace
}  // namespace sinergia::test
