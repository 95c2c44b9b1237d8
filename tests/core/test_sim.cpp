// The physics check of an execution: clean for a planned path, flagged when it hits things.

#include "core/collision/collision_world.h"
#include "core/planning/motion_planner.h"
#include "core/planning/planner_registry.h"
#include "core/planning/planning_space.h"
#include "core/scene/scene_loader.h"
#include "core/sim/execution_check.h"
#include "core/trajectory/trajectory.h"

#include <gtest/gtest.h>

namespace sinergia::sim {
namespace {

trajectory::JointLimits limitsOf(const scene::Scene& scene)
{
    trajectory::JointLimits l;
    l.lower = scene.lowerLimits();
    l.upper = scene.upperLimits();
    l.velocity = scene.velocityLimits();
    l.acceleration = Eigen::VectorXd::Constant(scene.dofCount(), 2.0);
    return l;
}

// A planned, validated path executes without unplanned contacts; the straight line from
// start to goal through the box on the table is flagged, with the links and the box named.
TEST(ExecutionCheck, PlannedPathIsCleanStraightLineHitsTheBox)
{
    const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/single_arm/scene.yaml");
    const collision::CollisionWorld world(scene);
    const planning::JointSpace space(*scene);
    planning::PlanRequest request;
    request.seed = 4;
    request.simplify = true;
    const auto plan = planning::planMotion(world, space, planning::PlannerRegistry::withOmplPlanners(),
                                           *scene->namedConfiguration("start"), *scene->namedConfiguration("goal"), request);
    ASSERT_TRUE(plan.solved());
    const ExecutionReport clean = checkExecution(world, trajectory::timeWithTrapezoids(plan.path, limitsOf(*scene), 0.008));
    EXPECT_TRUE(clean.clean());
    EXPECT_GT(clean.peakVelocity, 0.0);
    EXPECT_LE(clean.peakVelocity, scene->velocityLimits().maxCoeff() + 1e-9);

    planning::JointPath straight = plan.path;
    straight.waypoints = {plan.path.waypoints.front(), plan.path.waypoints.back()};
    const ExecutionReport hit = checkExecution(world, trajectory::timeWithTrapezoids(straight, limitsOf(*scene), 0.008));
    ASSERT_FALSE(hit.clean());
    ASSERT_FALSE(hit.contacts.empty());
    bool box = false;
    for (const auto& c : hit.contacts) {
        box = box || c.first == "box" || c.second == "box";
        EXPECT_GT(c.depth, 1e-3);
        EXPECT_GT(c.time, 0.0);
    }
    EXPECT_TRUE(box);

    // the same straight motion as two samples a second apart: replayed over its second, what
    // happens between the samples is seen, and so is its speed between them
    trajectory::Trajectory sparse;
    sparse.jointNames = scene->jointNames();
    sparse.times = {0.0, 10.0};
    sparse.positions = straight.waypoints;
    sparse.velocities = sparse.accelerations = {Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6)};
    const ExecutionReport between = checkExecution(world, sparse);
    EXPECT_FALSE(between.contacts.empty()) << "the motion between two samples goes through the box";
    EXPECT_NEAR(between.simulatedSeconds, 10.0 + ExecutionOptions().settleSeconds, 1e-9);
    EXPECT_GT(between.peakVelocity, 0.0) << "between the samples it moves, whatever their stated velocities";
    EXPECT_TRUE(between.overVelocity.empty()) << "slowly";
    sparse.times = {0.0, 0.01};
    const ExecutionReport fast = checkExecution(world, sparse);
    ASSERT_FALSE(fast.overVelocity.empty()) << "over its limits in 10 ms";
    EXPECT_FALSE(fast.clean());
    // a position outside the limits
    sparse.times = {0.0, 10.0};
    sparse.positions.back()[5] = scene->upperLimits()[5] + 0.1;
    const ExecutionReport outside = checkExecution(world, sparse);
    ASSERT_EQ(outside.outsideLimits.size(), 1u);
    EXPECT_EQ(outside.outsideLimits.front().joint, scene->jointNames()[5]);
    EXPECT_NEAR(outside.outsideLimits.front().value, scene->upperLimits()[5] + 0.1, 1e-9);
    EXPECT_NEAR(outside.outsideLimits.front().limit, scene->upperLimits()[5], 1e-9);
    EXPECT_FALSE(outside.clean());
}

// Pushing a hand down through the table is flagged; resting objects stay where they are.
TEST(ExecutionCheck, HandIntoTheTableIsFlaggedObjectsRest)
{
    const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml");
    const collision::CollisionWorld world(scene);
    const Eigen::VectorXd home = *scene->namedConfiguration("home");
    planning::JointPath still;
    still.jointNames = scene->jointNames();
    still.waypoints = {home, home + Eigen::VectorXd::Constant(12, 1e-3)};
    const ExecutionReport resting = checkExecution(world, trajectory::timeWithTrapezoids(still, limitsOf(*scene), 0.008));
    EXPECT_TRUE(resting.movedObjects.empty()) << resting.movedObjects.front().name;
    EXPECT_TRUE(resting.contacts.empty());

    // the left elbow opened: palm and fingers go into the table (see test_collision)
    Eigen::VectorXd down = home;
    down[2] = -2.0;
    planning::JointPath push = still;
    push.waypoints = {home, down};
    const ExecutionReport report = checkExecution(world, trajectory::timeWithTrapezoids(push, limitsOf(*scene), 0.008));
    bool table = false;
    for (const auto& c : report.contacts) table = table || c.first == "table" || c.second == "table";
    EXPECT_TRUE(table);
    EXPECT_FALSE(report.clean());
}

}  // namespace
}  // namespace sinergia::sim
