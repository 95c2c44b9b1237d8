// Velocity synergies, their partition and the human-likeness index (seed 000; DESIGN.md).

#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/demos/mapping.h"
#include "core/demos/virtual_demonstrator.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/human_likeness.h"
#include "core/synergy/velocity_partition.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace sinergia::synergy {
namespace {

// eta in [0, 1]: along a clear mean ~0, against it ~1; rho is 1 at mu = 0 and -> 0 far
// from the origin; Phi_Sigma is 1 along u1 and -1 along a direction of no variance.
TEST(Misalignment, ReferenceDirections)
{
    Eigen::Vector3d mean(2.0, 0.0, 0.0);
    Eigen::Matrix3d cov = Eigen::Vector3d(0.04, 0.01, 0.0).asDiagonal();
    const Misalignment along = misalignment(mean, cov, Eigen::Vector3d(1, 0, 0));
    const Misalignment against = misalignment(mean, cov, Eigen::Vector3d(-1, 0, 0));
    EXPECT_LT(along.rho, 1e-6);
    EXPECT_NEAR(along.eta, 0.0, 1e-3);
    EXPECT_NEAR(against.eta, 1.0, 1e-3);
    const Misalignment atOrigin = misalignment(Eigen::Vector3d::Zero(), cov, Eigen::Vector3d(0, 1, 0));
    EXPECT_DOUBLE_EQ(atOrigin.rho, 1.0);
    EXPECT_NEAR(misalignment(Eigen::Vector3d::Zero(), cov, Eigen::Vector3d(1, 0, 0)).phiSigma, 1.0, 1e-9);
    EXPECT_NEAR(misalignment(Eigen::Vector3d::Zero(), cov, Eigen::Vector3d(0, 0, 1)).phiSigma, -1.0, 1e-6);
    std::mt19937 rng(3);
    std::normal_distribution<double> normal;
    for (int i = 0; i < 200; ++i) {
        const Eigen::Vector3d m(normal(rng), normal(rng), normal(rng)), v(normal(rng), normal(rng), normal(rng));
        const double eta = misalignment(m, cov, v).eta;
        EXPECT_GE(eta, 0.0);
        EXPECT_LE(eta, 1.0);
        EXPECT_TRUE(std::isfinite(eta));
    }
}

/// The free-movement demonstrations of the bundled scene as velocity samples (small set).
const VelocitySamples& freeSamples()
{
    static const VelocitySamples samples = [] {
        const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml");
        demos::DemonstratorOptions options;
        options.operators = 1;
        options.executions = 2;
        const auto mapped = demos::mapRecording(*scene, demos::recordDemonstrations(*scene, *scene->task("free"), options),
                                                *scene->namedConfiguration("home"));
        return jointVelocities(mapped.joints);
    }();
    return samples;
}

// No cell has fewer than the minimum samples, and every sample lies in exactly one leaf.
TEST(VelocityPartition, CellsKeepTheMinimumAndCoverEverySample)
{
    const VelocitySamples& samples = freeSamples();
    const VelocityPartition partition = buildVelocityPartition(samples, 300);
    EXPECT_GT(partition.leaves().size(), 2u);
    long long total = 0;
    for (int leaf : partition.leaves()) {
        EXPECT_GE(partition.nodes[size_t(leaf)].samples, 300);
        total += partition.nodes[size_t(leaf)].samples;
    }
    EXPECT_EQ(total, samples.positions.rows());
    // every sample's leaf by the tree is a leaf whose box holds it
    std::vector<long long> counted(partition.nodes.size(), 0);
    for (Eigen::Index r = 0; r < samples.positions.rows(); ++r) {
        const Eigen::VectorXd q = samples.positions.row(r).transpose();
        const int leaf = partition.locate(q);
        ASSERT_LT(partition.nodes[size_t(leaf)].axis, 0);
        EXPECT_TRUE((q.array() >= partition.nodes[size_t(leaf)].lower.array()).all());
        EXPECT_TRUE((q.array() <= partition.nodes[size_t(leaf)].upper.array()).all());
        ++counted[size_t(leaf)];
    }
    for (int leaf : partition.leaves()) EXPECT_EQ(counted[size_t(leaf)], partition.nodes[size_t(leaf)].samples);
    EXPECT_THROW(buildVelocityPartition(samples, 1), InputError);
}

// A demonstration is more human-like against its own partition than a random walk of the
// same length; subdividing a path does not change Q_P.
TEST(HumanLikeness, DemonstrationBeatsRandomWalkAndResamplingKeepsIt)
{
    const VelocitySamples& samples = freeSamples();
    const VelocityPartition partition = buildVelocityPartition(samples, 300);
    std::vector<Eigen::VectorXd> demo;
    for (Eigen::Index r = 0; r < 400; r += 4) demo.push_back(samples.positions.row(r).transpose());
    const HumanLikeness ofDemo = humanLikeness(partition, demo, samples.jointNames);
    std::mt19937 rng(5);
    std::normal_distribution<double> normal;
    std::vector<Eigen::VectorXd> walk{demo.front()};
    for (size_t i = 1; i < demo.size(); ++i) {
        Eigen::VectorXd step(samples.jointNames.size());
        for (Eigen::Index k = 0; k < step.size(); ++k) step[k] = normal(rng);
        walk.push_back(walk.back() + step.normalized() * (demo[i] - demo[i - 1]).norm());
    }
    const HumanLikeness ofWalk = humanLikeness(partition, walk, samples.jointNames);
    EXPECT_GT(ofDemo.index, ofWalk.index);
    EXPECT_NEAR(ofWalk.length, ofDemo.length, 1e-9);

    std::vector<Eigen::VectorXd> finer;
    for (size_t i = 0; i + 1 < walk.size(); ++i) {
        finer.push_back(walk[i]);
        finer.push_back(0.7 * walk[i] + 0.3 * walk[i + 1]);
    }
    finer.push_back(walk.back());
    EXPECT_NEAR(humanLikeness(partition, finer, samples.jointNames).index, ofWalk.index, 1e-9);
}

/// A two-run table of constructed smooth motions, both runs' time starting at 0.
JointTable twoRuns()
{
    JointTable table;
    table.jointNames = {"a", "b", "c"};
    table.samples.resize(150, 3);
    for (int i = 0; i < 150; ++i) {
        const bool second = i >= 80;
        const double t = 0.02 * (second ? i - 80 : i);
        table.times.push_back(t);
        table.runs.push_back({0, second ? 1 : 0, 0});
        table.samples.row(i) << (second ? 2.0 : 0.0) + std::sin(t), std::cos(2 * t) * (second ? -1 : 1), 0.3 * t;
    }
    return table;
}

// Velocity synergies of a two-run table equal those of the two runs computed apart: smoothing
// and differences never reach across the boundary (where the positions jump by 2 rad).
TEST(VelocitySynergies, TwoRunTableEqualsItsRunsComputedApart)
{
    const JointTable table = twoRuns();
    const VelocitySamples together = jointVelocities(table);
    const auto runs = tableRuns(table);
    ASSERT_EQ(runs.size(), 2u);
    Eigen::Index row = 0;
    for (const auto& run : runs) {
        const VelocitySamples apart = jointVelocities(tableRows(table, run));
        EXPECT_TRUE(together.velocities.middleRows(row, apart.velocities.rows()).isApprox(apart.velocities, 1e-12));
        EXPECT_TRUE(together.positions.middleRows(row, apart.positions.rows()).isApprox(apart.positions, 1e-12));
        row += apart.velocities.rows();
    }
    EXPECT_EQ(row, together.velocities.rows());
    EXPECT_LT(together.velocities.cwiseAbs().maxCoeff(), 2.5) << "no velocity spike at the boundary";
    // the partition's root synergy is the pooled one of the runs' velocities
    const VelocityPartition partition = buildVelocityPartition(together, 40);
    const Eigen::VectorXd mean = together.velocities.colwise().mean().transpose();
    EXPECT_TRUE(partition.nodes.front().mean.isApprox(mean, 1e-12));

    // the same runs with a time column that runs on across the boundary: the run column still splits them
    JointTable continuous = table;
    for (size_t i = 0; i < continuous.times.size(); ++i) continuous.times[i] = 0.02 * double(i);
    EXPECT_TRUE(jointVelocities(continuous).velocities.isApprox(together.velocities, 1e-12));
    // without it, only the time tells the runs apart: a continuous time joins them, and the jump is a spike
    continuous.runs.clear();
    EXPECT_GT(jointVelocities(continuous).velocities.cwiseAbs().maxCoeff(), 5.0);
}

/// A demonstration of `task` (1 operator, `executions`, `seed`) mapped as the bases are.
JointTable demonstration(const scene::Scene& scene, const std::string& task, int operators, int executions, std::uint32_t seed)
{
    demos::DemonstratorOptions options;
    options.operators = operators;
    options.executions = executions;
    options.seed = seed;
    const collision::CollisionWorld world(scene.forTask(*scene.task(task)));
    demos::MappingOptions mapping;
    mapping.world = &world;
    mapping.dropColliding = true;
    return demos::mapRecording(scene, demos::recordDemonstrations(scene, *scene.task(task), options),
                               *scene.namedConfiguration("home"), mapping)
        .joints;
}

// Against a partition built from free-movement demonstrations: a free-movement demonstration
// of another seed scores at least 0.1 higher Q_P than random walks with its step lengths, and a
// demonstration of each bundled task scores higher than such walks.
TEST(HumanLikeness, DemonstrationsBeatRandomWalksAgainstADemonstratedPartition)
{
    const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml");
    const JointTable free = demonstration(*scene, "free", 2, 5, 1);
    const VelocityPartition partition = buildVelocityPartition(jointVelocities(free), 300);
    auto walks = [&](const JointTable& table) {
        double sum = 0.0;
        for (std::uint32_t seed = 1; seed <= 3; ++seed) sum += tableHumanLikeness(partition, randomWalkLike(table, seed)).index;
        return sum / 3.0;
    };
    const JointTable other = demonstration(*scene, "free", 1, 3, 2);
    const double ofFree = tableHumanLikeness(partition, other).index;
    EXPECT_GT(ofFree, walks(other) + 0.1) << "free movement, seed 2";
    for (const char* task : {"assembly", "pouring", "box"}) {
        const JointTable demo = demonstration(*scene, task, 1, 3, 2);
        EXPECT_GT(tableHumanLikeness(partition, demo).index, walks(demo)) << task;
    }
    // the walk keeps each run's start and step lengths, and never joins two runs
    const JointTable walk = randomWalkLike(other, 1);
    EXPECT_EQ(walk.samples.rows(), other.samples.rows());
    EXPECT_NEAR(tableHumanLikeness(partition, walk).length, tableHumanLikeness(partition, other).length, 1e-9);
    for (const auto& run : tableRuns(other)) EXPECT_TRUE(walk.samples.row(run.begin).isApprox(other.samples.row(run.begin), 0.0));
}

// Bad inputs: one waypoint, zero-length steps, another robot's partition.
TEST(HumanLikeness, BadInputs)
{
    const VelocitySamples& samples = freeSamples();
    const VelocityPartition partition = buildVelocityPartition(samples, 400);
    const Eigen::VectorXd q = samples.positions.row(0).transpose();
    EXPECT_THROW(humanLikeness(partition, {q}, samples.jointNames), InputError);
    EXPECT_THROW(humanLikeness(partition, {q, q}, samples.jointNames), InputError) << "zero length";
    const HumanLikeness withPause = humanLikeness(partition, {q, q, q + Eigen::VectorXd::Constant(q.size(), 0.1)}, samples.jointNames);
    EXPECT_EQ(withPause.zeroLengthSteps, 1);
    EXPECT_TRUE(std::isfinite(withPause.index));
    std::vector<std::string> other = samples.jointNames;
    other[0] = "pepper/shoulder";
    EXPECT_THROW(humanLikeness(partition, {q, 2 * q}, other), InputError);
}

}  // namespace
}  // namespace sinergia::synergy
