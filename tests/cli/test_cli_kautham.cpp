// End-to-end: Kautham's demo problems as scenes (info, check, plan --query, validate), kautham
// import and the imported files planned again, --models for problems away from their models.

#include "tests/cli/cli_runner.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace sinergia::test {
namespace {
namespace fs = std::filesystem;

const std::string kDemos = sharedData("kautham/demos/OMPL_geo_demos");
const std::string kUr5 = kDemos + "/UR5/ur5_table.xml";
const std::string kCube = kDemos + "/Synergies/artificialRRT.xml";

TEST(CliKautham, ProblemIsAScene)
{
    SINERGIA_REQUIRE_SHARED(kUr5);
    const CliRun info = runCli("info " + kUr5 + " --json");
    ASSERT_EQ(info.exitCode, 0) << info.err;
    const auto json = info.json();
    EXPECT_EQ(json["dof"], 6);
    EXPECT_EQ(json["obstacles"].size(), 1u);
    EXPECT_TRUE(json["configurations"].contains("query1_init"));
    EXPECT_EQ(runCli("check " + kUr5 + " --config query1_goal").exitCode, 0);
}

TEST(CliKautham, PlansAQueryAsKauthamDoesAndTheResultValidates)
{
    SINERGIA_REQUIRE_SHARED(kUr5);
    const std::string out = scratchFile("kautham_ur5.path.json");
    const CliRun plan = runCli("plan " + kUr5 + " --query 1 --seed 3 --out " + out);
    ASSERT_EQ(plan.exitCode, 0) << plan.err;
    const auto json = plan.json();
    EXPECT_EQ(json["status"], "exact");
    EXPECT_EQ(json["planner"], "RRT");  // omplRRT
    EXPECT_EQ(json["kautham"]["planner"], "omplRRT -> RRT");
    EXPECT_DOUBLE_EQ(json["time_limit_s"].get<double>(), 1.0);  // _Max Planning Time
    EXPECT_DOUBLE_EQ(json["kautham"]["kautham_motion_step"].get<double>(), 0.004);
    EXPECT_NE(plan.err.find("Speed Factor"), std::string::npos) << "a parameter with no effect is named";
    const CliRun validate = runCli("validate " + kUr5 + " " + out);
    EXPECT_EQ(validate.exitCode, 0) << validate.out << validate.err;
    // the same seed, the same path: the planner's (the shortcutting after it stops at its own time
    // limit, which a slow build, a sanitizer's, can reach); a longer limit cannot change a path found
    const CliRun again = runCli("plan " + kUr5 + " --query 1 --seed 3 --time-limit 30");
    EXPECT_EQ(again.json()["status"], "exact");
    EXPECT_EQ(again.json()["length_before_simplify_rad"], json["length_before_simplify_rad"]);
    // a query the problem does not have
    const CliRun missing = runCli("plan " + kCube + " --query 2");
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("1 queries"), std::string::npos) << missing.err;
}

TEST(CliKautham, ImportWritesFilesThatPlanTheSameQuery)
{
    SINERGIA_REQUIRE_SHARED(kCube);
    const std::string dir = scratchDir("kautham_import_cube");
    const CliRun import = runCli("kautham import " + kCube + " --out " + dir);
    ASSERT_EQ(import.exitCode, 0) << import.err;
    for (const char* file : {"scene.yaml", "planner.yaml", "IMPORT.md"}) EXPECT_TRUE(fs::exists(fs::path(dir) / file)) << file;
    std::ifstream md(fs::path(dir) / "IMPORT.md");
    std::stringstream text;
    text << md.rdbuf();
    EXPECT_NE(text.str().find("omplRRT -> RRT"), std::string::npos) << text.str();
    const CliRun plan = runCli("plan " + dir + "/scene.yaml --start query1_init --goal query1_goal --planner RRT --param range=0.1");
    ASSERT_EQ(plan.exitCode, 0) << plan.err;
    EXPECT_EQ(plan.json()["status"], "exact");
}

TEST(CliKautham, QpOfAPathAgainstKauthamsSynergyTree)
{
    SINERGIA_REQUIRE_SHARED(kCube);
    const std::string out = scratchFile("kautham_cube.path.json");
    ASSERT_EQ(runCli("plan " + kCube + " --query 1 --seed 2 --out " + out).exitCode, 0);
    const CliRun q = runCli("humanlike " + kCube + " " + out + " --partition " + kDemos + "/Synergies/controls/artificialSynergyTree.xml");
    ASSERT_EQ(q.exitCode, 0) << q.err;
    EXPECT_GT(q.json()["segments"].get<int>(), 0) << q.out;
}

TEST(CliKautham, ModelsFolderForAProblemAwayFromItsModels)
{
    SINERGIA_REQUIRE_SHARED(kCube);
    const std::string dir = scratchDir("kautham_moved");
    fs::create_directories(fs::path(dir) / "controls");
    fs::copy_file(kCube, fs::path(dir) / "p.xml", fs::copy_options::overwrite_existing);
    for (const char* f : {"bigcube_R2.cntr", "artificialSynergyTree.xml"})
        fs::copy_file(kDemos + "/Synergies/controls/" + f, fs::path(dir) / "controls" / f, fs::copy_options::overwrite_existing);
    const CliRun lost = runCli("info " + dir + "/p.xml");
    EXPECT_EQ(lost.exitCode, 2);
    EXPECT_NE(lost.err.find("--models"), std::string::npos) << lost.err;
    const CliRun found = runCli("info " + dir + "/p.xml --models " + sharedData("kautham/demos/models"));
    EXPECT_EQ(found.exitCode, 0) << found.err;
}

}  // namespace
}  // namespace sinergia::test
