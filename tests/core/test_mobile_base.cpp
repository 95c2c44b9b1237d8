// The mobile base of seed 000 ("Including base movements"; SEED_SPECS S5): the planar base,
// the virtual walker's grid, marker files, the annular-sector partition and planning in it.

#include "core/base/base_partition.h"
#include "core/base/marker_mapping.h"
#include "core/base/marker_recording.h"
#include "core/base/mobile_robot.h"
#include "core/base/target_layout.h"
#include "core/base/virtual_walker.h"
#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/stop_token.h"
#include "core/experiments/plan_query.h"
#include "core/planning/path_validator.h"
#include "core/planning/planner_registry.h"
#include "core/planning/sector_space.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/sector_partition.h"
#include "core/synergy/subspace.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <cmath>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <thread>
#include <tuple>

using namespace sinergia;

namespace {

const std::string kScene = SINERGIA_SOURCE_DIR "/scenes/mobile_base/scene.yaml";

std::shared_ptr<const scene::Scene> mobileScene()
{
    static const std::shared_ptr<const scene::Scene> scene = scene::loadScene(kScene);
    return scene;
}

/// The mapping's joint table of `count` demonstrations of the grid (from its start).
demos::MappingResult mappedWalks(const base::MobileDualArm& robot, int first, int count, std::uint32_t seed = 1)
{
    const auto grid = base::walkParameterGrid();
    std::vector<base::WalkParameters> some(grid.begin() + first, grid.begin() + first + count);
    base::WalkerOptions options;
    options.seed = seed;
    const base::WalkRecording walks = base::recordWalks(robot, base::TargetLayout{}, some, options);
    Eigen::VectorXd reference = Eigen::VectorXd::Zero(robot.scene().dofCount());
    const auto rest = base::restPosture(robot);
    robot.setArmJoints(reference, 0, rest[0]);
    robot.setArmJoints(reference, 1, rest[1]);
    return base::mapMarkers(robot, walks.markers, reference);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// the robot on its planar base

// Moving the base moves every arm frame rigidly: x, y along the floor, yaw about the vertical.
TEST(MobileRobot, PlanarBaseForwardKinematics)
{
    const auto scene = mobileScene();
    const base::MobileDualArm robot(*scene);
    ASSERT_EQ(scene->dofCount(), 15);
    const model::Ur5Joints joints = {0.3, -1.2, 1.0, -0.5, 1.1, 0.2};
    const base::BasePose origin;
    const base::BasePose moved{-1.5, 0.8, 0.7};
    const Eigen::Isometry3d base = robot.baseFrame(moved);
    EXPECT_NEAR(base.translation().x(), -1.5, 1e-12);
    EXPECT_NEAR(base.translation().y(), 0.8, 1e-12);
    EXPECT_NEAR(base.translation().z(), 0.0, 1e-12);
    EXPECT_NEAR(std::atan2(base.linear()(1, 0), base.linear()(0, 0)), 0.7, 1e-12);
    for (int side = 0; side < 2; ++side) {
        const Eigen::Isometry3d atOrigin = robot.wrist(origin, side, joints);
        const Eigen::Isometry3d atMoved = robot.wrist(moved, side, joints);
        EXPECT_TRUE(atMoved.isApprox(base * atOrigin, 1e-9));
        EXPECT_NEAR(atMoved.translation().z(), atOrigin.translation().z(), 1e-12);
    }
    // the configuration's base part round-trips
    Eigen::VectorXd q = Eigen::VectorXd::Zero(scene->dofCount());
    robot.setBasePose(q, moved);
    robot.setArmJoints(q, 1, joints);
    const base::BasePose back = robot.basePose(q);
    EXPECT_DOUBLE_EQ(back.x, moved.x);
    EXPECT_DOUBLE_EQ(back.y, moved.y);
    EXPECT_DOUBLE_EQ(back.yaw, moved.yaw);
    EXPECT_EQ(robot.armJoints(q, 1), joints);
}

// The base's limits are the URDF's: x in [-3.3, 0.3] m (the floor before the table), y in
// [-3.3, 3.3] m, yaw in [-pi, pi].
TEST(MobileRobot, BaseLimits)
{
    const auto scene = mobileScene();
    const base::MobileDualArm robot(*scene);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(scene->dofCount());
    robot.setBasePose(q, {-2.0, 1.0, 0.5});
    EXPECT_TRUE(scene->withinLimits(q));
    for (const base::BasePose& outside : {base::BasePose{-3.4, 0, 0}, base::BasePose{0.4, 0, 0}, base::BasePose{-1, 3.4, 0},
                                          base::BasePose{-1, 0, 3.2}}) {
        Eigen::VectorXd r = q;
        robot.setBasePose(r, outside);
        EXPECT_FALSE(scene->withinLimits(r)) << outside.x << " " << outside.y << " " << outside.yaw;
    }
    const auto& d = robot.baseDofs();
    EXPECT_NEAR(scene->lowerLimits()[d[0]], -3.3, 1e-12);
    EXPECT_NEAR(scene->upperLimits()[d[0]], 0.3, 1e-12);
    EXPECT_NEAR(scene->upperLimits()[d[2]], M_PI, 1e-9);
}

// The base's body collides with the table: standing at the table's centre is in collision,
// at 2 m from it with the arms at rest is free.
TEST(MobileRobot, BaseCollisionBody)
{
    const auto scene = mobileScene();
    const base::MobileDualArm robot(*scene);
    const collision::CollisionWorld world(scene);
    collision::CollisionContext context(world);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(scene->dofCount());
    const auto rest = base::restPosture(robot);
    robot.setArmJoints(q, 0, rest[0]);
    robot.setArmJoints(q, 1, rest[1]);
    robot.setBasePose(q, {-2.0, 0.0, 0.0});
    EXPECT_FALSE(context.inCollision(q));
    robot.setBasePose(q, {-0.4, 0.0, 0.0});
    EXPECT_TRUE(context.inCollision(q));
}

// The cluttered variant is the same robot and targets with two side tables; the rest posture
// at the stand point is free there.
TEST(MobileRobot, ClutteredSceneLoads)
{
    const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/mobile_base/cluttered.yaml");
    const base::MobileDualArm robot(*scene);
    EXPECT_EQ(scene->dofCount(), 15);
    EXPECT_EQ(scene->obstacles().size(), mobileScene()->obstacles().size() + 2);
    const collision::CollisionWorld world(scene);
    collision::CollisionContext context(world);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(scene->dofCount());
    const auto rest = base::restPosture(robot);
    robot.setArmJoints(q, 0, rest[0]);
    robot.setArmJoints(q, 1, rest[1]);
    robot.setBasePose(q, base::TargetLayout{}.standPose(0.0));
    EXPECT_FALSE(context.inCollision(q));
}

// A scene without the planar base joints is refused with a message naming them.
TEST(MobileRobot, SceneWithoutBaseIsRefused)
{
    const auto dual = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml");
    try {
        const base::MobileDualArm robot(*dual);
        FAIL() << "a fixed torso was taken for a mobile base";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("base_x"), std::string::npos) << e.what();
    }
}

// ---------------------------------------------------------------------------------------------
// the walker

// The grid is the seed's 216 combinations, each once.
TEST(VirtualWalker, ParameterGridCoversThe216Combinations)
{
    const auto grid = base::walkParameterGrid();
    ASSERT_EQ(grid.size(), 216u);
    std::set<std::vector<long>> seen;
    std::set<long> thetas, rhos, phis, psis, heights;
    auto key = [](double v) { return std::lround(v * 1e6); };
    for (const auto& p : grid) {
        seen.insert({key(p.thetaT), key(p.rho), key(p.phi), key(p.psi), key(p.heightLeft), key(p.heightRight)});
        thetas.insert(key(p.thetaT));
        rhos.insert(key(p.rho));
        phis.insert(key(p.phi));
        psis.insert(key(p.psi));
        heights.insert(key(p.heightLeft));
        heights.insert(key(p.heightRight));
    }
    EXPECT_EQ(seen.size(), 216u);
    EXPECT_EQ(thetas, (std::set<long>{key(-M_PI / 4), 0, key(M_PI / 4)}));
    EXPECT_EQ(rhos, (std::set<long>{key(2.0), key(3.0)}));
    EXPECT_EQ(phis, (std::set<long>{key(-M_PI / 6), 0, key(M_PI / 6)}));
    EXPECT_EQ(psis, phis);
    EXPECT_EQ(heights, (std::set<long>{key(1.0), key(1.5)}));
}

// Walking is seeded: the same seed gives the same markers, another seed other ones; each
// demonstration walks from its start to the stand point in front of the table.
TEST(VirtualWalker, SeededAndWalksToTheTable)
{
    const auto scene = mobileScene();
    const base::MobileDualArm robot(*scene);
    const base::TargetLayout layout;
    const auto grid = base::walkParameterGrid();
    const std::vector<base::WalkParameters> two(grid.begin() + 100, grid.begin() + 102);
    base::WalkerOptions options;
    options.seed = 7;
    const base::WalkRecording a = base::recordWalks(robot, layout, two, options);
    const base::WalkRecording b = base::recordWalks(robot, layout, two, options);
    options.seed = 8;
    const base::WalkRecording c = base::recordWalks(robot, layout, two, options);
    ASSERT_EQ(a.markers.samples.size(), b.markers.samples.size());
    ASSERT_FALSE(a.markers.samples.empty());
    EXPECT_EQ(a.markers.samples[10].arms[0].wrist, b.markers.samples[10].arms[0].wrist);
    EXPECT_NE(a.markers.samples[10].arms[0].wrist, c.markers.samples[10].arms[0].wrist);
    ASSERT_EQ(a.demonstrations.size(), 2u);
    for (const auto& d : a.demonstrations) {
        const base::BasePose start = robot.basePose(d.configurations.front());
        const base::BasePose end = robot.basePose(d.configurations.back());
        const base::BasePose stand = layout.standPose(d.parameters.thetaT);
        EXPECT_NEAR(std::hypot(start.x, start.y), d.parameters.rho, 0.05);
        EXPECT_LT(std::hypot(end.x - stand.x, end.y - stand.y), 0.1);
        EXPECT_GT(d.times.back(), 2.0);
        EXPECT_LT(d.times.back(), 12.0);
    }
    // a slice of the grid recorded with its first index is that slice of the whole walk
    const std::vector<base::WalkParameters> four(grid.begin() + 98, grid.begin() + 102);
    options.seed = 7;
    const base::WalkRecording longer = base::recordWalks(robot, layout, four, options);
    options.firstIndex = 2;
    const base::WalkRecording sliced = base::recordWalks(robot, layout, two, options);
    ASSERT_EQ(sliced.demonstrations.size(), 2u);
    for (size_t k = 0; k < 2; ++k)
        EXPECT_EQ(sliced.demonstrations[k].configurations, longer.demonstrations[k + 2].configurations) << k;
}

// A run ends where the base jumps (every marker moved 1 m from one frame on) and where a frame
// cannot be mapped (the wrist markers far out of reach): each split is counted with its reason,
// operator and execution, and the table's run identity counts on.
TEST(MarkerMapping, SplitsWhereTheBaseJumpsAndWhereAFrameIsUnreachable)
{
    const auto scene = mobileScene();
    const base::MobileDualArm robot(*scene);
    const auto grid = base::walkParameterGrid();
    const base::WalkRecording walks = base::recordWalks(robot, base::TargetLayout{}, {grid[80]});
    base::MarkerRecording markers = walks.markers;
    const size_t n = markers.samples.size();
    ASSERT_GT(n, 60u);
    for (size_t k = n / 3; k < n; ++k)
        for (auto& arm : markers.samples[k].arms)
            for (Eigen::Vector3d* p : {&arm.shoulder, &arm.elbow, &arm.wrist}) p->x() += 1.0;
    markers.samples[2 * n / 3].arms[1].wrist += Eigen::Vector3d(0.0, 0.0, 5.0);
    Eigen::VectorXd reference = Eigen::VectorXd::Zero(scene->dofCount());
    const auto rest = base::restPosture(robot);
    robot.setArmJoints(reference, 0, rest[0]);
    robot.setArmJoints(reference, 1, rest[1]);
    const demos::MappingResult m = base::mapMarkers(robot, markers, reference);
    EXPECT_EQ(m.runs, 3);
    EXPECT_EQ(m.splits, 2);
    EXPECT_EQ(m.unreachable, 1);
    EXPECT_EQ(m.mapped, static_cast<long long>(n) - 1);
    ASSERT_EQ(m.splitList.size(), 2u);
    EXPECT_EQ(m.splitList[0].reason, demos::SplitReason::Jump);
    EXPECT_EQ(m.splitList[0].joint, robot.baseJointNames()[0]);
    EXPECT_EQ(m.splitList[0].sampleId, markers.samples[n / 3].id);
    EXPECT_EQ(m.splitList[1].reason, demos::SplitReason::Unreachable);
    EXPECT_EQ(m.splitsBy[size_t(demos::SplitReason::Jump)], 1);
    EXPECT_EQ(m.splitsBy[size_t(demos::SplitReason::Unreachable)], 1);
    for (const auto& split : m.splitList) {
        EXPECT_EQ(split.operatorId, markers.samples.front().operatorId);
        EXPECT_EQ(split.execution, markers.samples.front().execution);
    }
    ASSERT_EQ(m.joints.runs.size(), size_t(m.mapped));
    EXPECT_EQ(m.joints.runs.front().run, 0);
    EXPECT_EQ(m.joints.runs[n / 3].run, 1);
    EXPECT_EQ(m.joints.runs.back().run, 2);
}

// The mapping recovers the walked base within centimetres (demonstrations with theta_t = 0,
// whose frame the mapping keeps) and its arms' elbows, and keeps each demonstration one
// continuous run (no jumps: no joint moves more than the speed rule between samples).
TEST(MarkerMapping, ContinuousRunsAndTheBase)
{
    const auto scene = mobileScene();
    const base::MobileDualArm robot(*scene);
    const auto grid = base::walkParameterGrid();
    const std::vector<base::WalkParameters> some(grid.begin() + 80, grid.begin() + 83);
    ASSERT_EQ(some[0].thetaT, 0.0);
    const base::WalkRecording walks = base::recordWalks(robot, base::TargetLayout{}, some);
    Eigen::VectorXd reference = Eigen::VectorXd::Zero(scene->dofCount());
    const auto rest = base::restPosture(robot);
    robot.setArmJoints(reference, 0, rest[0]);
    robot.setArmJoints(reference, 1, rest[1]);
    const demos::MappingResult m = base::mapMarkers(robot, walks.markers, reference);
    EXPECT_EQ(m.runs, 3);
    EXPECT_EQ(m.splits, 0);
    EXPECT_EQ(m.dropped, 0);
    EXPECT_LT(m.largestStep, demos::kMaxJointSpeed / 50.0 + 1e-9);
    size_t truths = 0;
    for (const auto& d : walks.demonstrations) truths += d.configurations.size();
    ASSERT_EQ(size_t(m.joints.samples.rows()), truths);
    double worstBase = 0.0, worstElbow = 0.0;
    Eigen::Index row = 0;
    for (const auto& d : walks.demonstrations)
        for (const auto& truth : d.configurations) {
            const Eigen::VectorXd mapped = m.joints.samples.row(row++).transpose();
            const base::BasePose a = robot.basePose(mapped), b = robot.basePose(truth);
            worstBase = std::max(worstBase, std::hypot(a.x - b.x, a.y - b.y));
            for (int side = 0; side < 2; ++side)
                worstElbow = std::max(worstElbow, (robot.elbow(a, side, robot.armJoints(mapped, side)) -
                                                   robot.elbow(b, side, robot.armJoints(truth, side))).norm());
        }
    EXPECT_LT(worstBase, 0.03);   // marker noise of 2 mm, the shoulders' swing
    EXPECT_LT(worstElbow, 0.10);  // the elbow marker chose the walker's IK branch
}

// ---------------------------------------------------------------------------------------------
// marker files

TEST(MarkerRecording, CsvRoundTrip)
{
    const auto scene = mobileScene();
    const base::MobileDualArm robot(*scene);
    const auto grid = base::walkParameterGrid();
    const base::WalkRecording walks = base::recordWalks(robot, base::TargetLayout{}, {grid[5]});
    test::TempDir dir;
    const std::string path = dir.path("markers.csv");
    base::writeMarkerCsv(path, walks.markers);
    const base::MarkerRecording back = base::readMarkerCsv(path);
    EXPECT_DOUBLE_EQ(back.rate, walks.markers.rate);
    ASSERT_EQ(back.samples.size(), walks.markers.samples.size());
    const auto& s = back.samples[20];
    const auto& t = walks.markers.samples[20];
    EXPECT_LT((s.arms[1].elbow - t.arms[1].elbow).norm(), 1e-8);
    EXPECT_LT(s.arms[0].palm.angularDistance(t.arms[0].palm), 1e-7);
    EXPECT_NEAR(s.thetaT, t.thetaT, 1e-9);
}

namespace {

/// Writes a two-row marker file, with `edit` applied to the text of the header and rows.
std::string markerFile(const test::TempDir& dir, const std::function<void(std::string& header, std::string& row)>& edit)
{
    std::string header = "sample,time,operator,execution,theta_t";
    std::string row = "0,0,1,1,0";
    for (const char* arm : {"left", "right"}) {
        for (const char* point : {"shoulder", "elbow", "wrist"})
            for (const char* axis : {"x", "y", "z"}) {
                header += std::string(",") + arm + "_" + point + "_" + axis;
                row += ",0.5";
            }
        for (const char* q : {"qw", "qx", "qy", "qz"}) {
            header += std::string(",") + arm + "_palm_" + q;
            row += std::string(q) == "qw" ? ",1" : ",0";
        }
    }
    edit(header, row);
    const std::string path = dir.path("bad.csv");
    std::ofstream(path) << "# rate_hz: 50\n" << header << "\n" << row << "\n" << row << "\n";
    return path;
}

/// The InputError readMarkerCsv throws for `path`.
InputError markerError(const std::string& path)
{
    try {
        base::readMarkerCsv(path);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for " << path;
    return InputError("", 0, "", "");
}

}  // namespace

// A missing marker names the column; a non-finite position names the file, the line and the
// column; a palm quaternion that is not unit names its column too.
TEST(MarkerRecording, BadInputNamesFileLineAndField)
{
    test::TempDir dir;
    {
        const std::string path = markerFile(dir, [](std::string& header, std::string& row) {
            header.replace(header.find(",right_elbow_y"), 14, "");
            row.erase(row.rfind(",0.5"), 4);
        });
        const InputError e = markerError(path);
        EXPECT_EQ(e.file(), path);
        EXPECT_NE(std::string(e.what()).find("right_elbow_y"), std::string::npos) << e.what();
    }
    {
        const std::string path = markerFile(dir, [](std::string& header, std::string& row) {
            (void)header;
            row.replace(row.find(",0.5"), 4, ",nan");
        });
        const InputError e = markerError(path);
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.field(), "left_shoulder_x") << e.what();
    }
    {
        const std::string path = markerFile(dir, [](std::string& header, std::string& row) {
            (void)header;
            row.replace(row.find(",0.5"), 4, ",inf");
        });
        EXPECT_EQ(markerError(path).field(), "left_shoulder_x");
    }
    {
        const std::string path = markerFile(dir, [](std::string& header, std::string& row) {
            (void)header;
            row.replace(row.find(",1,0,0,0"), 8, ",2,0,0,0");
        });
        const InputError e = markerError(path);
        EXPECT_NE(e.field().find("palm"), std::string::npos) << e.what();
    }
}

// Rows of one run further apart than a device's dropout, or beyond a day, are refused naming the
// line and "time" (resampling would invent the rows between); a resampling that would make more
// samples than the reader's limit is refused before it allocates them.
TEST(MarkerRecording, GapsAndSpansAreBounded)
{
    test::TempDir dir;
    const auto withTimes = [&](const std::string& name, const std::string& rate, double t0, double t1) {
        std::string header, row;
        markerFile(dir, [&](std::string& h, std::string& r) { header = h, row = r; });
        const std::string rest = row.substr(row.find(",1,1,0"));
        const std::string path = dir.path(name);
        std::ofstream(path) << "# rate_hz: " << rate << "\n" << header << "\n0," << t0 << rest << "\n1," << t1 << rest << "\n";
        return path;
    };
    EXPECT_NO_THROW(base::readMarkerCsv(withTimes("ok.csv", "49", 0.0, 0.5)));
    for (const auto& [name, t0, t1] : {std::tuple{"gap.csv", 0.0, 5.0}, std::tuple{"late.csv", 0.0, 1e7}, std::tuple{"far.csv", 1e7, 1e7 + 0.02}}) {
        const InputError e = markerError(withTimes(name, "49", t0, t1));
        EXPECT_EQ(e.field(), "time") << name << ": " << e.what();
        EXPECT_GT(e.line(), 2) << name;
    }
    base::MarkerRecording long_;
    long_.rate = 1.0;
    base::MarkerSample a;
    long_.samples = {a, a};
    long_.samples[1].time = 1e6;  // two rows a (valid) run of 1e6 s apart at 1 Hz: 5e7 rows at 50 Hz
    EXPECT_THROW(base::resampleMarkers(long_, 50.0), InputError);
}

// ---------------------------------------------------------------------------------------------
// the annular-sector partition

namespace {

struct Planted {
    Eigen::VectorXd rho, phi;
    Eigen::MatrixXd arms;
    std::vector<std::string> names;
};

/// Samples over the root sector whose 4 joints follow one synergy (joints 0 and 1 together)
/// below `boundary` along `axis` (0: rho, 1: phi) and another (joints 2 and 3 opposed, another
/// mean) above it.
Planted plantedRegions(double boundary, int count, std::uint32_t seed, int axis = 0)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    Planted p;
    p.rho.resize(count);
    p.phi.resize(count);
    p.arms.resize(count, 4);
    p.names = {"j1", "j2", "j3", "j4"};
    for (int i = 0; i < count; ++i) {
        p.rho[i] = std::sqrt(0.4 * 0.4 + unit(rng) * (3.3 * 3.3 - 0.4 * 0.4));
        p.phi[i] = -M_PI / 2 + M_PI * unit(rng);
        const double s = 0.5 * normal(rng);
        Eigen::Vector4d noise(normal(rng), normal(rng), normal(rng), normal(rng));
        if ((axis == 0 ? p.rho[i] : p.phi[i]) < boundary) p.arms.row(i) = (Eigen::Vector4d(s, s, 0.0, 0.0) + 0.01 * noise).transpose();
        else p.arms.row(i) = (Eigen::Vector4d(1.0, 1.0, 0.5 + s, 0.5 - s) + 0.01 * noise).transpose();
    }
    return p;
}

}  // namespace

// Two planted regions of different synergies either side of phi = -0.2 pi (the root's 30% cut):
// the first split is by phi there, f = max(L(Q, Q-), L(Q, Q+)) near 0, and each side keeps its
// one synergy (p = 1).
TEST(SectorPartition, FindsAPlantedBoundaryInPhi)
{
    const double boundary = -M_PI / 2 + 0.3 * M_PI;
    const Planted p = plantedRegions(boundary, 20000, 3, 1);
    const synergy::SectorPartition part = synergy::buildSectorPartition(p.rho, p.phi, p.arms, p.names);
    ASSERT_GT(part.nodes.size(), 1u);
    EXPECT_EQ(part.nodes[0].axis, 1);
    EXPECT_NEAR(part.nodes[0].cut, boundary, 1e-9);
    EXPECT_LT(part.nodes[0].f, 0.5);  // the parent holds both: it is like its larger half
    for (int leaf : part.leaves()) EXPECT_EQ(part.nodes[size_t(leaf)].basis.q, 1) << leaf;
}

// SEED_SPECS S5.5's other reading, f = L(Q-, Q+) between the halves: it finds the same planted
// boundary (two unlike halves: f near 0), and with L_stop a split of alike halves is not made.
TEST(SectorPartition, SiblingLikenessFindsThePlantedBoundaryAndStops)
{
    const double boundary = -M_PI / 2 + 0.3 * M_PI;
    const Planted p = plantedRegions(boundary, 20000, 3, 1);
    synergy::SectorRules rules;
    rules.siblingLikeness = true;
    const synergy::SectorPartition part = synergy::buildSectorPartition(p.rho, p.phi, p.arms, p.names, rules);
    ASSERT_GT(part.nodes.size(), 1u);
    EXPECT_EQ(part.nodes[0].axis, 1);
    EXPECT_NEAR(part.nodes[0].cut, boundary, 1e-9);
    EXPECT_LT(part.nodes[0].f, 1e-3);
    // each side is one synergy throughout: its splits have alike halves, which L_stop = 0.5 keeps whole
    rules.likenessStop = 0.5;
    const synergy::SectorPartition stopped = synergy::buildSectorPartition(p.rho, p.phi, p.arms, p.names, rules);
    EXPECT_EQ(stopped.leaves().size(), 2u);
    EXPECT_NEAR(stopped.nodes[0].cut, boundary, 1e-9);
    test::TempDir dir;
    const std::string path = dir.path("siblings.json");
    synergy::SectorPartition withBase = stopped;
    withBase.baseJoints = {"bx", "by", "byaw"};
    synergy::writeSectorPartitionJson(path, withBase);
    EXPECT_TRUE(synergy::readSectorPartitionJson(path).rules.siblingLikeness);
}

// Two planted regions either side of rho = 1.56 m: no rho cut of the root keeps both halves'
// aspect ratio in [1/3, 3] (the annulus is too wide), so the root splits by phi; below it the
// boundary is found: a split by rho at 1.56 m with f near 0, and no sector straddles it.
TEST(SectorPartition, FindsAPlantedBoundaryInRho)
{
    const double boundary = 0.4 + 0.4 * (3.3 - 0.4);  // the 40% cut of rho
    const Planted p = plantedRegions(boundary, 40000, 3, 0);
    const synergy::SectorPartition part = synergy::buildSectorPartition(p.rho, p.phi, p.arms, p.names);
    EXPECT_EQ(part.nodes[0].axis, 1);
    bool found = false;
    for (const auto& node : part.nodes)
        if (node.axis == 0 && std::abs(node.cut - boundary) < 1e-9) {
            found = true;
            EXPECT_LT(node.f, 0.5);
        }
    EXPECT_TRUE(found);
    for (int leaf : part.leaves()) {
        const synergy::Sector& s = part.nodes[size_t(leaf)];
        EXPECT_TRUE(s.rho1 <= boundary + 1e-9 || s.rho0 >= boundary - 1e-9) << s.rho0 << " " << s.rho1;
        EXPECT_EQ(s.basis.q, 1) << leaf;
    }
}

// No sector breaks the minimum-sample or the aspect-ratio rule, every sample falls in
// exactly one sector (and locate() finds it), and the leaves' samples add up.
TEST(SectorPartition, RulesAndEverySampleInOneSector)
{
    const Planted p = plantedRegions(1.56, 30000, 5);
    synergy::SectorRules rules;
    rules.minSamples = 800;
    const synergy::SectorPartition part = synergy::buildSectorPartition(p.rho, p.phi, p.arms, p.names, rules);
    const std::vector<int> leaves = part.leaves();
    ASSERT_GT(leaves.size(), 1u);
    long long total = 0;
    for (int leaf : leaves) {
        const synergy::Sector& s = part.nodes[size_t(leaf)];
        EXPECT_GE(s.samples, rules.minSamples);
        if (leaf != 0) {
            EXPECT_GE(s.aspectRatio(), rules.aspectMin - 1e-9);
            EXPECT_LE(s.aspectRatio(), rules.aspectMax + 1e-9);
        }
        total += s.samples;
    }
    EXPECT_EQ(total, part.samples);
    EXPECT_EQ(part.samples, 30000);
    std::vector<long long> counted(part.nodes.size(), 0);
    for (Eigen::Index i = 0; i < p.rho.size(); ++i) {
        int holders = 0, holder = -1;
        for (int leaf : leaves) {
            const synergy::Sector& s = part.nodes[size_t(leaf)];
            // half-open: [rho0, rho1) x [phi0, phi1), closed at the root's outer edges
            const bool inRho = p.rho[i] >= s.rho0 && (p.rho[i] < s.rho1 || s.rho1 == rules.rhoMax);
            const bool inPhi = p.phi[i] >= s.phi0 && (p.phi[i] < s.phi1 || s.phi1 == rules.phiMax);
            if (inRho && inPhi) ++holders, holder = leaf;
        }
        ASSERT_EQ(holders, 1) << i;
        EXPECT_EQ(part.locate(p.rho[i], p.phi[i]), holder);
        ++counted[size_t(holder)];
    }
    for (int leaf : leaves) EXPECT_EQ(counted[size_t(leaf)], part.nodes[size_t(leaf)].samples);
    // neighbours share boundary; the planted regions' neighbours are unlike each other
    bool across = false;
    for (const auto& n : part.neighbours()) {
        const bool aNear = part.nodes[size_t(n.a)].rho1 <= 1.56 + 1e-9, bNear = part.nodes[size_t(n.b)].rho1 <= 1.56 + 1e-9;
        if (aNear != bNear) {
            across = true;
            EXPECT_LT(n.likeness, 1e-3);
        }
    }
    EXPECT_TRUE(across);
}

// The same data give the same partition; the JSON file round-trips it.
TEST(SectorPartition, DeterministicAndJsonRoundTrip)
{
    const Planted p = plantedRegions(1.56, 12000, 9);
    const auto a = synergy::buildSectorPartition(p.rho, p.phi, p.arms, p.names);
    const auto b = synergy::buildSectorPartition(p.rho, p.phi, p.arms, p.names);
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    for (size_t i = 0; i < a.nodes.size(); ++i) EXPECT_EQ(a.nodes[i].cut, b.nodes[i].cut);
    test::TempDir dir;
    const std::string path = dir.path("sectors.json");
    synergy::SectorPartition withBase = a;
    withBase.baseJoints = {"bx", "by", "byaw"};
    synergy::writeSectorPartitionJson(path, withBase);
    const synergy::SectorPartition back = synergy::readSectorPartitionJson(path);
    ASSERT_EQ(back.nodes.size(), a.nodes.size());
    EXPECT_EQ(back.leaves(), a.leaves());
    EXPECT_EQ(back.baseJoints, withBase.baseJoints);
    EXPECT_EQ(back.jointNames, a.jointNames);
    for (size_t i = 0; i < a.nodes.size(); ++i) {
        EXPECT_EQ(back.nodes[i].axis, a.nodes[i].axis);
        EXPECT_NEAR(back.nodes[i].cut, a.nodes[i].cut, 1e-12);
        EXPECT_EQ(back.nodes[i].basis.q, a.nodes[i].basis.q);
        EXPECT_LT((back.nodes[i].basis.mean - a.nodes[i].basis.mean).norm(), 1e-12);
    }
    EXPECT_EQ(back.locate(2.0, 0.3), a.locate(2.0, 0.3));
}

// A partition file is a tree: a file whose nodes are not one (a cut outside its node, a split
// into one node twice, children that are not its halves or do not name it, counts that do not
// add up), or whose frame or base joints are nonsense, is refused naming the field.
TEST(SectorPartition, AFileThatIsNotATreeIsRefused)
{
    const Planted p = plantedRegions(1.56, 12000, 9);
    synergy::SectorPartition partition = synergy::buildSectorPartition(p.rho, p.phi, p.arms, p.names);
    partition.baseJoints = {"bx", "by", "byaw"};
    const nlohmann::json good = synergy::sectorPartitionToJson(partition);
    int split = -1;
    for (size_t i = 0; i < partition.nodes.size() && split < 0; ++i)
        if (partition.nodes[i].axis >= 0) split = int(i);
    ASSERT_GE(split, 0);
    const synergy::Sector& s = partition.nodes[size_t(split)];
    const std::string at = "nodes[" + std::to_string(split) + "]";
    test::TempDir dir;
    EXPECT_NO_THROW(synergy::readSectorPartitionJson(dir.write("good.json", good.dump())));
    const std::vector<std::pair<std::function<void(nlohmann::json&)>, std::string>> cases = {
        {[&](nlohmann::json& j) { j["nodes"][size_t(split)]["split"]["cut"] = 1e300; }, at + ".split.cut"},
        {[&](nlohmann::json& j) { j["nodes"][size_t(split)]["split"]["upper"] = s.lower; }, at + ".split"},
        {[&](nlohmann::json& j) { j["nodes"][size_t(s.lower)]["rho"] = {s.rho0, s.rho1 + 0.1}; }, at + ".split"},
        {[&](nlohmann::json& j) { j["nodes"][size_t(s.lower)]["samples"] = -5; }, "nodes[" + std::to_string(s.lower) + "].samples"},
        {[&](nlohmann::json& j) { j["nodes"][size_t(s.lower)]["samples"] = 1e300; }, "nodes[" + std::to_string(s.lower) + "].samples"},
        {[&](nlohmann::json& j) { j["nodes"][size_t(s.lower)]["samples"] = s.samples; }, at + ".samples"},
        {[&](nlohmann::json& j) { j["samples"] = 7; }, "nodes[0].samples"},
        {[&](nlohmann::json& j) { j["frame"]["centre"] = {1e308, 0.0}; }, "frame.centre"},
        {[&](nlohmann::json& j) { j["frame"]["azimuth"] = 1e300; }, "frame.azimuth"},
        {[&](nlohmann::json& j) { j["base_joints"][0] = "j1"; }, "base_joints"},
    };
    for (const auto& [corrupt, field] : cases) {
        nlohmann::json bad = good;
        corrupt(bad);
        try {
            synergy::readSectorPartitionJson(dir.write("bad.json", bad.dump()));
            ADD_FAILURE() << "accepted a file with a bad " << field;
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), field) << e.what();
        }
    }
}

// A base-and-arms basis finds the coupling of the arms to where the base stands: in planted
// data whose first two joints follow the base's distance along the frame's x, each sector's
// basis moves those joints with frame_x and not with frame_y; the bases survive the
// JSON round trip, and a file with them on some leaves only is refused naming the leaf.
TEST(SectorPartition, BaseAndArmBasesCoupleTheArmsToTheBase)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    const int count = 6000;
    Eigen::VectorXd rho(count), phi(count);
    Eigen::MatrixXd arms(count, 4);
    for (int i = 0; i < count; ++i) {
        rho[i] = 0.4 + 2.9 * unit(rng);
        phi[i] = -M_PI / 2 + M_PI * unit(rng);
        const double x = rho[i] * std::cos(phi[i]);
        arms.row(i) << 0.8 * x + 0.01 * normal(rng), -0.8 * x + 0.01 * normal(rng), 0.05 * normal(rng), 0.05 * normal(rng);
    }
    synergy::SectorRules rules;
    rules.minSamples = 1500;
    synergy::SectorPartition p = synergy::buildSectorPartition(rho, phi, arms, {"j1", "j2", "j3", "j4"}, rules);
    EXPECT_FALSE(p.hasBaseAndArmBases());
    synergy::addBaseAndArmBases(p, rho, phi, arms);
    ASSERT_TRUE(p.hasBaseAndArmBases());
    long long total = 0;
    for (int leaf : p.leaves()) {
        const synergy::SynergyBasis& c = p.nodes[size_t(leaf)].coupled;
        ASSERT_EQ(c.dimension(), 6);
        EXPECT_EQ(c.jointNames, (std::vector<std::string>{"frame_x", "frame_y", "j1", "j2", "j3", "j4"}));
        EXPECT_EQ(c.samples, p.nodes[size_t(leaf)].samples);
        total += c.samples;
        // the arms' regression on the base position in the basis's covariance: j1 and j2 move
        // by +-0.8 per metre of frame_x, not with frame_y; j3 and j4 with neither
        const Eigen::MatrixXd sigma = c.covariance();
        const Eigen::MatrixXd beta = sigma.block(2, 0, 4, 2) * sigma.topLeftCorner(2, 2).inverse();
        EXPECT_NEAR(beta(0, 0), 0.8, 0.02) << leaf;
        EXPECT_NEAR(beta(1, 0), -0.8, 0.02) << leaf;
        EXPECT_NEAR(beta(0, 1), 0.0, 0.02) << leaf;
        EXPECT_NEAR(beta(2, 0), 0.0, 0.1) << leaf;
    }
    EXPECT_EQ(total, p.samples);

    test::TempDir dir;
    const std::string path = dir.path("coupled.json");
    synergy::writeSectorPartitionJson(path, p);
    const synergy::SectorPartition back = synergy::readSectorPartitionJson(path);
    ASSERT_TRUE(back.hasBaseAndArmBases());
    for (int leaf : p.leaves())
        EXPECT_LT((back.nodes[size_t(leaf)].coupled.mean - p.nodes[size_t(leaf)].coupled.mean).norm(), 1e-12);
    nlohmann::json json = synergy::sectorPartitionToJson(p);
    const int dropped = p.leaves().back();
    json["nodes"][size_t(dropped)].erase("coupled_basis");
    json["nodes"][size_t(dropped)].erase("coupled_points");
    const std::string partial = dir.write("partial.json", json.dump());
    try {
        synergy::readSectorPartitionJson(partial);
        FAIL() << "a partition with base-and-arms bases on some leaves only was read";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "nodes[" + std::to_string(dropped) + "].coupled_basis") << e.what();
    }
    // their demonstrated points on some leaves only
    nlohmann::json some = synergy::sectorPartitionToJson(p);
    some["nodes"][size_t(dropped)].erase("coupled_points");
    try {
        synergy::readSectorPartitionJson(dir.write("some_points.json", some.dump()));
        FAIL() << "a partition with demonstrated points on some leaves only was read";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "nodes[" + std::to_string(dropped) + "].coupled_points") << e.what();
    }
    EXPECT_THROW(synergy::addBaseAndArmBases(p, rho.head(10), phi, arms), InputError);
}

// With the base's yaw (SectorPca::BaseAndArms) the base-and-arms bases hold it relative to
// facing the table centre, third after the position; an arm coupled to that relative yaw shows
// in their covariance; such a file reads back, and one with the yaw on some leaves only does not.
TEST(SectorPartition, BaseAndArmBasesHoldTheYawRelativeToFacingTheTable)
{
    synergy::PolarFrame frame;
    frame.centreX = 0.3, frame.centreY = -0.2, frame.azimuth = 0.4;
    for (double yaw : {-3.0, -1.0, 0.0, 0.5, 3.1}) {
        double x = 0, y = 0;
        frame.point(2.0, 0.3, x, y);
        EXPECT_NEAR(frame.worldYaw(x, y, frame.relativeYaw(x, y, yaw)), yaw, 1e-12);
    }
    double fx = 0, fy = 0;
    frame.point(1.5, -0.7, fx, fy);
    EXPECT_NEAR(frame.relativeYaw(fx, fy, std::atan2(frame.centreY - fy, frame.centreX - fx)), 0.0, 1e-12);  // facing the centre

    std::mt19937 rng(4);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    const int count = 6000;
    Eigen::VectorXd rho(count), phi(count), yaw(count);
    Eigen::MatrixXd arms(count, 3);
    for (int i = 0; i < count; ++i) {
        rho[i] = 0.4 + 2.9 * unit(rng);
        phi[i] = -M_PI / 2 + M_PI * unit(rng);
        double x = 0, y = 0;
        frame.point(rho[i], phi[i], x, y);
        const double relative = 0.4 * normal(rng);
        yaw[i] = frame.worldYaw(x, y, relative);
        arms.row(i) << 0.5 * relative + 0.01 * normal(rng), 0.05 * normal(rng), 0.05 * normal(rng);
    }
    synergy::SectorRules rules;
    rules.minSamples = 1500;
    synergy::SectorPartition p = synergy::buildSectorPartition(rho, phi, arms, {"j1", "j2", "j3"}, rules, frame);
    synergy::addBaseAndArmBases(p, rho, phi, arms, yaw);
    ASSERT_EQ(p.pca(), synergy::SectorPca::BaseAndArms);
    for (int leaf : p.leaves()) {
        const synergy::SynergyBasis& c = p.nodes[size_t(leaf)].coupled;
        EXPECT_EQ(c.jointNames, (std::vector<std::string>{"frame_x", "frame_y", "frame_yaw", "j1", "j2", "j3"}));
        const Eigen::MatrixXd sigma = c.covariance();
        EXPECT_NEAR(std::sqrt(sigma(2, 2)), 0.4, 0.03) << leaf;  // the relative yaw's spread, not the world yaw's
        EXPECT_NEAR(sigma(3, 2) / sigma(2, 2), 0.5, 0.02) << leaf;  // j1 follows the relative yaw
        EXPECT_NEAR(sigma(4, 2) / sigma(2, 2), 0.0, 0.05) << leaf;
    }
    test::TempDir dir;
    const synergy::SectorPartition back = synergy::readSectorPartitionJson(dir.write("yaw.json", synergy::sectorPartitionToJson(p).dump()));
    EXPECT_EQ(back.pca(), synergy::SectorPca::BaseAndArms);
    // one leaf built without the yaw
    synergy::SectorPartition without = p;
    synergy::addBaseAndArmBases(without, rho, phi, arms);
    EXPECT_EQ(without.pca(), synergy::SectorPca::PositionAndArms);
    nlohmann::json json = synergy::sectorPartitionToJson(p);
    const int mixed = p.leaves().back();
    for (const char* key : {"coupled_basis", "coupled_points"})
        json["nodes"][size_t(mixed)][key] = synergy::sectorPartitionToJson(without)["nodes"][size_t(mixed)][key];
    try {
        synergy::readSectorPartitionJson(dir.write("mixed.json", json.dump()));
        FAIL() << "a partition with the yaw on some leaves only was read";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "nodes[" + std::to_string(mixed) + "].coupled_basis.joint_names") << e.what();
    }
    EXPECT_THROW(synergy::addBaseAndArmBases(p, rho, phi, arms, yaw.head(10)), InputError);
    EXPECT_EQ(synergy::sectorPcaFromName("position+arms", "--pca"), synergy::SectorPca::PositionAndArms);
    EXPECT_THROW(synergy::sectorPcaFromName("base", "--pca"), InputError);
}

// Rules out of range and too few samples are bad input naming the field.
TEST(SectorPartition, BadInput)
{
    const Planted p = plantedRegions(1.56, 300, 1);
    try {
        synergy::buildSectorPartition(p.rho, p.phi, p.arms, p.names);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "samples");
    }
    synergy::SectorRules rules;
    rules.aspectMin = 0.0;
    EXPECT_THROW(rules.check(), InputError);
    rules = {};
    rules.cuts = 0;
    EXPECT_THROW(rules.check(), InputError);
}

// ---------------------------------------------------------------------------------------------
// planning in the sectors' B_p

namespace {

/// The partition of a few mapped walks on the mobile scene (the planner's real input, smaller).
const synergy::SectorPartition& walkPartition()
{
    static const synergy::SectorPartition partition = [] {
        const auto scene = mobileScene();
        const base::MobileDualArm robot(*scene);
        const demos::MappingResult m = mappedWalks(robot, 0, 36);
        const synergy::JointTable& t = m.joints;
        const synergy::PolarFrame frame = base::TargetLayout{}.frame(0.0);
        Eigen::VectorXd rho(t.samples.rows()), phi(t.samples.rows());
        Eigen::MatrixXd arms(t.samples.rows(), 12);
        for (Eigen::Index i = 0; i < t.samples.rows(); ++i) {
            frame.polar(t.samples(i, robot.baseDofs()[0]), t.samples(i, robot.baseDofs()[1]), rho[i], phi[i]);
            for (int j = 0; j < 12; ++j) arms(i, j) = t.samples(i, robot.armDofs()[size_t(j)]);
        }
        synergy::SectorRules rules;
        rules.minSamples = 300;
        synergy::SectorPartition p = synergy::buildSectorPartition(rho, phi, arms, robot.armJointNames(), rules, frame);
        p.baseJoints = robot.baseJointNames();
        return p;
    }();
    return partition;
}

/// A query of the mobile scene: the walk's first and last mapped samples of demonstration 3.
struct MobileQuery {
    Eigen::VectorXd start, goal;
};
MobileQuery walkQuery()
{
    const auto scene = mobileScene();
    const base::MobileDualArm robot(*scene);
    const demos::MappingResult m = mappedWalks(robot, 3, 1, 11);
    return {m.joints.samples.row(0).transpose(), m.joints.samples.row(m.joints.samples.rows() - 1).transpose()};
}

experiments::PlanQuery sectorQuery(const MobileQuery& q, std::uint32_t seed, double timeLimit)
{
    experiments::PlanQuery query;
    query.kind = experiments::PlanQuery::Kind::PointToPoint;
    query.start = q.start;
    query.goal = q.goal;
    query.sectors = &walkPartition();
    query.plan.planner = "RRTConnect";
    query.plan.seed = seed;
    query.plan.timeLimit = timeLimit;
    return query;
}

}  // namespace

// Every state the sector space samples or projects has its arms in the B_p of its base's sector.
TEST(SectorSpace, SamplesAndProjectionsLieInTheirSectorsBp)
{
    const auto scene = mobileScene();
    const planning::SectorSpace space(*scene, walkPartition());
    const base::MobileDualArm robot(*scene);
    std::mt19937 rng(4);
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (int k = 0; k < 200; ++k) {
        Eigen::VectorXd z;
        space.sample(uniform, z);
        ASSERT_EQ(z.size(), scene->dofCount());
        for (int i = 0; i < z.size(); ++i)
            EXPECT_TRUE(z[i] >= scene->lowerLimits()[i] && z[i] <= scene->upperLimits()[i]) << i << " " << z[i];
        // already in B_p (unless the box reached beyond a limit and the sample was clamped)
        const synergy::SubspaceBox box(walkPartition().nodes[size_t(space.sector(z))].basis);
        Eigen::VectorXd arms(12);
        for (int j = 0; j < 12; ++j) arms[j] = z[robot.armDofs()[size_t(j)]];
        const bool clamped = (box.project(arms).point - arms).norm() > 1e-9;
        if (!clamped) {
            EXPECT_LT((space.projected(z) - z).norm(), 1e-9);
        }
        Eigen::VectorXd off = z;
        for (int d : robot.armDofs()) off[d] += uniform(-0.3, 0.3);
        const Eigen::VectorXd on = space.projected(off);
        EXPECT_TRUE(scene->withinLimits(on));
        EXPECT_EQ(space.sector(on), space.sector(off));  // the base is not moved
        for (int d : robot.baseDofs()) EXPECT_EQ(on[d], off[d]);
    }
}

// With base-and-arms bases, samples have base position and arms from their sector's box and
// the arms follow the base: a state's projection keeps its base, is idempotent, and moving
// the base within the sector moves the projected arms.
TEST(SectorSpace, BaseAndArmSamplesAndProjections)
{
    const auto scene = mobileScene();
    const base::MobileDualArm robot(*scene);
    const demos::MappingResult m = mappedWalks(robot, 0, 36);
    const synergy::SectorPartition& arms = walkPartition();
    for (synergy::SectorPca pca : {synergy::SectorPca::BaseAndArms, synergy::SectorPca::PositionAndArms}) {
    SCOPED_TRACE(synergy::sectorPcaName(pca));
    synergy::SectorPartition partition = base::partitionJointTable(robot, base::TargetLayout{}, m.joints, arms.rules, {}, "", pca);
    ASSERT_EQ(partition.pca(), pca);
    const bool withYaw = pca == synergy::SectorPca::BaseAndArms;
    const Eigen::Index first = withYaw ? 3 : 2;
    const planning::SectorSpace space(*scene, partition);
    std::mt19937 rng(8);
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    int inTheirBox = 0, moved = 0, turned = 0;
    double relativeYaw = 0;
    for (int k = 0; k < 200; ++k) {
        Eigen::VectorXd z;
        space.sample(uniform, z);
        ASSERT_TRUE(scene->withinLimits(z));
        const synergy::SubspaceBox box(partition.nodes[size_t(space.sector(z))].coupled);
        const int bx = robot.baseDofs()[0], by = robot.baseDofs()[1], byaw = robot.baseDofs()[2];
        Eigen::VectorXd v(12 + first);
        partition.frame.local(z[bx], z[by], v[0], v[1]);
        if (withYaw) v[2] = partition.frame.relativeYaw(z[bx], z[by], z[byaw]);
        for (int j = 0; j < 12; ++j) v[j + first] = z[robot.armDofs()[size_t(j)]];
        if (box.contains(v, 1e-9)) ++inTheirBox;
        relativeYaw += std::abs(partition.frame.relativeYaw(z[bx], z[by], z[byaw])) / 200;
        const Eigen::VectorXd once = space.projected(z);
        EXPECT_LT((space.projected(once) - once).norm(), 1e-9);
        for (int d : robot.baseDofs()) EXPECT_EQ(once[d], z[d]);
        auto armsChange = [&](const Eigen::VectorXd& other) {
            const Eigen::VectorXd follow = space.projected(other);
            double change = 0;
            for (int d : robot.armDofs()) change = std::max(change, std::abs(follow[d] - once[d]));
            return change > 1e-6;
        };
        // turned by 0.2 rad: with the yaw in the bases the arms follow how the base is turned
        Eigen::VectorXd rotated = once;
        rotated[byaw] += rotated[byaw] > 0 ? -0.2 : 0.2;
        if (armsChange(rotated)) ++turned;
        // the base 5 cm further along x, in the same sector: the arms follow it
        Eigen::VectorXd shifted = once;
        shifted[bx] += 0.05;
        if (space.sector(shifted) != space.sector(once)) continue;
        if (armsChange(shifted)) ++moved;
    }
    EXPECT_GT(inTheirBox, 150);  // the rest: no draw in 16 had its base in the sector and its joints within limits
    EXPECT_GT(moved, 100);
    if (withYaw) {
        EXPECT_GT(turned, 150);
        EXPECT_LT(relativeYaw, 0.8);  // drawn where the demonstrations faced (uniform: pi / 2 on average)
    } else {
        EXPECT_EQ(turned, 0);
        EXPECT_GT(relativeYaw, 1.2);
    }
    // the samples go where the demonstrations were: each sector with its share of their samples
    std::map<int, int> drawn;
    const int draws = 2000;
    for (int k = 0; k < draws; ++k) {
        Eigen::VectorXd z;
        space.sample(uniform, z);
        ++drawn[space.sector(z)];
    }
    for (int leaf : partition.leaves()) {
        const double share = double(partition.nodes[size_t(leaf)].samples) / double(partition.samples);
        EXPECT_NEAR(double(drawn[leaf]) / draws, share, 0.05) << "sector " << leaf;
    }
    }
}

// SectorDraw: the Gaussian draw spreads a sample's coordinates along its box's synergies as the
// demonstrations are spread (about sigma), the uniform one over the whole box (lambda / sqrt(3),
// 1.7 sigma at the 95 % box); both stay in the box. Bad names are refused naming the field.
TEST(SectorSpace, DrawsFromTheSectorsGaussiansOrUniformlyOverTheirBoxes)
{
    const auto scene = mobileScene();
    const base::MobileDualArm robot(*scene);
    const demos::MappingResult m = mappedWalks(robot, 0, 36);
    const synergy::SectorPartition partition = base::partitionJointTable(robot, base::TargetLayout{}, m.joints, walkPartition().rules);
    double rms[2] = {0, 0};
    for (planning::SectorDraw draw : {planning::SectorDraw::Gaussian, planning::SectorDraw::Uniform}) {
        const planning::SectorSpace space(*scene, partition, draw);
        std::mt19937 rng(9);
        auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
        double sum = 0;
        long long count = 0;
        double lambda = 0;
        for (int k = 0; k < 400; ++k) {
            Eigen::VectorXd z;
            space.sample(uniform, z);
            const synergy::SubspaceBox box(partition.nodes[size_t(space.sector(z))].coupled);
            lambda = box.lambda();
            const int bx = robot.baseDofs()[0], by = robot.baseDofs()[1], byaw = robot.baseDofs()[2];
            Eigen::VectorXd v(15);
            partition.frame.local(z[bx], z[by], v[0], v[1]);
            v[2] = partition.frame.relativeYaw(z[bx], z[by], z[byaw]);
            for (int j = 0; j < 12; ++j) v[j + 3] = z[robot.armDofs()[size_t(j)]];
            if (!box.contains(v, 1e-9)) continue;  // a fallback draw (no box point fitted the sector and the limits)
            const Eigen::VectorXd u = box.project(v).z;
            sum += u.squaredNorm();
            count += u.size();
        }
        ASSERT_GT(count, 1000);
        rms[draw == planning::SectorDraw::Uniform ? 1 : 0] = std::sqrt(sum / double(count));
        EXPECT_GT(lambda, 2.0);
    }
    EXPECT_NEAR(rms[0], 1.0, 0.2) << "gaussian";
    EXPECT_GT(rms[1], 1.4) << "uniform";
    EXPECT_EQ(planning::sectorDrawFromName("uniform", "--sector-draw"), planning::SectorDraw::Uniform);
    EXPECT_THROW(planning::sectorDrawFromName("normal", "--sector-draw"), InputError);
}

// SectorDraw::Demonstrations draws where the demonstrations gathered: in planted data whose left
// shoulder lift is at one of two postures (rest +- 0.4 rad, as reaches to two pedestal heights),
// the Gaussian fitted to both puts a quarter of its draws between them, the kernel density over
// the demonstrated points few; a wider kernel more. The points survive the JSON round trip;
// points of the wrong width, outside the box or without a coupled basis are refused naming the
// field, as is a kernel width that is not positive.
TEST(SectorSpace, DrawsFromTheDemonstrationsWhereTheyGather)
{
    const auto scene = mobileScene();
    const base::MobileDualArm robot(*scene);
    const synergy::PolarFrame frame = base::TargetLayout{}.frame(0.0);
    const auto rest = base::restPosture(robot);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    const int count = 4000, lift = 1;  // the left arm's shoulder lift (the arms' order: left, right)
    Eigen::VectorXd rho(count), phi(count), yaw(count);
    Eigen::MatrixXd arms(count, 12);
    for (int i = 0; i < count; ++i) {
        rho[i] = 0.6 + 1.0 * unit(rng);
        phi[i] = -0.5 + 1.0 * unit(rng);
        double x = 0, y = 0;
        frame.point(rho[i], phi[i], x, y);
        yaw[i] = frame.worldYaw(x, y, 0.05 * normal(rng));
        for (int j = 0; j < 6; ++j) {
            arms(i, j) = rest[0][size_t(j)] + 0.02 * normal(rng);
            arms(i, j + 6) = rest[1][size_t(j)] + 0.02 * normal(rng);
        }
        arms(i, lift) += (i % 2 == 0 ? 0.4 : -0.4);
    }
    synergy::SectorRules rules;
    rules.minSamples = 2000;
    synergy::SectorPartition partition = synergy::buildSectorPartition(rho, phi, arms, robot.armJointNames(), rules, frame);
    partition.baseJoints = robot.baseJointNames();
    synergy::addBaseAndArmBases(partition, rho, phi, arms, yaw);
    for (int leaf : partition.leaves()) {
        const synergy::Sector& s = partition.nodes[size_t(leaf)];
        EXPECT_EQ(s.coupledPoints.rows(), std::min<long long>(s.samples, synergy::kCoupledPoints));
        EXPECT_EQ(s.coupledPoints.cols(), s.coupled.q);
        EXPECT_LE(s.coupledPoints.cwiseAbs().maxCoeff(), synergy::SubspaceBox(s.coupled).lambda());
    }
    const int d = robot.armDofs()[size_t(lift)];
    auto between = [&](planning::SectorDraw draw, double width) {
        const planning::SectorSpace space(*scene, partition, draw, width);
        std::mt19937 r(9);
        auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(r); };
        int inBetween = 0;
        for (int k = 0; k < 1000; ++k) {
            Eigen::VectorXd z;
            space.sample(uniform, z);
            if (std::abs(z[d] - rest[0][size_t(lift)]) < 0.15) ++inBetween;
        }
        return inBetween / 1000.0;
    };
    const double gaussian = between(planning::SectorDraw::Gaussian, 1.0);
    const double demonstrations = between(planning::SectorDraw::Demonstrations, 1.0);
    const double wide = between(planning::SectorDraw::Demonstrations, 3.0);
    // seed 9: 0.285, 0.064 and 0.171
    EXPECT_GT(gaussian, 0.2);
    EXPECT_LT(demonstrations, 0.12);
    EXPECT_GT(wide, demonstrations);
    EXPECT_EQ(planning::sectorDrawFromName("demonstrations", "--sector-draw"), planning::SectorDraw::Demonstrations);
    EXPECT_THROW(planning::SectorSpace(*scene, partition, planning::SectorDraw::Demonstrations, 0.0), InputError);
    synergy::SectorPartition narrow = partition;  // points of another width than the basis's p
    narrow.nodes[size_t(narrow.leaves().front())].coupledPoints = Eigen::MatrixXd::Zero(3, 1);
    try {
        const planning::SectorSpace refused(*scene, narrow);
        ADD_FAILURE() << "points of another width were drawn from";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "coupled_points");
    }
    EXPECT_NO_THROW(planning::SectorSpace(*scene, narrow, planning::SectorDraw::Gaussian));  // not drawn from

    test::TempDir dir;
    const std::string path = dir.path("points.json");
    synergy::writeSectorPartitionJson(path, partition);
    const synergy::SectorPartition back = synergy::readSectorPartitionJson(path);
    for (int leaf : partition.leaves())
        EXPECT_LT((back.nodes[size_t(leaf)].coupledPoints - partition.nodes[size_t(leaf)].coupledPoints).cwiseAbs().maxCoeff(), 1e-4);
    const int leaf = partition.leaves().front();
    const std::string field = "nodes[" + std::to_string(leaf) + "].coupled_points";
    auto refused = [&](const std::function<void(nlohmann::json&)>& edit, const std::string& expected) {
        nlohmann::json json = synergy::sectorPartitionToJson(partition);
        edit(json["nodes"][size_t(leaf)]);
        try {
            synergy::readSectorPartitionJson(dir.write("bad.json", json.dump()));
            ADD_FAILURE() << "read: " << expected;
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), expected) << e.what();
        }
    };
    refused([](nlohmann::json& n) { n["coupled_points"][0].push_back(0.0); }, field + "[0]");
    refused([](nlohmann::json& n) { n["coupled_points"][3][0] = 50.0; }, field + "[3]");
    refused([](nlohmann::json& n) { n["coupled_points"] = nlohmann::json::array(); }, field);
    refused([](nlohmann::json& n) { n.erase("coupled_basis"); }, field);
    // without the points (files written before them) the draw is the Gaussian
    EXPECT_EQ(planning::effectiveSectorDraw(planning::SectorDraw::Demonstrations, partition), planning::SectorDraw::Demonstrations);
    EXPECT_EQ(planning::effectiveSectorDraw(planning::SectorDraw::Demonstrations, walkPartition()), planning::SectorDraw::Gaussian);
    EXPECT_EQ(planning::effectiveSectorDraw(planning::SectorDraw::Uniform, partition), planning::SectorDraw::Uniform);
    nlohmann::json old = synergy::sectorPartitionToJson(partition);
    for (auto& node : old["nodes"]) node.erase("coupled_points");
    const synergy::SectorPartition before = synergy::readSectorPartitionJson(dir.write("old.json", old.dump()));
    EXPECT_TRUE(before.hasBaseAndArmBases());
    EXPECT_FALSE(before.hasCoupledPoints());
    EXPECT_EQ(planning::effectiveSectorDraw(planning::SectorDraw::Demonstrations, before), planning::SectorDraw::Gaussian);
}

// The motions between two sectors are counted apart: some in a walk's query (it starts far from
// the table), none in the full joint space.
TEST(SectorPlanning, CountsTheMotionsBetweenSectors)
{
    const auto scene = mobileScene();
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    const MobileQuery q = walkQuery();
    const experiments::PlanOutcome sectors = experiments::runPlanQuery(*scene, registry, sectorQuery(q, 5, 30.0));
    ASSERT_TRUE(sectors.solved());
    const auto motions = sectors.metrics.value("motion_checks", std::uint64_t(0));
    const auto changes = sectors.metrics.value("region_change_motions", std::uint64_t(0));
    EXPECT_GT(changes, 0u);
    EXPECT_LE(changes, motions);
    EXPECT_LE(sectors.metrics.value("region_change_valid_motions", std::uint64_t(0)), changes);
    EXPECT_LE(sectors.metrics.value("region_change_collision_checks", std::uint64_t(0)),
              sectors.metrics.value("collision_checks", std::uint64_t(0)));
    experiments::PlanQuery full = sectorQuery(q, 5, 30.0);
    full.sectors = nullptr;
    const experiments::PlanOutcome joint = experiments::runPlanQuery(*scene, registry, full);
    ASSERT_TRUE(joint.solved());
    EXPECT_GT(joint.metrics.value("motion_checks", std::uint64_t(0)), 0u);
    EXPECT_EQ(joint.metrics.value("region_change_motions", std::uint64_t(1)), 0u);
}

// The proposed planner solves a walk's query with a validated path, and the same seed gives
// the same path.
TEST(SectorPlanning, SolvesDeterministicallyWithValidatedPaths)
{
    const auto scene = mobileScene();
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    const MobileQuery q = walkQuery();
    const experiments::PlanOutcome a = experiments::runPlanQuery(*scene, registry, sectorQuery(q, 5, 30.0));
    ASSERT_TRUE(a.solved()) << planning::planStatusName(a.status) << " " << a.message;
    EXPECT_EQ(a.space, "sector synergy space");
    const experiments::PlanOutcome b = experiments::runPlanQuery(*scene, registry, sectorQuery(q, 5, 30.0));
    ASSERT_TRUE(b.solved());
    ASSERT_EQ(a.path.waypoints.size(), b.path.waypoints.size());
    for (size_t i = 0; i < a.path.waypoints.size(); ++i) EXPECT_EQ(a.path.waypoints[i], b.path.waypoints[i]);
    EXPECT_LT((a.path.waypoints.front() - q.start).norm(), 1e-12);
    EXPECT_LT((a.path.waypoints.back() - q.goal).norm(), 1e-12);
    const collision::CollisionWorld world(scene);
    const planning::PathValidation v = planning::validatePath(world, a.path, scene->motionResolution());
    EXPECT_TRUE(v.valid);
}

// A stop requested from another thread ends the proposed planner's run within 10 ms: the goal
// stands in a closed pen, so the run searches until it is stopped.
TEST(SectorPlanning, StopsWithin10Milliseconds)
{
    test::TempDir dir;
    const std::string yaml = std::string("scene: penned\nmotion_resolution: 0.01\nrobots:\n  - name: mobile\n    urdf: ") +
                             SINERGIA_SOURCE_DIR + "/scenes/robots/mobile_dual_ur5.urdf\n    base: {position: [0, 0, 0], rpy: [0, 0, 0]}\n"
                             "obstacles:\n"
                             "  - {name: n, shape: box, size: [2.0, 0.1, 3.0], pose: {position: [-2.3, -3.25, 1.5]}}\n"
                             "  - {name: s, shape: box, size: [2.0, 0.1, 3.0], pose: {position: [-2.3, -1.35, 1.5]}}\n"
                             "  - {name: e, shape: box, size: [0.1, 2.0, 3.0], pose: {position: [-1.35, -2.3, 1.5]}}\n"
                             "  - {name: w, shape: box, size: [0.1, 2.0, 3.0], pose: {position: [-3.25, -2.3, 1.5]}}\n"
                             "  - {name: lid, shape: box, size: [2.0, 2.0, 0.1], pose: {position: [-2.3, -2.3, 3.0]}}\n";
    const auto scene = scene::loadScene(dir.write("penned.yaml", yaml));
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    const base::MobileDualArm robot(*scene);
    const MobileQuery q = walkQuery();
    experiments::PlanQuery query = sectorQuery(q, 5, 60.0);
    query.goal = q.start;
    robot.setBasePose(query.goal, {-2.3, -2.3, robot.basePose(q.start).yaw});
    StopSource source;
    std::mutex mutex;
    std::condition_variable running;
    bool searching = false;
    query.progress = [&](const planning::PlanProgress&) {
        std::lock_guard<std::mutex> lock(mutex);
        searching = true;
        running.notify_one();
    };
    experiments::PlanOutcome outcome;
    std::thread planner([&] {
        outcome = experiments::runPlanQuery(*scene, registry, query, source.token());
        std::lock_guard<std::mutex> lock(mutex);  // a run that ended first does not leave the test waiting
        searching = true;
        running.notify_one();
    });
    {
        std::unique_lock<std::mutex> lock(mutex);
        running.wait(lock, [&] { return searching; });
    }
    const auto stopped = std::chrono::steady_clock::now();
    source.requestStop();
    planner.join();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - stopped).count();
    EXPECT_EQ(outcome.status, planning::PlanStatus::Cancelled) << planning::planStatusName(outcome.status) << " " << outcome.message;
    EXPECT_LT(ms, 10.0);
}
