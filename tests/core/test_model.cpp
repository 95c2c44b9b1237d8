// Tests of core/model: URDF loading, forward kinematics, the UR5 analytic IK and the
// damped-least-squares IK.

#include "core/common/error.h"
#include "core/model/dls_ik.h"
#include "core/model/kinematics.h"
#include "core/model/robot_model.h"
#include "core/model/ur5_ik.h"
#include "core/model/urdf_loader.h"

#include "tests/support/shared_data.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

namespace sinergia {
namespace {

namespace fs = std::filesystem;
using model::RobotModel;
using model::Ur5Joints;

const std::string kBundledUrdf = std::string(SINERGIA_SOURCE_DIR) + "/scenes/robots/ur5_hand.urdf";
const std::string kSharedData = std::string(SINERGIA_SOURCE_DIR) + "/../shared/data";

const char* const kUr5Joints[6] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                   "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};

using test::TempDir;

double rotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b)
{
    return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

double translationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b)
{
    return (a.translation() - b.translation()).norm();
}

/// Largest joint difference, each difference wrapped into (-pi, pi].
double wrappedDistance(const Ur5Joints& a, const Ur5Joints& b)
{
    double largest = 0.0;
    for (int i = 0; i < 6; ++i) largest = std::max(largest, std::abs(std::remainder(a[i] - b[i], 2.0 * M_PI)));
    return largest;
}

double plainDistance(const Ur5Joints& a, const Ur5Joints& b)
{
    double largest = 0.0;
    for (int i = 0; i < 6; ++i) largest = std::max(largest, std::abs(a[i] - b[i]));
    return largest;
}

/// DOF indices of the six UR5 joints, looked up by name.
std::array<int, 6> ur5Dofs(const RobotModel& robot)
{
    std::array<int, 6> dofs{};
    for (int i = 0; i < 6; ++i) {
        const int joint = robot.jointIndex(kUr5Joints[i]);
        EXPECT_GE(joint, 0) << kUr5Joints[i];
        dofs[i] = joint >= 0 ? robot.joints()[joint].dofIndex : 0;
    }
    return dofs;
}

/// base_link <- tool0 of a robot at configuration q.
Eigen::Isometry3d baseToTool0(const RobotModel& robot, const Eigen::VectorXd& q)
{
    std::vector<Eigen::Isometry3d> poses;
    model::computeLinkPoses(robot, Eigen::Isometry3d::Identity(), q.data(), poses);
    return poses.at(robot.linkIndex("base_link")).inverse() * poses.at(robot.linkIndex("tool0"));
}

/// A configuration away from the UR5's singularities whose pose all 8 IK branches reach:
/// wrist not flat (sin q5), elbow bent (sin q3), wrist centre at least 0.2 m off the
/// shoulder pan axis and at most 0.68 m from the shoulder. (Beyond about 0.7 m the arm
/// reaching back over its shoulder cannot get there, and only 4 or 2 solutions exist; a
/// multi-start numeric IK finds the same counts.)
Ur5Joints genericConfiguration(std::mt19937& rng)
{
    const model::Ur5Dh dh;
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    for (;;) {
        Ur5Joints q;
        for (double& v : q) v = angle(rng);
        if (std::abs(std::sin(q[4])) < 0.2 || std::abs(std::sin(q[2])) < 0.2) continue;
        const Eigen::Isometry3d tool = model::ur5ForwardDh(q);
        const Eigen::Vector3d wrist = tool.translation() - dh.d6 * tool.linear().col(2);
        if (std::hypot(wrist.x(), wrist.y()) < 0.2) continue;
        if ((wrist - Eigen::Vector3d(0.0, 0.0, dh.d1)).norm() > 0.68) continue;
        return q;
    }
}

// FK of the bundled UR5-with-hand from base_link to tool0 is the UR5 DH chain.
TEST(Kinematics, BundledRobotMatchesDhChain)
{
    auto robot = model::loadUrdf(kBundledUrdf);
    ASSERT_EQ(robot->dofCount(), 6);
    ASSERT_GE(robot->linkIndex("base_link"), 0);
    ASSERT_GE(robot->linkIndex("tool0"), 0);
    const auto dofs = ur5Dofs(*robot);

    std::mt19937 rng(42);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    for (int trial = 0; trial < 200; ++trial) {
        Ur5Joints dh;
        Eigen::VectorXd q(6);
        for (int i = 0; i < 6; ++i) q[dofs[i]] = dh[i] = angle(rng);
        const Eigen::Isometry3d urdf = baseToTool0(*robot, q);
        const Eigen::Isometry3d expected = model::ur5ForwardDh(dh);
        ASSERT_LT(translationError(urdf, expected), 1e-9) << "trial " << trial;
        ASSERT_LT(rotationError(urdf, expected), 1e-9) << "trial " << trial;
    }
}

// linkPose and computeLinkPoses agree, and a robot placed at `base` moves rigidly with it.
TEST(Kinematics, LinkPoseFollowsBase)
{
    auto robot = model::loadUrdf(kBundledUrdf);
    const int tool0 = robot->linkIndex("tool0");
    Eigen::VectorXd q(6);
    q << 0.3, -1.2, 0.8, -0.4, 1.1, 2.0;
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() << 0.1, -0.2, 0.6;
    base.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Isometry3d atOrigin = model::linkPose(*robot, Eigen::Isometry3d::Identity(), q, tool0);
    const Eigen::Isometry3d placed = model::linkPose(*robot, base, q, tool0);
    EXPECT_LT(translationError(placed, base * atOrigin), 1e-12);
    EXPECT_LT(rotationError(placed, base * atOrigin), 1e-12);
}

// The analytic IK gives 8 solutions for generic poses; each reproduces the pose and the
// configuration the pose came from is one of them.
TEST(Ur5Ik, EightSolutionsContainingTheOriginal)
{
    std::mt19937 rng(2024);
    for (int trial = 0; trial < 200; ++trial) {
        const Ur5Joints q = genericConfiguration(rng);
        const Eigen::Isometry3d target = model::ur5ForwardDh(q);
        const std::vector<Ur5Joints> solutions = model::ur5InverseKinematics(target);
        ASSERT_EQ(solutions.size(), 8u) << "trial " << trial;
        double closest = 1e9;
        for (const Ur5Joints& s : solutions) {
            const Eigen::Isometry3d reached = model::ur5ForwardDh(s);
            EXPECT_LT(translationError(reached, target), 1e-6) << "trial " << trial;
            EXPECT_LT(rotationError(reached, target), 1e-6) << "trial " << trial;
            for (double v : s) {
                EXPECT_GT(v, -M_PI - 1e-12);
                EXPECT_LE(v, M_PI + 1e-12);
            }
            closest = std::min(closest, wrappedDistance(s, q));
        }
        EXPECT_LT(closest, 1e-6) << "trial " << trial << ": the original configuration is not a solution";
    }
}

// At the wrist singularity (q5 = 0) the IK still returns solutions that reach the pose,
// with q6 = 0 as documented.
TEST(Ur5Ik, WristSingularity)
{
    const Ur5Joints q = {0.5, -1.2, 1.4, -0.8, 0.0, 0.7};
    const Eigen::Isometry3d target = model::ur5ForwardDh(q);
    const std::vector<Ur5Joints> solutions = model::ur5InverseKinematics(target);
    ASSERT_FALSE(solutions.empty());
    for (const Ur5Joints& s : solutions) {
        EXPECT_LT(translationError(model::ur5ForwardDh(s), target), 1e-6);
        EXPECT_LT(rotationError(model::ur5ForwardDh(s), target), 1e-6);
        if (std::abs(std::sin(s[4])) < 1e-9) {
            EXPECT_EQ(s[5], 0.0);
        }
    }
}

// A pose out of reach has no IK solution.
TEST(Ur5Ik, UnreachablePoseHasNoSolution)
{
    Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
    far.translation() << 1.5, 0.3, 0.4;
    EXPECT_TRUE(model::ur5InverseKinematics(far).empty());
}

// The real UR5 description (shared data) loads with 6 dof and its collision meshes resolved.
TEST(RealUr5, LoadsWithMeshes)
{
    SINERGIA_REQUIRE_SHARED(kSharedData);
    const std::string urdf = kSharedData + "/ur5/ur5.urdf";
    auto robot = model::loadUrdf(urdf);
    EXPECT_EQ(robot->dofCount(), 6);
    int meshLinks = 0;
    for (const auto& link : robot->links()) {
        bool hasMesh = false;
        for (const auto& placed : link.collisions) {
            if (placed.shape.kind != geometry::ShapeKind::Mesh) continue;
            hasMesh = true;
            EXPECT_TRUE(fs::is_regular_file(placed.shape.meshPath)) << link.name << ": " << placed.shape.meshPath;
        }
        meshLinks += hasMesh ? 1 : 0;
    }
    // base, shoulder, upper arm, forearm and the three wrists
    EXPECT_EQ(meshLinks, 7);
}

// Ur5Arm on the real UR5 (base_link -> tool0) recovers the configuration a pose came from,
// unwrapped to the reference within the +-2pi limits.
TEST(RealUr5, Ur5ArmSolveReturnsOriginal)
{
    SINERGIA_REQUIRE_SHARED(kSharedData);
    const std::string urdf = kSharedData + "/ur5/ur5.urdf";
    auto robot = model::loadUrdf(urdf);
    model::Ur5Arm arm(*robot, "base_link", "tool0");
    const auto dofs = ur5Dofs(*robot);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(arm.dofIndices()[i], dofs[i]);

    std::mt19937 rng(99);
    for (int trial = 0; trial < 100; ++trial) {
        // generic angles, then some moved beyond +-pi (the limits are +-2pi, the elbow +-pi)
        Ur5Joints q = genericConfiguration(rng);
        for (int i : {0, 3, 5}) {
            if (std::uniform_int_distribution<int>(0, 1)(rng) == 1) q[i] += q[i] > 0 ? -2.0 * M_PI : 2.0 * M_PI;
        }
        Eigen::VectorXd full(robot->dofCount());
        for (int i = 0; i < 6; ++i) full[dofs[i]] = q[i];
        const std::vector<Ur5Joints> solutions = arm.solve(baseToTool0(*robot, full), q);
        ASSERT_FALSE(solutions.empty()) << "trial " << trial;
        double closest = 1e9;
        for (const Ur5Joints& s : solutions) {
            for (int i = 0; i < 6; ++i) {
                const auto& limits = robot->joints()[robot->dofJoint(dofs[i])].limits;
                EXPECT_GE(s[i], limits.lower);
                EXPECT_LE(s[i], limits.upper);
                full[dofs[i]] = s[i];
            }
            // every solution reaches the pose on the real model
            Eigen::VectorXd original(robot->dofCount());
            for (int i = 0; i < 6; ++i) original[dofs[i]] = q[i];
            EXPECT_LT(translationError(baseToTool0(*robot, full), baseToTool0(*robot, original)), 1e-6);
            closest = std::min(closest, plainDistance(s, q));
        }
        EXPECT_LT(closest, 1e-6) << "trial " << trial << ": the original configuration is not among the solutions";
    }
}

// Ur5Arm also works on the bundled robot, and rejects a chain that is not a UR5.
TEST(Ur5ArmTest, BundledRobotAndBadChains)
{
    auto robot = model::loadUrdf(kBundledUrdf);
    model::Ur5Arm arm(*robot, "base_link", "tool0");
    const Ur5Joints q = {0.4, -1.3, 1.1, -0.6, 0.9, -2.2};
    Eigen::VectorXd full(6);
    for (int i = 0; i < 6; ++i) full[arm.dofIndices()[i]] = q[i];
    double closest = 1e9;
    for (const Ur5Joints& s : arm.solve(baseToTool0(*robot, full), q)) closest = std::min(closest, plainDistance(s, q));
    EXPECT_LT(closest, 1e-6);

    EXPECT_THROW(model::Ur5Arm(*robot, "base_link", "no_such_link"), InputError);
    EXPECT_THROW(model::Ur5Arm(*robot, "tool0", "base_link"), InputError);
    EXPECT_THROW(model::Ur5Arm(*robot, "shoulder_link", "tool0"), InputError);  // only 5 joints
}

// DLS IK converges from a nearby start to a reachable target, within the joint limits.
TEST(DlsIk, ConvergesFromNearbyStart)
{
    auto robot = model::loadUrdf(kBundledUrdf);
    const int tcp = robot->linkIndex("tcp");
    ASSERT_GE(tcp, 0);
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() << -0.24, 0.0, 0.61;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(-2.5, 2.5);
    std::uniform_real_distribution<double> offset(-0.2, 0.2);
    for (int trial = 0; trial < 20; ++trial) {
        Eigen::VectorXd goal(6), start(6);
        for (int i = 0; i < 6; ++i) {
            goal[i] = angle(rng);
            start[i] = goal[i] + offset(rng);
        }
        if (std::abs(std::sin(goal[4])) < 0.2 || std::abs(std::sin(goal[2])) < 0.2) continue;
        const Eigen::Isometry3d target = model::linkPose(*robot, base, goal, tcp);
        const model::DlsIkResult result = model::solveDlsIk(*robot, base, tcp, target, start);
        ASSERT_TRUE(result.converged) << "trial " << trial << ": position error " << result.positionError
                                      << ", orientation error " << result.orientationError;
        EXPECT_LE(result.positionError, model::DlsIkOptions{}.positionTolerance);
        EXPECT_LE(result.orientationError, model::DlsIkOptions{}.orientationTolerance);
        const Eigen::Isometry3d reached = model::linkPose(*robot, base, result.q, tcp);
        EXPECT_LT(translationError(reached, target), 1e-4);
        EXPECT_LT(rotationError(reached, target), 1e-3);
        for (int i = 0; i < 6; ++i) {
            const auto& limits = robot->joints()[robot->dofJoint(i)].limits;
            EXPECT_GE(result.q[i], limits.lower);
            EXPECT_LE(result.q[i], limits.upper);
        }
    }
}

// DLS IK never leaves the joint limits, even when the target needs a joint beyond them.
TEST(DlsIk, RespectsJointLimits)
{
    auto loaded = model::loadUrdf(kBundledUrdf);
    // the same robot with the elbow limited to [-0.5, 0.5]
    std::vector<model::Joint> joints = loaded->joints();
    const int elbow = loaded->jointIndex("elbow_joint");
    joints[elbow].limits.lower = -0.5;
    joints[elbow].limits.upper = 0.5;
    const RobotModel robot(loaded->name(), loaded->links(), joints);
    const int tcp = robot.linkIndex("tcp");
    const int elbowDof = robot.joints()[elbow].dofIndex;

    Eigen::VectorXd goal(6);
    goal << 0.3, -1.0, 1.5, -0.5, 1.0, 0.2;  // elbow at 1.5: outside the limits
    const Eigen::Isometry3d target = model::linkPose(robot, Eigen::Isometry3d::Identity(), goal, tcp);
    Eigen::VectorXd start = goal;
    start[elbowDof] = 0.45;
    const model::DlsIkResult result = model::solveDlsIk(robot, Eigen::Isometry3d::Identity(), tcp, target, start);
    for (int i = 0; i < robot.dofCount(); ++i) {
        const auto& limits = robot.joints()[robot.dofJoint(i)].limits;
        EXPECT_GE(result.q[i], limits.lower) << "dof " << i;
        EXPECT_LE(result.q[i], limits.upper) << "dof " << i;
    }
    // an unreachable target: no convergence, still within the limits
    Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
    far.translation() << 3.0, 0.0, 0.0;
    const model::DlsIkResult lost = model::solveDlsIk(robot, Eigen::Isometry3d::Identity(), tcp, far, start);
    EXPECT_FALSE(lost.converged);
    EXPECT_EQ(lost.iterations, model::DlsIkOptions{}.maxIterations);
    for (int i = 0; i < robot.dofCount(); ++i) {
        const auto& limits = robot.joints()[robot.dofJoint(i)].limits;
        EXPECT_GE(lost.q[i], limits.lower) << "dof " << i;
        EXPECT_LE(lost.q[i], limits.upper) << "dof " << i;
    }
}

// A malformed URDF throws InputError naming that file.
TEST(UrdfLoader, MalformedFileNamesTheFile)
{
    TempDir dir;
    const std::string path = dir.write("broken.urdf", "<robot name=\"broken\"><link name=\"a\"><visual>\n");
    try {
        model::loadUrdf(path);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}

// A missing file throws InputError naming the file.
TEST(UrdfLoader, MissingFileNamesTheFile)
{
    TempDir dir;
    const std::string path = dir.path("absent.urdf");
    try {
        model::loadUrdf(path);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
    }
}

// A URDF whose mesh cannot be found throws InputError naming the mesh.
TEST(UrdfLoader, MissingMeshNamesTheMesh)
{
    TempDir dir;
    const std::string path = dir.write("mesh.urdf", R"(<?xml version="1.0"?>
<robot name="meshy">
  <link name="base"/>
  <link name="gripper">
    <collision><geometry><mesh filename="meshes/missing_gripper_part.stl"/></geometry></collision>
  </link>
  <joint name="j" type="revolute"><parent link="base"/><child link="gripper"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
)");
    try {
        model::loadUrdf(path);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_NE(e.message().find("missing_gripper_part.stl"), std::string::npos) << e.what();
    }
}

// A movable joint whose lower limit is not below its upper limit is rejected.
TEST(UrdfLoader, InconsistentLimitsRejected)
{
    TempDir dir;
    const std::string path = dir.write("limits.urdf", R"(<?xml version="1.0"?>
<robot name="limits">
  <link name="base"/><link name="arm"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="1" upper="-1" effort="1" velocity="1"/></joint>
</robot>
)");
    try {
        model::loadUrdf(path);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.field(), "joint j");
    }
}

// wrapIntoLimits picks, among value + k*2pi within the limits, the one closest to the reference.
TEST(WrapIntoLimits, ClosestShiftToReference)
{
    const double twoPi = 2.0 * M_PI;
    double v = 3.0;
    EXPECT_TRUE(model::wrapIntoLimits(v, -twoPi, twoPi, -2.0));
    EXPECT_NEAR(v, 3.0 - twoPi, 1e-12);
    v = 3.0;
    EXPECT_TRUE(model::wrapIntoLimits(v, -twoPi, twoPi, 1.0));
    EXPECT_NEAR(v, 3.0, 1e-12);
    v = 7.0;  // outside: shifted in
    EXPECT_TRUE(model::wrapIntoLimits(v, -M_PI, M_PI, 0.0));
    EXPECT_NEAR(v, 7.0 - twoPi, 1e-12);
    v = -0.5;  // wide limits, reference two turns away
    EXPECT_TRUE(model::wrapIntoLimits(v, -3.0 * twoPi, 3.0 * twoPi, 2.0 * twoPi));
    EXPECT_NEAR(v, -0.5 + 2.0 * twoPi, 1e-12);
    v = 2.0;  // no shift lands in [-0.5, 0.5]: unchanged, false
    EXPECT_FALSE(model::wrapIntoLimits(v, -0.5, 0.5, 0.0));
    EXPECT_EQ(v, 2.0);

    // against brute force over k
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> any(-10.0, 10.0);
    for (int trial = 0; trial < 1000; ++trial) {
        const double value = any(rng), reference = any(rng);
        double lower = any(rng), upper = any(rng);
        if (lower > upper) std::swap(lower, upper);
        bool expectedFound = false;
        double expected = 0.0;
        for (int k = -10; k <= 10; ++k) {
            const double candidate = value + k * twoPi;
            if (candidate < lower || candidate > upper) continue;
            if (!expectedFound || std::abs(candidate - reference) < std::abs(expected - reference)) expected = candidate;
            expectedFound = true;
        }
        double got = value;
        ASSERT_EQ(model::wrapIntoLimits(got, lower, upper, reference), expectedFound)
            << value << " in [" << lower << ", " << upper << "]";
        if (expectedFound) {
            EXPECT_NEAR(got, expected, 1e-9);
            EXPECT_GE(got, lower);
            EXPECT_LE(got, upper);
        }
    }
}

}  // namespace
}  // namespace sinergia
