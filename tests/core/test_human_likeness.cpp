// Velocity synergies, their partition and the human-likeness index (seed 000; DESIGN.md).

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
