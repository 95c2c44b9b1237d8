// End-to-end: demonstrations -> mapping -> bases -> likeness -> task map -> time fit, with plots,
// through the real sinergia-cli binary on the bundled dual-arm scene.

#include "tests/cli/cli_runner.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace sinergia::test {
namespace {

const std::string kDual = "scenes/dual_arm/scene.yaml";

bool isPng(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    char magic[8] = {};
    in.read(magic, 8);
    return std::filesystem::file_size(path) > 1000 && std::string(magic + 1, 3) == "PNG";
}

// The whole analytics chain runs from the command line and every figure renders.
TEST(CliSynergy, FromDemonstrationsToTaskMap)
{
    const std::string dir = scratchDir("synergy-chain");
    std::vector<std::string> bases;
    for (const char* task : {"assembly", "box", "free"}) {
        const std::string t = task;
        CliRun record = runCli("demo record " + kDual + " --task " + t + " --operators 2 --executions 3 --seed 4 --out " + dir + "/" + t + ".rec.csv");
        ASSERT_EQ(record.exitCode, 0) << record.err;
        CliRun map = runCli("demo map " + kDual + " " + dir + "/" + t + ".rec.csv --out " + dir + "/" + t + ".joints.csv");
        ASSERT_EQ(map.exitCode, 0) << map.err;
        EXPECT_EQ(map.json()["mapped"].get<long>() + map.json()["unreachable"].get<long>(), map.json()["samples"].get<long>());
        // 6 executions, each one run or split with its reasons counted; no step above the bound
        EXPECT_EQ(map.json()["runs"].get<long>() - map.json()["splits"].get<long>(), 6) << t;
        EXPECT_LE(map.json()["largest_step_rad"].get<double>(), 0.5);
        EXPECT_TRUE(map.json()["split_reasons"].contains("limits"));
        // a table named TASK.joints.csv names its basis TASK (--name for another): the likeness
        // matrix and the task map then speak of the tasks
        CliRun compute = runCli("synergies compute " + dir + "/" + t + ".joints.csv --out " + dir + "/" + t +
                                ".basis.json --plot " + dir + "/" + t + ".png");
        ASSERT_EQ(compute.exitCode, 0) << compute.err;
        EXPECT_EQ(compute.json()["name"], t);
        EXPECT_EQ(compute.json()["runs"], map.json()["runs"]) << "the table keeps the runs";
        EXPECT_TRUE(isPng(dir + "/" + t + ".png"));
        bases.push_back(dir + "/" + t + ".basis.json");
    }
    // velocity synergies of free movement, then a demonstration scored against them, run by run,
    // next to random walks with its step lengths
    CliRun velocity = runCli("synergies velocity " + dir + "/free.joints.csv --min-samples 300 --out " + dir + "/free.partition.json");
    ASSERT_EQ(velocity.exitCode, 0) << velocity.err;
    EXPECT_EQ(velocity.json()["runs"].get<long>(), 6);
    CliRun scored = runCli("humanlike " + kDual + " " + dir + "/box.joints.csv --partition " + dir + "/free.partition.json --random-walks 3");
    ASSERT_EQ(scored.exitCode, 0) << scored.err;
    EXPECT_EQ(scored.json()["runs"].get<long>(), 6);
    EXPECT_GT(scored.json()["human_likeness"].get<double>(), scored.json()["random_walk"]["mean"].get<double>());
    EXPECT_EQ(scored.json()["random_walk"]["walks"], 3);

    CliRun show = runCli("synergies show " + bases[0] + " --json");
    ASSERT_EQ(show.exitCode, 0) << show.err;
    EXPECT_EQ(show.json()["rows"].size(), 12u);
    EXPECT_NEAR(show.json()["rows"][11]["accumulated"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(show.json()["lambda"].get<double>(), 2.8578, 1e-4);
    CliRun table = runCli("synergies show " + bases[0]);
    EXPECT_NE(table.out.find("total variance"), std::string::npos);

    CliRun likeness = runCli("likeness " + bases[0] + " " + bases[1] + " " + bases[2] + " --out " + dir +
                             "/likeness.json --plot " + dir + "/heatmap.png");
    ASSERT_EQ(likeness.exitCode, 0) << likeness.err;
    auto l = likeness.json();
    EXPECT_EQ(l["tasks"], (nlohmann::json{"assembly", "box", "free"}));
    EXPECT_DOUBLE_EQ(l["likeness"][1][1].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(l["likeness"][0][2].get<double>(), l["likeness"][2][0].get<double>());
    EXPECT_TRUE(isPng(dir + "/heatmap.png"));

    CliRun map = runCli("taskmap " + dir + "/likeness.json --origin free --out " + dir + "/map.json --plot " + dir + "/map.png");
    ASSERT_EQ(map.exitCode, 0) << map.err;
    std::ifstream in(dir + "/map.json");
    auto m = nlohmann::json::parse(in);
    for (const char* key : {"tasks", "points", "points_2d", "max_relative_error", "mds_max_relative_error", "plane_distances", "families"})
        EXPECT_TRUE(m.contains(key)) << key;
    EXPECT_EQ(m["origin"], "free");
    EXPECT_TRUE(isPng(dir + "/map.png"));

    std::ofstream(dir + "/times.csv") << "task,basis,q,time\nassembly,none,12,82.9\nassembly,assembly,2,42.0\n"
                                         "assembly,box,3,73.4\nassembly,free,7,66.5\nbox,box,3,46.2\nbox,assembly,2,93.9\nbox,free,7,103.4\n";
    CliRun fit = runCli("fit-time " + dir + "/times.csv --likeness " + dir + "/likeness.json --out " + dir + "/fit.json --plot " + dir + "/fit.png");
    ASSERT_EQ(fit.exitCode, 0) << fit.err;
    EXPECT_EQ(fit.json()["rows"], 7);
    EXPECT_EQ(fit.json()["rows_in_fit"], 6) << "the full-space row only normalises";
    EXPECT_TRUE(isPng(dir + "/fit.png"));
}

// The CMU BVH imports into the scene and maps (skipped without shared data).
TEST(CliSynergy, ImportBvhAndMap)
{
    SINERGIA_REQUIRE_SHARED(sharedData("mocap_cmu/14_37.bvh"));
    const std::string dir = scratchDir("bvh");
    CliRun import = runCli("demo import-bvh " + kDual + " " + sharedDataDir() + "/mocap_cmu/14_37.bvh --out " + dir + "/rec.csv");
    ASSERT_EQ(import.exitCode, 0) << import.err;
    CliRun map = runCli("demo map " + kDual + " " + dir + "/rec.csv --out " + dir + "/joints.csv");
    ASSERT_EQ(map.exitCode, 0) << map.err;
    EXPECT_GT(map.json()["mapped"].get<double>(), 0.9 * map.json()["samples"].get<double>());
}

// Bad inputs: unknown task, ragged CSV, one sample, a likeness file of the wrong shape.
TEST(CliSynergy, BadInputsAreClearErrors)
{
    const std::string dir = scratchDir("synergy-bad");
    CliRun unknown = runCli("demo record " + kDual + " --task juggling --out " + dir + "/x.csv");
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.err.find("assembly"), std::string::npos) << "lists the tasks: " << unknown.err;
    std::ofstream(dir + "/ragged.csv") << "a,b\n1,2\n3\n";
    CliRun ragged = runCli("synergies compute " + dir + "/ragged.csv --out " + dir + "/b.json");
    EXPECT_EQ(ragged.exitCode, 2);
    EXPECT_NE(ragged.err.find("ragged.csv:3"), std::string::npos) << ragged.err;
    std::ofstream(dir + "/one.csv") << "a,b\n1,2\n";
    EXPECT_EQ(runCli("synergies compute " + dir + "/one.csv --out " + dir + "/b.json").exitCode, 2);
    std::ofstream(dir + "/empty.csv") << "";
    EXPECT_EQ(runCli("synergies compute " + dir + "/empty.csv --out " + dir + "/b.json").exitCode, 2);
    std::ofstream(dir + "/l.json") << R"({"tasks": ["a", "b"], "likeness": [[1, 0.5]]})";
    EXPECT_EQ(runCli("taskmap " + dir + "/l.json --out " + dir + "/m.json").exitCode, 2);
    EXPECT_FALSE(std::filesystem::exists(dir + "/b.json")) << "nothing written on bad input";
}

}  // namespace
}  // namespace sinergia::test
