// SynergyRRTConnect (seed 000's hand-arm planner) through planMotionToGoals: multi-goal queries,
// seeds, stop tokens, validity of its paths; on a point robot among walls built for the test.

#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/stop_token.h"
#include "core/planning/motion_planner.h"
#include "core/planning/path_validator.h"
#include "core/planning/planner_registry.h"
#include "core/planning/planning_space.h"
#include "core/planning/synergy_rrt_connect.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/synergy_basis.h"

#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <chrono>
#include <random>

namespace {
using namespace sinergia;
using planning::PlanStatus;

// a sphere moved by two prismatic joints (x, y in [-1, 1] m) among walls; a closed square of
// walls around (0.5, 0.5) makes that point unreachable from outside
const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="point">
  <link name="base"/>
  <link name="slider"/>
  <link name="ball"><collision><geometry><sphere radius="0.04"/></geometry></collision></link>
  <joint name="x" type="prismatic"><parent link="base"/><child link="slider"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="y" type="prismatic"><parent link="slider"/><child link="ball"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
)";

const char* kScene = R"(scene: walls
motion_resolution: 0.01
robots:
  - {name: point, urdf: point.urdf}
obstacles:
  - {name: wall, shape: box, size: [0.1, 1.2, 0.2], pose: {position: [0.0, -0.3, 0.0]}}
  - {name: north, shape: box, size: [0.5, 0.05, 0.2], pose: {position: [0.5, 0.75, 0.0]}}
  - {name: south, shape: box, size: [0.5, 0.05, 0.2], pose: {position: [0.5, 0.25, 0.0]}}
  - {name: east, shape: box, size: [0.05, 0.5, 0.2], pose: {position: [0.75, 0.5, 0.0]}}
  - {name: west, shape: box, size: [0.05, 0.5, 0.2], pose: {position: [0.25, 0.5, 0.0]}}
)";

struct Walls {
    test::TempDir dir;
    std::shared_ptr<const scene::Scene> scene;
    std::unique_ptr<collision::CollisionWorld> world;
    planning::PlannerRegistry registry = planning::PlannerRegistry::withOmplPlanners();
    Walls()
    {
        dir.write("point.urdf", kUrdf);
        scene = scene::loadScene(dir.write("scene.yaml", kScene));
        world = std::make_unique<collision::CollisionWorld>(scene);
    }
};

/// A basis of the two coordinates around `mean`, spread `sigma` [m] along x and y.
std::shared_ptr<const synergy::SubspaceBox> box(const Eigen::Vector2d& mean, double sigma)
{
    std::mt19937 rng(1);
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::MatrixXd samples(400, 2);
    for (Eigen::Index r = 0; r < samples.rows(); ++r) samples.row(r) = (mean + Eigen::Vector2d(sigma * n(rng), 0.3 * sigma * n(rng))).transpose();
    static std::vector<synergy::SynergyBasis> keep;  // SubspaceBox copies what it needs
    return std::make_shared<synergy::SubspaceBox>(synergy::computeSynergyBasis(samples, {"point/x", "point/y"}, 0.05, 0.05, ""), 2);
}

planning::PlanRequest request(std::uint32_t seed, bool guided)
{
    planning::PlanRequest r;
    r.planner = "SynergyRRTConnect";
    r.seed = seed;
    r.timeLimit = 20.0;
    if (guided) {
        auto g = std::make_shared<planning::SynergyGuidance>();
        g->handCoordinates = {0, 1};
        g->start = box({-0.5, -0.6}, 0.3);
        g->goals = {box({0.5, 0.5}, 0.1), box({-0.5, 0.6}, 0.3)};
        r.guidance = g;
    }
    return r;
}

const Eigen::Vector2d kStart(-0.5, -0.8);
const std::vector<Eigen::VectorXd> kGoals = {Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(-0.5, 0.6)};

TEST(SynergyRRTConnect, SolvesAMultiGoalQueryWhereOnlyOneGoalIsReachable)
{
    Walls w;
    const planning::JointSpace space(*w.scene);
    for (bool guided : {false, true}) {
        const auto result = planning::planMotionToGoals(*w.world, space, w.registry, kStart, kGoals, request(3, guided));
        ASSERT_EQ(result.status, PlanStatus::Exact) << result.message;
        EXPECT_EQ(result.goalIndex, 1);
        EXPECT_TRUE(result.path.waypoints.front().isApprox(kStart));
        EXPECT_TRUE(result.path.waypoints.back().isApprox(kGoals[1]));
        EXPECT_GT(result.metrics.iterations, 0u);
        EXPECT_GT(result.metrics.collisionChecks, result.metrics.iterations);
    }
}

TEST(SynergyRRTConnect, NeverReturnsAPathThroughACollision)
{
    Walls w;
    const planning::JointSpace space(*w.scene);
    for (std::uint32_t seed = 1; seed <= 10; ++seed) {
        auto r = request(seed, seed % 2 == 0);
        if (seed % 4 < 2) r.params = {{"alone_when_trapped", "0"}, {"nearest_goal_tree", "0"}};  // SEED_SPECS S4.7 as written
        const auto result = planning::planMotionToGoals(*w.world, space, w.registry, kStart, kGoals, r);
        ASSERT_EQ(result.status, PlanStatus::Exact);
        const auto validation = planning::validatePath(*w.world, result.path, w.scene->motionResolution());
        EXPECT_TRUE(validation.valid) << "seed " << seed << ": " << validation.reason;
    }
}

TEST(SynergyRRTConnect, IsDeterministicForASeed)
{
    Walls w;
    const planning::JointSpace space(*w.scene);
    const auto a = planning::planMotionToGoals(*w.world, space, w.registry, kStart, kGoals, request(7, true));
    const auto b = planning::planMotionToGoals(*w.world, space, w.registry, kStart, kGoals, request(7, true));
    const auto c = planning::planMotionToGoals(*w.world, space, w.registry, kStart, kGoals, request(8, true));
    ASSERT_EQ(a.path.waypoints.size(), b.path.waypoints.size());
    for (size_t i = 0; i < a.path.waypoints.size(); ++i) EXPECT_EQ(a.path.waypoints[i], b.path.waypoints[i]);
    EXPECT_EQ(a.metrics.iterations, b.metrics.iterations);
    EXPECT_EQ(a.metrics.collisionChecks, b.metrics.collisionChecks);
    EXPECT_NE(a.metrics.collisionChecks, c.metrics.collisionChecks);
}

TEST(SynergyRRTConnect, HonoursItsStopTokenWithin10Ms)
{
    Walls w;
    const planning::JointSpace space(*w.scene);
    // only the enclosed goal: the planner never succeeds; the first progress report stops it
    StopSource source;
    std::chrono::steady_clock::time_point requested;
    auto progress = [&](const planning::PlanProgress&) {
        if (source.stopRequested()) return;
        requested = std::chrono::steady_clock::now();
        source.requestStop();
    };
    auto r = request(5, true);
    r.timeLimit = 60.0;
    const auto result = planning::planMotionToGoals(*w.world, space, w.registry, kStart, {kGoals[0], kGoals[0]}, r, source.token(), progress);
    const double late = std::chrono::duration<double>(std::chrono::steady_clock::now() - requested).count();
    EXPECT_EQ(result.status, PlanStatus::Cancelled);
    EXPECT_LT(late, 0.010);
}

TEST(SynergyRRTConnect, IsARegistryPlannerWithDeclaredParameters)
{
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    const auto* info = registry.find("SynergyRRTConnect");
    ASSERT_NE(info, nullptr);
    std::vector<std::string> names;
    for (const auto& p : info->params) names.push_back(p.name);
    EXPECT_EQ(names, (std::vector<std::string>{"range", "steer", "alternations", "synergy_sampling", "nearest_goal_tree", "alone_when_trapped"}));
    EXPECT_THROW(registry.resolve("SynergyRRTConnect", {{"steer", "1.5"}}), InputError);
    Walls w;
    const planning::JointSpace space(*w.scene);
    auto r = request(2, true);
    r.params = {{"steer", "0.8"}, {"range", "0.1"}, {"alternations", "20"}, {"synergy_sampling", "0"}, {"nearest_goal_tree", "0"},
                {"alone_when_trapped", "0"}};
    const auto result = planning::planMotionToGoals(*w.world, space, w.registry, kStart, kGoals, r);
    EXPECT_EQ(result.status, PlanStatus::Exact);
    EXPECT_EQ(result.usedParams.at("steer"), "0.8");
    EXPECT_EQ(result.usedParams.at("nearest_goal_tree"), "0");
    EXPECT_EQ(result.usedParams.at("alone_when_trapped"), "0");
    // the defaults: the nearest goal tree extends, a trapped tree lets the other go on
    const auto defaults = planning::planMotionToGoals(*w.world, space, w.registry, kStart, kGoals, request(2, true));
    EXPECT_EQ(defaults.usedParams.at("nearest_goal_tree"), "1");
    EXPECT_EQ(defaults.usedParams.at("alone_when_trapped"), "1");
}

// JointMetric::Ranges: both RRT-Connects measure nearness and their range over the joints each
// divided by its range; Radians, in the joints' own units
TEST(SynergyRRTConnect, BothRRTConnectsStepByTheirRangeInTheMetric)
{
    // y's range is four times x's: 0.05 of the ranges lets y move 0.4 m in a step, x 0.1 m
    test::TempDir dir;
    std::string urdf = kUrdf;
    const std::string y = R"(<axis xyz="0 1 0"/>
    <limit lower="-1" upper="1")";
    urdf.replace(urdf.find(y), y.size(), R"(<axis xyz="0 1 0"/>
    <limit lower="-1" upper="7")");
    dir.write("point.urdf", urdf);
    const auto scene = scene::loadScene(dir.write("scene.yaml", "scene: long\nmotion_resolution: 0.01\nrobots:\n  - {name: point, urdf: point.urdf}\n"
                                                                  "obstacles:\n  - {name: wall, shape: box, size: [1.2, 0.1, 0.2], pose: {position: [-0.4, 3.0, 0.0]}}\n"));
    const collision::CollisionWorld world(scene);
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    const planning::JointSpace space(*scene);
    const Eigen::Vector2d start(-0.8, -0.8), goal(-0.8, 6.5), ranges(2.0, 8.0);
    for (const char* planner : {"RRTConnect", "SynergyRRTConnect"})
        for (const auto metric : {planning::JointMetric::Radians, planning::JointMetric::Ranges}) {
            planning::PlanRequest r;
            r.planner = planner;
            r.seed = 4;
            r.metric = metric;
            r.params = {{"range", "0.05"}};
            const auto result = planning::planMotionToGoals(world, space, registry, start, {goal}, r);
            ASSERT_EQ(result.status, PlanStatus::Exact) << planner << ": " << result.message;
            double longest = 0.0, longestRad = 0.0;
            for (size_t i = 1; i < result.path.waypoints.size(); ++i) {
                const Eigen::VectorXd d = result.path.waypoints[i] - result.path.waypoints[i - 1];
                longest = std::max(longest, metric == planning::JointMetric::Ranges ? d.cwiseQuotient(ranges).norm() : d.norm());
                longestRad = std::max(longestRad, d.norm());
            }
            EXPECT_LE(longest, 0.05 + 1e-9) << planner << " " << planning::jointMetricName(metric);
            if (metric == planning::JointMetric::Ranges) {
                EXPECT_GT(longestRad, 0.1) << planner << ": the steps are not in the ranges' metric";
            }
            EXPECT_TRUE(planning::validatePath(world, result.path, scene->motionResolution()).valid);
        }
    EXPECT_EQ(planning::jointMetricFromName("ranges", "--metric"), planning::JointMetric::Ranges);
    EXPECT_THROW(planning::jointMetricFromName("normalized", "--metric"), InputError);
}

// The goal at the end of a narrow corridor, as a grasp among obstacles: nearly every step of its
// tree collides. A connection that lets the free tree go on alone when the other is trapped
// (alone_when_trapped, the default) solves it in fewer samples than one that fails there
// (SEED_SPECS S4.7 as written), over the same seeds, every path valid.
TEST(SynergyRRTConnect, ATrappedTreeLetsTheOtherGoOnAlone)
{
    test::TempDir dir;
    dir.write("point.urdf", kUrdf);
    const auto scene = scene::loadScene(dir.write("scene.yaml", R"(scene: corridor
motion_resolution: 0.01
robots:
  - {name: point, urdf: point.urdf}
obstacles:
  - {name: north, shape: box, size: [0.7, 0.05, 0.2], pose: {position: [0.62, 0.085, 0.0]}}
  - {name: south, shape: box, size: [0.7, 0.05, 0.2], pose: {position: [0.62, -0.085, 0.0]}}
  - {name: end, shape: box, size: [0.05, 0.25, 0.2], pose: {position: [0.995, 0.0, 0.0]}}
)"));
    const collision::CollisionWorld world(scene);
    const planning::JointSpace space(*scene);
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    std::uint64_t samples[2] = {0, 0};
    for (int alone = 0; alone < 2; ++alone)
        for (std::uint32_t seed = 1; seed <= 10; ++seed) {
            planning::PlanRequest r = request(seed, false);
            r.params = {{"alone_when_trapped", alone ? "1" : "0"}};
            const auto result = planning::planMotionToGoals(world, space, registry, Eigen::Vector2d(-0.8, 0.8), {Eigen::Vector2d(0.9, 0.0)}, r);
            ASSERT_EQ(result.status, PlanStatus::Exact) << "seed " << seed;
            EXPECT_TRUE(planning::validatePath(world, result.path, scene->motionResolution()).valid) << "seed " << seed;
            samples[alone] += result.metrics.iterations;
        }
    EXPECT_LT(samples[1], samples[0]) << "alone " << samples[1] << ", failing when trapped " << samples[0];
}

// an extension refused by its end before its motion is checked (OMPL's RRTConnect on its goal
// tree) is an attempted motion that failed: validMotions counts it, validSegments does not;
// SynergyRRTConnect checks every extension as a motion
TEST(SynergyRRTConnect, ExtensionsRefusedByTheirEndCountAsFailedMotions)
{
    Walls w;
    const planning::JointSpace space(*w.scene);
    bool refused = false;
    for (const char* planner : {"RRTConnect", "SynergyRRTConnect"})
        for (std::uint32_t seed = 1; seed <= 4; ++seed) {
            planning::PlanRequest r = request(seed, false);
            r.planner = planner;
            r.params = {{"range", "0.05"}};
            // across the wall at x = 0
            const auto result = planning::planMotionToGoals(*w.world, space, w.registry, Eigen::Vector2d(-0.5, -0.5),
                                                            {Eigen::Vector2d(0.5, -0.5)}, r);
            ASSERT_EQ(result.status, PlanStatus::Exact);
            const auto& m = result.metrics;
            const double free = m.validSegments * double(m.motionChecks) / 100.0;
            EXPECT_NEAR(m.validMotions, 100.0 * free / double(m.motionChecks + m.refusedEnds), 1e-9);
            if (std::string(planner) == "SynergyRRTConnect") {
                EXPECT_EQ(m.refusedEnds, 0u);
                EXPECT_DOUBLE_EQ(m.validMotions, m.validSegments);
            } else if (m.refusedEnds > 0) {
                refused = true;
                EXPECT_LT(m.validMotions, m.validSegments);
            }
        }
    EXPECT_TRUE(refused) << "RRTConnect's goal tree never met the wall: the test does not test";
}

}  // namespace
