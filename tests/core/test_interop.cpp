// Kautham's formats: control files (.cntr) and synergy trees.

#include "core/interop/kautham_controls.h"
#include "core/synergy/kautham_synergy_tree.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/subspace.h"

#include "tests/support/temp_dir.h"

#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <regex>
#include <sstream>

namespace sinergia::interop {
namespace {

// Kautham's mapping of the written controls, q = lo + (K (c - 0.5) + o)(hi - lo), lands exactly
// where the subspace box puts z = 2 lambda (c - 0.5).
TEST(KauthamControls, ControlsSpanTheBox)
{
    const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/single_arm/scene.yaml");
    synergy::SynergyBasis basis;
    basis.jointNames = scene->jointNames();
    basis.mean = (Eigen::VectorXd(6) << 0.1, -1.2, 1.0, -0.5, 1.4, 0.2).finished();
    basis.sigma = (Eigen::VectorXd(6) << 0.5, 0.2, 0.1, 0.05, 0.02, 0.01).finished();
    basis.vectors = Eigen::HouseholderQR<Eigen::MatrixXd>(Eigen::MatrixXd::Random(6, 6)).householderQ();
    basis.q = 2;
    basis.lambda = synergy::boxLambda(0.05, 6);
    interop::writeKauthamControls(test::scratchFile("b.cntr"), basis, *scene);
    std::ifstream in(test::scratchFile("b.cntr"));
    std::string text((std::istreambuf_iterator<char>(in)), {});
    // offset and controls, in file order
    std::vector<double> offset;
    std::vector<std::pair<double, std::vector<double>>> controls;
    std::smatch m;
    const std::regex dof(R"re(<DOF name="([^"]+)" value="([^"]+)"/>)re"), control(R"re(<Control name="PMD\d+" eigValue="([^"]+)">)re");
    bool inOffset = true;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        if (std::regex_search(line, m, control)) {
            inOffset = false;
            controls.push_back({std::stod(m[1]), {}});
        } else if (std::regex_search(line, m, dof)) {
            (inOffset ? offset : controls.back().second).push_back(std::stod(m[2]));
            EXPECT_EQ(m[1].str().rfind("ur5_hand/", 0), 0u) << "Kautham names a robot by its URDF's name";
        }
    }
    ASSERT_EQ(offset.size(), 6u);
    ASSERT_EQ(controls.size(), 2u);
    const synergy::SubspaceBox box(basis);
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.8, 0.3)}) {
        Eigen::VectorXd q(6);
        for (int i = 0; i < 6; ++i) {
            double normalised = offset[size_t(i)];
            for (int j = 0; j < 2; ++j) normalised += controls[size_t(j)].first * controls[size_t(j)].second[size_t(i)] * (c[j] - 0.5);
            q[i] = scene->lowerLimits()[i] + normalised * (scene->upperLimits()[i] - scene->lowerLimits()[i]);
        }
        const Eigen::Vector2d z = 2.0 * basis.lambda * (c.array() - 0.5).matrix();
        EXPECT_LT((q - box.lift(z)).cwiseAbs().maxCoeff(), 1e-9);
    }
}

// A partition written as Kautham's synergy tree reads back as the same partition: the same
// leaf for every configuration, the same velocity synergies.
TEST(KauthamSynergyTree, RoundTripsAPartition)
{
    synergy::VelocityPartition partition;
    partition.jointNames = {"arm/a", "arm/b"};
    synergy::PartitionCell root, left, right, rightLeft, rightRight;
    root.lower = Eigen::Vector2d(-1.0, -2.0);
    root.upper = Eigen::Vector2d(1.0, 2.0);
    root.axis = 1;
    root.split = 0.25;
    root.left = 1;
    root.right = 2;
    right.axis = 0;
    right.split = -0.5;
    right.left = 3;
    right.right = 4;
    int k = 0;
    for (synergy::PartitionCell* c : {&left, &rightLeft, &rightRight}) {
        c->samples = 10;
        c->mean = Eigen::Vector2d(0.1 * ++k, -0.2);
        const Eigen::Matrix2d r = Eigen::Rotation2Dd(0.3 * k).toRotationMatrix();
        c->covariance = r * Eigen::Vector2d(0.09, 0.01 * k).asDiagonal() * r.transpose();
    }
    partition.nodes = {root, left, right, rightLeft, rightRight};
    const std::string file = test::scratchFile("tree.xml");
    synergy::writeKauthamSynergyTree(file, partition);
    const synergy::VelocityPartition read = synergy::readVelocityPartition(file);
    EXPECT_EQ(read.jointNames, partition.jointNames);
    EXPECT_EQ(read.leaves().size(), 3u);
    std::mt19937 rng(5);
    for (int i = 0; i < 200; ++i) {
        const Eigen::Vector2d q(std::uniform_real_distribution<double>(-1, 1)(rng), std::uniform_real_distribution<double>(-2, 2)(rng));
        const auto& a = partition.nodes[size_t(partition.locate(q))];
        const auto& b = read.nodes[size_t(read.locate(q))];
        EXPECT_TRUE(a.mean.isApprox(b.mean, 1e-9)) << q.transpose();
        EXPECT_TRUE(a.covariance.isApprox(b.covariance, 1e-9)) << q.transpose();
    }
}

// Kautham's own synergy tree (the artificial vector field demo): splits in control values of its
// position synergy, leaves in velocities normalised by its limits.
TEST(KauthamSynergyTree, ReadsKauthamsDemoTree)
{
    const std::string file = test::sharedData("kautham/demos/OMPL_geo_demos/Synergies/controls/artificialSynergyTree.xml");
    SINERGIA_REQUIRE_SHARED(file);
    const synergy::VelocityPartition p = synergy::readVelocityPartition(file);
    EXPECT_EQ(p.jointNames, (std::vector<std::string>{"dof0", "dof1"}));
    ASSERT_EQ(p.leaves().size(), 4u);
    // Root axis 0 at control 0.4: c = (x + 1) / 4 + 0.25, so x < -0.4 is synergy 0: offset (0, -1)
    EXPECT_NEAR(p.nodes[0].split, -0.4, 1e-12);
    const auto& s0 = p.nodes[size_t(p.locate(Eigen::Vector2d(-0.9, 0.0)))];
    EXPECT_TRUE(s0.mean.isApprox(Eigen::Vector2d(0.0, -1.0), 1e-12)) << s0.mean.transpose();
    EXPECT_NEAR(s0.sigma[0], 0.1, 1e-12);
    // x beyond 0.6 (control 0.6) is synergy 3
    const auto& s3 = p.nodes[size_t(p.locate(Eigen::Vector2d(0.9, 0.0)))];
    EXPECT_TRUE(s3.mean.isApprox(Eigen::Vector2d(0.0, 1.0), 1e-12)) << s3.mean.transpose();
}

}  // namespace
}  // namespace sinergia::interop
