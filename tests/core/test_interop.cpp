// Kautham's formats: control files (.cntr) and synergy trees.

#include "core/interop/kautham_controls.h"
#include "core/interop/kautham_synergy_tree.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/subspace.h"

#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <fstream>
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
            EXPECT_EQ(m[1].str().rfind("arm/", 0), 0u);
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

// A synergy tree names every DOF, has one leaf control set per partition leaf and nests its
// splits as the k-d tree does.
TEST(KauthamSynergyTree, LeavesAndSplitsFollowThePartition)
{
    synergy::VelocityPartition partition;
    partition.jointNames = {"arm/a", "arm/b"};
    synergy::PartitionCell root, left, right;
    root.axis = 1;
    root.split = 0.25;
    root.left = 1;
    root.right = 2;
    for (synergy::PartitionCell* c : {&left, &right}) {
        c->samples = 10;
        c->mean = Eigen::Vector2d(0.1, -0.2);
        c->vectors = Eigen::Matrix2d::Identity();
        c->sigma = Eigen::Vector2d(0.3, 0.1);
    }
    partition.nodes = {root, left, right};
    const std::string file = test::scratchFile("tree.xml");
    writeKauthamSynergyTree(file, partition, Eigen::Vector2d(0.5, 0.5), Eigen::Matrix2d::Identity(), Eigen::Vector2d(1.0, 0.5));
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    auto count = [&](const std::string& what) {
        size_t n = 0;
        for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
        return n;
    };
    EXPECT_EQ(count("<Leaf samples=\"10\">"), 2u);
    EXPECT_EQ(count("<Node dof=\"arm/b\" split=\"0.25\">"), 1u);
    EXPECT_EQ(count("<ControlSet>"), 3u) << "the positions' and one per leaf";
    EXPECT_LT(text.find("<Position>"), text.find("<Velocity>"));
}

}  // namespace
}  // namespace sinergia::interop
