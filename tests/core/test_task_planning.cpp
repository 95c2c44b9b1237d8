// Planning in synergy subspaces: the space, task queries near B_q, parallel instances.

#include "core/collision/collision_context.h"
#include "core/common/error.h"
#include "core/demos/mapping.h"
#include "core/demos/virtual_demonstrator.h"
#include "core/planning/planner_instance.h"
#include "core/planning/planner_registry.h"
#include "core/planning/synergy_space.h"
#include "core/planning/task_planner.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/synergy_basis.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sinergia::planning {
namespace {

const std::string kScene = SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml";

struct Fixture {
    std::shared_ptr<const scene::Scene> scene = scene::loadScene(kScene);
    PlannerRegistry registry = PlannerRegistry::withOmplPlanners();

    /// The Box task's basis from a small virtual demonstration, mapped collision-aware.
    synergy::SynergyBasis taskBasis(const std::string& name) const
    {
        const auto& task = *scene->task(name);
        demos::DemonstratorOptions options;
        options.operators = 2;
        options.executions = 4;
        collision::CollisionWorld world(scene->forTask(task));
        demos::MappingOptions mapping;
        mapping.world = &world;
        const auto mapped = demos::mapRecording(*scene, demos::recordDemonstrations(*scene, task, options),
                                                *scene->namedConfiguration("home"), mapping);
        return synergy::computeSynergyBasis(mapped.joints);
    }
};

const Fixture& fixture()
{
    static const Fixture f;
    return f;
}

// The subspace lifts z to mu + sum z_j sigma_j u_j, within [-lambda, lambda]^q.
TEST(SynergySpace, LiftAndBounds)
{
    const auto& f = fixture();
    const synergy::SynergyBasis basis = f.taskBasis("box");
    const SynergySpace space(*f.scene, basis);
    ASSERT_EQ(space.dimension(), basis.q);
    EXPECT_TRUE(space.upperBounds().isApprox(Eigen::VectorXd::Constant(basis.q, basis.lambda)));
    EXPECT_TRUE(space.lowerBounds().isApprox(Eigen::VectorXd::Constant(basis.q, -basis.lambda)));
    Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(basis.q, -1.0, 1.5);
    Eigen::VectorXd q;
    space.lift(z, q);
    Eigen::VectorXd expected = basis.mean;
    for (int j = 0; j < basis.q; ++j) expected += z[j] * basis.sigma[j] * basis.vectors.col(j);
    EXPECT_TRUE(q.isApprox(expected, 1e-12));
    synergy::SynergyBasis other = basis;
    other.jointNames[0] = "not/a_joint";
    EXPECT_THROW(SynergySpace(*f.scene, other), InputError);
}

// A query whose projection onto B_q collides is rejected: a basis centred on a colliding
// configuration, with tiny spread, puts every projection in collision.
TEST(TaskQueries, ProjectionInCollisionIsRejected)
{
    const auto& f = fixture();
    synergy::SynergyBasis basis = f.taskBasis("box");
    basis.mean = Eigen::VectorXd::Zero(12);  // both arms into the torso
    basis.sigma *= 1e-6;
    const SynergySpace space(*f.scene, basis);
    collision::CollisionWorld world(f.scene->forTask(*f.scene->task("box")));
    TaskQueryOptions options;
    options.sampled = 10;
    const TaskQuerySet set = sampleTaskQueries(world, *f.scene->task("box"), &space.box(), options);
    EXPECT_GT(set.valid, 0);
    EXPECT_EQ(set.kept, 0);
    EXPECT_EQ(set.projectionInCollision, set.valid);
    EXPECT_TRUE(set.queries.empty());
}

// Task queries are seeded, collision-free, and the kept ones are sorted nearest B_q first.
TEST(TaskQueries, SeededValidAndSorted)
{
    const auto& f = fixture();
    const synergy::SynergyBasis basis = f.taskBasis("box");
    const SynergySpace space(*f.scene, basis);
    collision::CollisionWorld world(f.scene->forTask(*f.scene->task("box")));
    collision::CollisionContext context(world);
    TaskQueryOptions options;
    options.sampled = 30;
    options.selected = 5;
    const TaskQuerySet a = sampleTaskQueries(world, *f.scene->task("box"), &space.box(), options);
    const TaskQuerySet b = sampleTaskQueries(world, *f.scene->task("box"), &space.box(), options);
    ASSERT_FALSE(a.queries.empty());
    ASSERT_EQ(a.queries.size(), b.queries.size());
    for (size_t i = 0; i < a.queries.size(); ++i) {
        EXPECT_EQ(a.queries[i].start, b.queries[i].start);
        EXPECT_FALSE(context.inCollision(a.queries[i].start));
        EXPECT_FALSE(context.inCollision(a.queries[i].goalProjected));
        EXPECT_TRUE(space.box().contains(a.queries[i].startProjected, 1e-9));
        if (i > 0) {
            EXPECT_LE(a.queries[i - 1].distance, a.queries[i].distance);
        }
    }
    EXPECT_LE(int(a.queries.size()), options.selected);
    EXPECT_THROW(sampleTaskQueries(world, *f.scene->task("free"), nullptr, options), InputError);
}

// One thread: the same seed gives the same path, and the path is valid end to end.
TEST(TaskPlanner, OneThreadIsReproducibleAndValid)
{
    const auto& f = fixture();
    collision::CollisionWorld world(f.scene->forTask(*f.scene->task("box")));
    const JointSpace space(*f.scene);
    TaskQueryOptions options;
    options.sampled = 8;
    options.selected = 4;
    const TaskQuerySet queries = sampleTaskQueries(world, *f.scene->task("box"), nullptr, options);
    ASSERT_GE(queries.queries.size(), 2u);
    TaskPlanRequest request;
    request.threads = 1;
    request.slice = 16;
    request.plan.seed = 3;
    request.plan.timeLimit = 20.0;
    const TaskPlanResult a = planTask(world, space, f.registry, queries, request);
    const TaskPlanResult b = planTask(world, space, f.registry, queries, request);
    ASSERT_EQ(a.result.status, PlanStatus::Exact);
    EXPECT_EQ(a.winner, b.winner);
    EXPECT_EQ(a.result.path.waypoints, b.result.path.waypoints);
    EXPECT_TRUE(a.validation.valid) << a.validation.reason;
    EXPECT_EQ(a.result.path.waypoints.front(), queries.queries[size_t(a.winner)].start);
    EXPECT_EQ(a.result.path.waypoints.back(), queries.queries[size_t(a.winner)].goal);
    request.plan.seed = 4;
    const TaskPlanResult c = planTask(world, space, f.registry, queries, request);
    EXPECT_NE(a.result.path.waypoints, c.result.path.waypoints) << "another seed, another path";
}

// A subspace run counts the winner's connecting segments c_s -> c'_s and c'_g -> c_g as part of
// its work: as many checks as their states at the motion resolution, in the collision checks
// and the time; a full-space run has none.
TEST(TaskPlanner, ConnectingSegmentsAreCounted)
{
    const auto& f = fixture();
    const synergy::SynergyBasis basis = f.taskBasis("box");
    const SynergySpace space(*f.scene, basis);
    collision::CollisionWorld world(f.scene->forTask(*f.scene->task("box")));
    TaskQueryOptions options;
    options.sampled = 20;
    options.selected = 3;
    const TaskQuerySet queries = sampleTaskQueries(world, *f.scene->task("box"), &space.box(), options);
    ASSERT_FALSE(queries.queries.empty());
    TaskPlanRequest request;
    request.threads = 1;
    request.plan.timeLimit = 20.0;
    const TaskPlanResult result = planTask(world, space, f.registry, queries, request);
    ASSERT_EQ(result.result.status, PlanStatus::Exact);
    const TaskQuery& query = queries.queries[size_t(result.winner)];
    const double resolution = f.scene->motionResolution();
    auto states = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
        const double largest = (b - a).cwiseAbs().maxCoeff();
        return largest <= 1e-12 ? 0ull : static_cast<unsigned long long>(std::ceil(largest / resolution - 1e-9));
    };
    const unsigned long long expected = states(query.start, query.startProjected) + states(query.goalProjected, query.goal);
    ASSERT_GT(expected, 0u) << "the box task's queries lie off B_q";
    EXPECT_EQ(result.connectChecks, expected);
    EXPECT_GE(result.result.metrics.collisionChecks, result.connectChecks);
    EXPECT_GE(result.totalCollisionChecks, result.result.metrics.collisionChecks);
    EXPECT_GT(result.connectSeconds, 0.0);
    EXPECT_DOUBLE_EQ(result.result.metrics.timeSeconds, result.planningSeconds + result.connectSeconds);
    EXPECT_GE(result.cpuSeconds, result.planningCpuSeconds);
    EXPECT_TRUE(result.validation.valid) << result.validation.reason;

    const JointSpace joints(*f.scene);
    const TaskPlanResult full = planTask(world, joints, f.registry, sampleTaskQueries(world, *f.scene->task("box"), nullptr, options), request);
    ASSERT_EQ(full.result.status, PlanStatus::Exact);
    EXPECT_EQ(full.connectChecks, 0u);
    EXPECT_DOUBLE_EQ(full.result.metrics.timeSeconds, full.planningSeconds);
}

// Several threads: the winning solution stops the others; planTask returns with every worker
// joined, long before the time limit.
TEST(TaskPlanner, FirstSolutionStopsTheOthers)
{
    const auto& f = fixture();
    collision::CollisionWorld world(f.scene->forTask(*f.scene->task("box")));
    const JointSpace space(*f.scene);
    TaskQueryOptions options;
    options.sampled = 6;
    options.selected = 6;
    const TaskQuerySet queries = sampleTaskQueries(world, *f.scene->task("box"), nullptr, options);
    ASSERT_GE(queries.queries.size(), 2u);
    TaskPlanRequest request;
    request.threads = 2;
    request.plan.timeLimit = 60.0;
    const TaskPlanResult result = planTask(world, space, f.registry, queries, request);
    ASSERT_EQ(result.result.status, PlanStatus::Exact);
    EXPECT_GE(result.winner, 0);
    EXPECT_EQ(result.threads, 2);
    // the first solution stopped the others: the run did not go on to its time limit
    EXPECT_LT(result.planningSeconds, request.plan.timeLimit);
    EXPECT_EQ(result.pmds, 0);
    EXPECT_EQ(result.pathInSubspace, 0.0);
    EXPECT_TRUE(result.validation.valid);
}

// The instances race on a clock of samples: the same seed gives the same winner, path and
// counts on one, two and three threads, for planners that solve after many samples and for
// KPIECE1, which here solves some queries before drawing any (box, seed 10); the winner solved
// in the fewest samples.
TEST(TaskPlanner, AnyNumberOfThreadsGivesTheSameResult)
{
    const auto& f = fixture();
    collision::CollisionWorld world(f.scene->forTask(*f.scene->task("box")));
    const JointSpace space(*f.scene);
    TaskQueryOptions options;
    options.sampled = 100;
    options.selected = 10;
    for (const auto& [planner, seed] : std::vector<std::pair<std::string, std::uint32_t>>{
             {"RRTConnect", 1}, {"RRTConnect", 4}, {"RRT", 2}, {"KPIECE1", 10}, {"BiTRRT", 3}}) {
        options.seed = seed;
        const TaskQuerySet queries = sampleTaskQueries(world, *f.scene->task("box"), nullptr, options);
        ASSERT_GE(queries.queries.size(), 3u);
        TaskPlanRequest request;
        request.plan.planner = planner;
        request.plan.seed = seed;
        request.plan.timeLimit = 60.0;
        request.threads = 1;
        const TaskPlanResult one = planTask(world, space, f.registry, queries, request);
        ASSERT_EQ(one.result.status, PlanStatus::Exact) << planner;
        for (int threads : {2, 3}) {
            request.threads = threads;
            const TaskPlanResult more = planTask(world, space, f.registry, queries, request);
            SCOPED_TRACE(planner + " seed " + std::to_string(seed) + ", " + std::to_string(threads) + " threads");
            ASSERT_EQ(more.result.status, PlanStatus::Exact);
            EXPECT_EQ(more.winner, one.winner);
            EXPECT_EQ(more.result.path.waypoints, one.result.path.waypoints);
            EXPECT_EQ(more.result.metrics.iterations, one.result.metrics.iterations);
            EXPECT_EQ(more.result.metrics.collisionChecks, one.result.metrics.collisionChecks);
            EXPECT_EQ(more.totalIterations, one.totalIterations);
            EXPECT_EQ(more.totalCollisionChecks, one.totalCollisionChecks);
        }
        // no instance solves its query in fewer samples than the winner did (each alone, as far)
        for (int i = 0; i < int(queries.queries.size()); ++i) {
            PlanRequest alone = request.plan;
            alone.seed = taskInstanceSeed(request.plan.seed, i);
            PlannerInstance instance(world, space, f.registry.resolve(planner, {}), queries.queries[size_t(i)].zStart,
                                     queries.queries[size_t(i)].zGoal, alone);
            const std::uint64_t cap = one.result.metrics.iterations;
            const PlanStatus status = instance.run([&] { return instance.iterations() > cap; });
            if (status != PlanStatus::Exact) continue;
            EXPECT_TRUE(instance.iterations() > cap || (instance.iterations() == cap && i >= one.winner))
                << planner << ": query " << i << " solves in " << instance.iterations() << " samples, the winner "
                << one.winner << " in " << cap;
        }
    }
}

// Cancelling the run returns with status cancelled.
TEST(TaskPlanner, CancelReturnsCancelled)
{
    const auto& f = fixture();
    collision::CollisionWorld world(f.scene->forTask(*f.scene->task("pouring")));
    const JointSpace space(*f.scene);
    TaskQuerySet queries;
    TaskQuery query;
    query.start = query.startProjected = query.zStart = *f.scene->namedConfiguration("pouring_start");
    query.goal = query.goalProjected = query.zGoal = *f.scene->namedConfiguration("pouring_goal");
    queries.queries = {query};
    StopSource cancel;
    cancel.requestStop();
    TaskPlanRequest request;
    request.threads = 1;
    const TaskPlanResult result = planTask(world, space, f.registry, queries, request, cancel.token());
    EXPECT_EQ(result.result.status, PlanStatus::Cancelled);
    EXPECT_TRUE(result.result.path.empty());
}

}  // namespace
}  // namespace sinergia::planning
