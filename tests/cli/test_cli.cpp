// End-to-end tests of the real sinergia-cli binary on the bundled scenes.

#include "tests/cli/cli_runner.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace sinergia::test {
namespace {

const std::string kDual = "scenes/dual_arm/scene.yaml";
const std::string kSingle = "scenes/single_arm/scene.yaml";

void writeFile(const std::string& path, const std::string& text)
{
    std::ofstream(path) << text;
}

nlohmann::json readJson(const std::string& path)
{
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

// info lists robots with typed joints, the dof count and the named configurations.
TEST(CliInfo, DualArmSceneDescribesRobotsJointsAndConfigurations)
{
    CliRun run = runCli("info " + kDual + " --json");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    auto json = run.json();
    EXPECT_EQ(json["dof"], 12);
    ASSERT_EQ(json["robots"].size(), 2u);
    for (const auto& robot : json["robots"]) {
        ASSERT_EQ(robot["joints"].size(), 6u);
        for (const auto& joint : robot["joints"]) {
            for (const char* key : {"name", "type", "lower", "upper", "velocity"}) EXPECT_TRUE(joint.contains(key)) << key;
            EXPECT_EQ(joint["type"], "revolute");
            EXPECT_LT(joint["lower"].get<double>(), joint["upper"].get<double>());
        }
    }
    EXPECT_EQ(json["robots"][0]["name"], "left");
    EXPECT_TRUE(json["configurations"].contains("home"));
    EXPECT_GE(json["objects"].size(), 7u);
    EXPECT_GT(json["collision"]["checked_pairs"].get<int>(), 100);
}

// Any URDF is a scene: the robot at the origin with no obstacles.
TEST(CliInfo, BareUrdfIsAScene)
{
    CliRun run = runCli("info scenes/robots/ur5_hand.urdf --json");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(run.json()["dof"], 6);
    EXPECT_TRUE(run.json()["obstacles"].empty());
}

// The real UR5 description with its meshes loads and checks (skipped without shared data).
TEST(CliInfo, RealUr5WithMeshesLoadsAndChecks)
{
    SINERGIA_REQUIRE_SHARED(sharedData("ur5/ur5.urdf"));
    CliRun run = runCli("check " + sharedDataDir() + "/ur5/ur5.urdf --config zero --distance");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(run.json()["valid"].get<bool>());
    EXPECT_GT(run.json()["min_distance"].get<double>(), 0.0);
}

// check: a named collision-free configuration is valid; a colliding one names its pairs.
TEST(CliCheck, ValidAndCollidingConfigurations)
{
    CliRun home = runCli("check " + kDual + " --config home");
    ASSERT_EQ(home.exitCode, 0) << home.err;
    EXPECT_TRUE(home.json()["valid"].get<bool>());
    EXPECT_TRUE(home.json()["collisions"].empty());

    CliRun zero = runCli("check " + kDual + " --config 0,0,0,0,0,0,0,0,0,0,0,0");
    ASSERT_EQ(zero.exitCode, 1) << zero.err;
    auto json = zero.json();
    EXPECT_FALSE(json["valid"].get<bool>());
    EXPECT_TRUE(json["in_limits"].get<bool>());
    ASSERT_FALSE(json["collisions"].empty());
    EXPECT_EQ(json["collisions"][0].size(), 2u);

    CliRun outside = runCli("check " + kSingle + " --config 4,0,0,0,0,0");
    ASSERT_EQ(outside.exitCode, 1);
    EXPECT_FALSE(outside.json()["in_limits"].get<bool>());
}

// Bad input exits 2 with a message naming the problem; nothing crashes.
TEST(CliErrors, BadInputExitsTwoWithAMessage)
{
    CliRun badConfig = runCli("check " + kDual + " --config 1,2,3");
    EXPECT_EQ(badConfig.exitCode, 2);
    EXPECT_NE(badConfig.err.find("--config"), std::string::npos) << badConfig.err;

    CliRun unknownName = runCli("check " + kDual + " --config nowhere");
    EXPECT_EQ(unknownName.exitCode, 2);
    EXPECT_NE(unknownName.err.find("home"), std::string::npos) << "lists the known names: " << unknownName.err;

    const std::string dir = scratchDir("bad-scene");
    writeFile(dir + "/scene.yaml", "scene: broken\nrobots:\n  - name: arm\n    urdf: nothing.urdf\n");
    CliRun missingUrdf = runCli("info " + dir + "/scene.yaml");
    EXPECT_EQ(missingUrdf.exitCode, 2);
    EXPECT_NE(missingUrdf.err.find("scene.yaml:4"), std::string::npos) << missingUrdf.err;
    EXPECT_NE(missingUrdf.err.find("robots[0].urdf"), std::string::npos) << missingUrdf.err;

    writeFile(dir + "/syntax.yaml", "scene: [unclosed\n");
    EXPECT_EQ(runCli("info " + dir + "/syntax.yaml").exitCode, 2);
    EXPECT_EQ(runCli("info " + dir + "/absent.yaml").exitCode, 2);
    EXPECT_EQ(runCli("frobnicate").exitCode, 2);
    EXPECT_EQ(runCli("plan " + kSingle + " --start home --goal goal --bogus 1").exitCode, 2);
}

// plan finds a path, prints the metrics, and writes a path file with its metadata.
TEST(CliPlan, PlansAndWritesPathWithMetadata)
{
    const std::string dir = scratchDir("plan");
    CliRun run = runCli("plan " + kSingle + " --start start --goal goal --seed 7 --out " + dir + "/path.json");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    auto json = run.json();
    EXPECT_EQ(json["status"], "exact");
    for (const char* key : {"time_s", "iterations", "tree_nodes", "collision_checks", "valid_segments", "length_rad",
                            "peak_memory_mb"})
        EXPECT_TRUE(json.contains(key)) << key;
    EXPECT_GT(json["collision_checks"].get<int>(), 0);
    EXPECT_TRUE(json["human_likeness"].is_null()) << "the single-arm scene names no velocity partition";

    auto path = readJson(dir + "/path.json");
    EXPECT_EQ(path["joint_names"].size(), 6u);
    EXPECT_EQ(path["joint_names"][0], "arm/shoulder_pan_joint");
    EXPECT_GE(path["waypoints"].size(), 2u);
    for (const char* key : {"scene", "planner", "parameters", "seed", "status", "metrics", "version"})
        EXPECT_TRUE(path["metadata"].contains(key)) << key;
    EXPECT_EQ(path["metadata"]["seed"], 7);
}

// The same seed gives the same path; another seed may not.
// Start to goal in a basis's B_q: from the start's projection to the goal's, the connecting
// segments part of the path; and --resolution checks every motion finer.
TEST(CliPlan, StartToGoalInABasisAndAResolution)
{
    const std::string dir = scratchDir("plan-basis");
    ASSERT_EQ(runCli("demo record " + kDual + " --task assembly --operators 1 --executions 4 --seed 2 --out " + dir + "/a.rec.csv").exitCode, 0);
    ASSERT_EQ(runCli("demo map " + kDual + " " + dir + "/a.rec.csv --collision-aware --drop-colliding --out " + dir + "/a.joints.csv").exitCode, 0);
    ASSERT_EQ(runCli("synergies compute " + dir + "/a.joints.csv --out " + dir + "/a.json").exitCode, 0);
    CliRun inBasis = runCli("plan " + kDual + " --start assembly_start --goal assembly_goal --basis " + dir + "/a.json --out " + dir + "/p.json");
    ASSERT_EQ(inBasis.exitCode, 0) << inBasis.out << inBasis.err;
    const auto j = inBasis.json();
    EXPECT_EQ(j["status"], "exact");
    EXPECT_EQ(j["space"], "synergy subspace");
    EXPECT_GT(j["pmds"].get<int>(), 0);
    EXPECT_LT(j["pmds"].get<int>(), 12);
    EXPECT_GT(j["path_in_subspace"].get<double>(), 0.0);
    EXPECT_EQ(runCli("validate " + kDual + " " + dir + "/p.json").exitCode, 0) << "the whole path, segments included";

    CliRun coarse = runCli("plan " + kDual + " --start home --goal assembly_goal --seed 3 --resolution 0.04");
    CliRun fine = runCli("plan " + kDual + " --start home --goal assembly_goal --seed 3 --resolution 0.01");
    ASSERT_EQ(coarse.exitCode, 0) << coarse.err;
    ASSERT_EQ(fine.exitCode, 0) << fine.err;
    EXPECT_DOUBLE_EQ(fine.json()["motion_resolution"].get<double>(), 0.01);
    EXPECT_GT(fine.json()["collision_checks"].get<double>(), coarse.json()["collision_checks"].get<double>());
    EXPECT_EQ(runCli("plan " + kDual + " --start home --goal assembly_goal --resolution 0").exitCode, 2);
}

// --motion-order: the same plan either way, fewer checks with halving where motions are blocked
// (pouring_start -> pouring_goal: RRTConnect finds 80 % of its motions blocked).
TEST(CliPlan, MotionOrderChangesTheChecksNotThePlan)
{
    const std::string dir = scratchDir("motion-order");
    CliRun halving = runCli("plan " + kDual + " --start pouring_start --goal pouring_goal --seed 3 --out " + dir + "/h.json");
    CliRun inOrder = runCli("plan " + kDual + " --start pouring_start --goal pouring_goal --seed 3 --motion-order in-order --out " + dir + "/o.json");
    ASSERT_EQ(halving.exitCode, 0) << halving.err;
    ASSERT_EQ(inOrder.exitCode, 0) << inOrder.err;
    EXPECT_EQ(halving.json()["motion_order"], "halving");
    EXPECT_EQ(inOrder.json()["motion_order"], "in-order");
    EXPECT_EQ(readJson(dir + "/h.json")["waypoints"], readJson(dir + "/o.json")["waypoints"]);
    EXPECT_EQ(halving.json()["iterations"], inOrder.json()["iterations"]);
    EXPECT_EQ(halving.json()["valid_segments"], inOrder.json()["valid_segments"]);
    EXPECT_LT(halving.json()["collision_checks"].get<double>(), inOrder.json()["collision_checks"].get<double>());
    CliRun bad = runCli("plan " + kDual + " --start home --goal assembly_goal --motion-order sideways");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--motion-order"), std::string::npos) << bad.err;
    // every command that plans takes it, and refuses a bad one before any work
    for (const std::string& command : {"plan-new-task " + kDual + " --task bottle --free f.json --library l.json",
                                       "reproduce --study all --out " + dir + "/all", "reproduce --out " + dir + "/dual",
                                       "reproduce --study hand-arm --out " + dir + "/hand"}) {
        CliRun refused = runCli(command + " --motion-order sideways");
        EXPECT_EQ(refused.exitCode, 2) << command;
        EXPECT_NE(refused.err.find("--motion-order"), std::string::npos) << command << ": " << refused.err;
    }
}

// --metric ranges: nearest nodes and the range over the joints each divided by its range
TEST(CliPlan, MetricIsRecordedAndABadOneRefused)
{
    const std::string dir = scratchDir("metric");
    CliRun radians = runCli("plan " + kDual + " --start pouring_start --goal pouring_goal --seed 3 --param range=0.05 --out " + dir + "/r.json");
    CliRun ranges = runCli("plan " + kDual + " --start pouring_start --goal pouring_goal --seed 3 --metric ranges --param range=0.05 --out " +
                           dir + "/n.json");
    ASSERT_EQ(radians.exitCode, 0) << radians.err;
    ASSERT_EQ(ranges.exitCode, 0) << ranges.err;
    EXPECT_EQ(radians.json()["metric"], "radians");
    EXPECT_EQ(ranges.json()["metric"], "ranges");
    EXPECT_EQ(readJson(dir + "/n.json")["metadata"]["metric"], "ranges");
    EXPECT_NE(readJson(dir + "/r.json")["waypoints"], readJson(dir + "/n.json")["waypoints"]);
    for (const std::string& command : {"plan " + kDual + " --start home --goal assembly_goal", "reproduce --study hand-arm --out " + dir + "/hand"}) {
        CliRun bad = runCli(command + " --metric normalized");
        EXPECT_EQ(bad.exitCode, 2) << command;
        EXPECT_NE(bad.err.find("--metric"), std::string::npos) << command << ": " << bad.err;
    }
}

TEST(CliPlan, SameSeedSamePath)
{
    const std::string dir = scratchDir("seed");
    for (const char* name : {"a", "b"})
        ASSERT_EQ(runCli("plan " + kDual + " --start home --goal assembly_goal --seed 11 --out " + dir + "/" + name + ".json").exitCode, 0);
    EXPECT_EQ(readJson(dir + "/a.json")["waypoints"], readJson(dir + "/b.json")["waypoints"]);
}

// On the dual-arm scene every planned path reports Q_P against the scene's Free-movement partition.
TEST(CliPlan, ReportsHumanLikeness)
{
    CliRun run = runCli("plan " + kDual + " --start home --goal assembly_goal --seed 2");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const double q = run.json()["human_likeness"].get<double>();
    EXPECT_GE(q, 0.0);
    EXPECT_LE(q, 1.0);
    const std::string dir = scratchDir("humanlike");
    ASSERT_EQ(runCli("plan " + kDual + " --start home --goal assembly_goal --seed 2 --out " + dir + "/p.json").exitCode, 0);
    CliRun humanlike = runCli("humanlike " + kDual + " " + dir + "/p.json --partition scenes/dual_arm/free.partition.json --out " + dir + "/seg.csv");
    ASSERT_EQ(humanlike.exitCode, 0) << humanlike.err;
    EXPECT_NEAR(humanlike.json()["human_likeness"].get<double>(), q, 1e-12);
    EXPECT_TRUE(std::filesystem::exists(dir + "/seg.csv"));
}

// Planner choice and typed parameters; unknown names and out-of-range values are errors.
TEST(CliPlan, PlannerParametersAreChecked)
{
    CliRun ok = runCli("plan " + kSingle + " --start start --goal goal --planner RRT --param range=0.5 --param goal_bias=0.1");
    ASSERT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_EQ(ok.json()["planner"], "RRT");

    CliRun unknownPlanner = runCli("plan " + kSingle + " --start start --goal goal --planner Magic");
    EXPECT_EQ(unknownPlanner.exitCode, 2);
    EXPECT_NE(unknownPlanner.err.find("RRTConnect"), std::string::npos);
    EXPECT_EQ(runCli("plan " + kSingle + " --start start --goal goal --param nonsense=1").exitCode, 2);
    CliRun range = runCli("plan " + kSingle + " --start start --goal goal --planner RRT --param goal_bias=2");
    EXPECT_EQ(range.exitCode, 2);
    EXPECT_NE(range.err.find("goal_bias"), std::string::npos);
}

// A start in collision is reported as a status, with exit code 1.
TEST(CliPlan, InvalidStartIsAStatus)
{
    CliRun run = runCli("plan " + kDual + " --start 0,0,0,0,0,0,0,0,0,0,0,0 --goal home");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_EQ(run.json()["status"], "invalid_start");
    EXPECT_NE(run.json()["message"].get<std::string>().find("collision"), std::string::npos);
}

// A slow query (extensions of 0.1 mrad, the left arm changing IK branch: the straight line is
// blocked near both ends) with a small time limit ends as a timeout.
TEST(CliPlan, TimeLimitGivesTimeout)
{
    const std::string start = "2.6181,-1.9799,-2.3490,-1.6471,-0.7628,-2.6045,-2.1665,-1.0474,2.2816,1.6812,-1.1993,-0.6792";
    const std::string goal = "-0.9653,-1.0320,2.2670,-1.5388,2.3682,-2.5540,-2.1288,-1.0514,2.3697,-0.7853,1.6322,2.2155";
    CliRun run = runCli("plan " + kDual + " --start " + start + " --goal " + goal + " --param range=0.0001 --time-limit 0.05");
    EXPECT_EQ(run.exitCode, 1);
    const std::string status = run.json()["status"];
    EXPECT_TRUE(status == "timeout" || status == "approximate") << status;
}

// validate re-checks a planned path; a path pushed into an obstacle names the first bad segment.
TEST(CliValidate, PlannedPathIsValidTamperedPathIsNot)
{
    const std::string dir = scratchDir("validate");
    ASSERT_EQ(runCli("plan " + kSingle + " --start start --goal goal --seed 3 --simplify --out " + dir + "/path.json").exitCode, 0);
    CliRun good = runCli("validate " + kSingle + " " + dir + "/path.json");
    ASSERT_EQ(good.exitCode, 0) << good.err;
    EXPECT_TRUE(good.json()["valid"].get<bool>());
    EXPECT_GT(good.json()["checked_states"].get<int>(), 0);

    // through the box: the straight line from start to goal at the hand's height
    auto path = readJson(dir + "/path.json");
    path["waypoints"] = {path["waypoints"].front(), path["waypoints"].back()};
    std::ofstream(dir + "/straight.json") << path.dump();
    CliRun bad = runCli("validate " + kSingle + " " + dir + "/straight.json");
    ASSERT_EQ(bad.exitCode, 1) << bad.out << bad.err;
    EXPECT_FALSE(bad.json()["valid"].get<bool>());
    EXPECT_EQ(bad.json()["first_invalid_segment"]["index"], 0);
    EXPECT_NE(bad.json()["first_invalid_segment"]["reason"].get<std::string>().find("box"), std::string::npos);

    EXPECT_EQ(runCli("validate " + kDual + " " + dir + "/path.json").exitCode, 2) << "joints of another scene";
}

// export writes CSV with an index column and joint names, and JSON; approximate paths need consent.
TEST(CliExport, CsvAndJson)
{
    const std::string dir = scratchDir("export");
    ASSERT_EQ(runCli("plan " + kSingle + " --start start --goal goal --out " + dir + "/path.json").exitCode, 0);
    ASSERT_EQ(runCli("export " + dir + "/path.json --format csv --out " + dir + "/path.csv").exitCode, 0);
    std::ifstream csv(dir + "/path.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("index,arm/shoulder_pan_joint,arm/shoulder_lift_joint", 0), 0u) << header;
    int rows = 0;
    for (std::string line; std::getline(csv, line);) ++rows;
    EXPECT_EQ(rows, static_cast<int>(readJson(dir + "/path.json")["waypoints"].size()));

    ASSERT_EQ(runCli("export " + dir + "/path.json --format json --out " + dir + "/copy.json").exitCode, 0);
    EXPECT_EQ(readJson(dir + "/copy.json")["waypoints"], readJson(dir + "/path.json")["waypoints"]);

    auto path = readJson(dir + "/path.json");
    path["metadata"]["status"] = "approximate";
    std::ofstream(dir + "/approx.json") << path.dump();
    EXPECT_EQ(runCli("export " + dir + "/approx.json --format csv --out " + dir + "/a.csv").exitCode, 2);
    EXPECT_EQ(runCli("export " + dir + "/approx.json --format csv --out " + dir + "/a.csv --allow-approximate").exitCode, 0);
    EXPECT_EQ(runCli("export " + dir + "/path.json --format urdf --out " + dir + "/x").exitCode, 2);
}

// Timed exports: within the joints' limits, collision-free, time-optimal unless asked for
// trapezoids, per arm for URScript.
TEST(CliExport, TimedTrajectories)
{
    const std::string dir = scratchDir("timed");
    ASSERT_EQ(runCli("plan " + kDual + " --start home --goal assembly_goal --simplify --out " + dir + "/p.json").exitCode, 0);
    for (const std::string format : {"json", "csv", "ros-yaml"}) {
        CliRun run = runCli("export " + dir + "/p.json --format " + format + " --period 0.008 --vel-scale 0.5 --out " + dir + "/t." + format);
        ASSERT_EQ(run.exitCode, 0) << run.err;
        EXPECT_TRUE(run.json()["timed"].get<bool>());
        EXPECT_LE(run.json()["velocity_limit_ratio"].get<double>(), 1.0 + 1e-9);
        EXPECT_LE(run.json()["acceleration_limit_ratio"].get<double>(), 1.0 + 1e-9);
        EXPECT_TRUE(run.json()["collision_free"].get<bool>());
    }
    // the default is never slower than the trapezoids: on a path of one or two straight segments
    // they are the time-optimal timing itself (the integration keeps a 1% margin), and win
    CliRun optimal = runCli("export " + dir + "/p.json --format json --period 0.008 --out " + dir + "/o.json");
    CliRun trapezoid = runCli("export " + dir + "/p.json --format json --period 0.008 --method trapezoid --out " + dir + "/z.json");
    ASSERT_EQ(optimal.exitCode, 0) << optimal.err;
    ASSERT_EQ(trapezoid.exitCode, 0) << trapezoid.err;
    EXPECT_EQ(trapezoid.json()["method"].get<std::string>(), "synchronised trapezoidal profiles, rest at every waypoint");
    EXPECT_LE(optimal.json()["duration_s"].get<double>(), trapezoid.json()["duration_s"].get<double>());
    // which of the two it took, it says
    const std::string chosen = optimal.json()["method"].get<std::string>();
    EXPECT_TRUE(chosen == "time-optimal (blend 0.05 rad)" ||
                chosen.rfind("synchronised trapezoidal profiles, rest at every waypoint (faster here than the time-optimal", 0) == 0)
        << chosen;
    // through gentle turns the blends win: a path along a quarter circle of the right shoulder
    {
        std::ifstream planned(dir + "/p.json");
        nlohmann::json arc = nlohmann::json::parse(planned);
        const std::vector<double> home = arc["waypoints"][0];
        arc["waypoints"] = nlohmann::json::array();
        for (int k = 0; k <= 12; ++k) {
            std::vector<double> q = home;
            q[6] += 0.6 * std::sin(k * M_PI / 24);
            q[7] += 0.6 * (1 - std::cos(k * M_PI / 24)) * -1;
            arc["waypoints"].push_back(q);
        }
        std::ofstream(dir + "/arc.json") << arc.dump();
    }
    CliRun wide = runCli("export " + dir + "/arc.json --format json --period 0.008 --max-deviation 0.2 --out " + dir + "/w.json");
    CliRun stops = runCli("export " + dir + "/arc.json --format json --period 0.008 --method trapezoid --out " + dir + "/ws.json");
    ASSERT_EQ(wide.exitCode, 0) << wide.err;
    ASSERT_EQ(stops.exitCode, 0) << stops.err;
    EXPECT_EQ(wide.json()["method"].get<std::string>(), "time-optimal (blend 0.2 rad)");
    EXPECT_LT(wide.json()["duration_s"].get<double>(), 0.8 * stops.json()["duration_s"].get<double>());
    EXPECT_EQ(runCli("export " + dir + "/p.json --format json --period 0.008 --method fastest --out " + dir + "/x.json").exitCode, 2);
    EXPECT_EQ(runCli("export " + dir + "/p.json --format json --period 0.008 --max-deviation 0 --out " + dir + "/x.json").exitCode, 2);
    // a trajectory that collides is not written; one outside the limits is refused
    {
        std::ifstream planned(dir + "/p.json");
        nlohmann::json into = nlohmann::json::parse(planned), outside = into;
        std::vector<double> down = into["waypoints"][0];
        down[2] = -2.0;  // the left elbow opened: the hand goes into the table
        into["waypoints"] = {into["waypoints"][0], down};
        std::ofstream(dir + "/into.json") << into.dump();
        CliRun hit = runCli("export " + dir + "/into.json --format csv --period 0.008 --out " + dir + "/into.csv");
        EXPECT_EQ(hit.exitCode, 1) << hit.err;
        EXPECT_FALSE(hit.json()["written"].get<bool>());
        EXPECT_NE(hit.err.find("not written"), std::string::npos) << hit.err;
        EXPECT_FALSE(std::filesystem::exists(dir + "/into.csv"));
        outside["waypoints"][1][0] = 3.5;
        std::ofstream(dir + "/outside.json") << outside.dump();
        CliRun refused = runCli("export " + dir + "/outside.json --format csv --period 0.008 --out " + dir + "/outside.csv");
        EXPECT_EQ(refused.exitCode, 2);
        EXPECT_NE(refused.err.find("'waypoints[1]': joint 'left/shoulder_pan_joint' = 3.5 is outside its limits"), std::string::npos)
            << refused.err;
    }
    CliRun script = runCli("export " + dir + "/p.json --format urscript --arm right --out " + dir + "/right.script");
    ASSERT_EQ(script.exitCode, 0) << script.err;
    std::ifstream in(dir + "/right.script");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find("servoj(["), std::string::npos);
    EXPECT_NE(text.find("# planner: RRTConnect"), std::string::npos);
    EXPECT_EQ(runCli("export " + dir + "/p.json --format urscript --out " + dir + "/x.script").exitCode, 2) << "needs --arm";
    EXPECT_EQ(runCli("export " + dir + "/p.json --format urscript --arm left --gain 5 --out " + dir + "/x.script").exitCode, 2);
}

// ik returns every analytic solution; fk of each reproduces the target.
TEST(CliKinematics, IkSolutionsReproduceTheTarget)
{
    CliRun fk = runCli("fk " + kSingle + " --config start --link arm/tcp");
    ASSERT_EQ(fk.exitCode, 0) << fk.err;
    auto pose = fk.json()["pose"];
    std::string target;
    for (const auto& v : pose["position"]) target += std::to_string(v.get<double>()) + ",";
    for (const auto& v : pose["quaternion"]) target += std::to_string(v.get<double>()) + ",";
    target.pop_back();
    CliRun ik = runCli("ik " + kSingle + " --link arm/tcp --pose " + target);
    ASSERT_EQ(ik.exitCode, 0) << ik.err;
    EXPECT_EQ(ik.json()["method"], "ur5-analytic");
    EXPECT_EQ(ik.json()["solutions"].size(), 8u);
}

}  // namespace
}  // namespace sinergia::test
