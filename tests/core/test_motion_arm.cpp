// The 5-DOF arm of seed 002 (Table 4 with the Pepper URDF's lengths): FK against the URDF.

#include "core/model/kinematics.h"
#include "core/model/urdf_loader.h"
#include "core/motion/arm_model.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

namespace sinergia::motion {
namespace {

const std::string kPepperUrdf = std::string(SINERGIA_SOURCE_DIR) + "/../shared/data/pepper/pepper.urdf";

/// Skips outside CI when the shared data are absent; under CI (CI set) their absence fails.
bool sharedDataMissing()
{
    if (std::filesystem::exists(kPepperUrdf)) return false;
    if (std::getenv("CI")) ADD_FAILURE() << "CI is set but " << kPepperUrdf << " is missing";
    return true;
}

/// The Pepper URDF without its visual and collision blocks (their meshes are not redistributed).
std::shared_ptr<const model::RobotModel> loadPepperKinematics(const test::TempDir& dir)
{
    std::ifstream in(kPepperUrdf);
    std::stringstream text;
    text << in.rdbuf();
    std::string urdf = std::regex_replace(text.str(), std::regex("<visual>[\\s\\S]*?</visual>"), "");
    urdf = std::regex_replace(urdf, std::regex("<collision>[\\s\\S]*?</collision>"), "");
    return model::loadUrdf(dir.write("pepper_kinematics.urdf", urdf));
}

/// torso <- r_gripper of the URDF for the arm joints q (every other joint at zero).
Eigen::Isometry3d urdfHand(const model::RobotModel& robot, const ArmVector& q)
{
    Eigen::VectorXd full = Eigen::VectorXd::Zero(robot.dofCount());
    const ArmModel arm = pepperRightArm();
    for (int i = 0; i < kArmDof; ++i) {
        const int joint = robot.jointIndex(arm.joints()[size_t(i)].name);
        full[robot.joints()[size_t(joint)].dofIndex] = q[i];
    }
    const Eigen::Isometry3d torso = model::linkPose(robot, Eigen::Isometry3d::Identity(), full, robot.linkIndex("torso"));
    return torso.inverse() * model::linkPose(robot, Eigen::Isometry3d::Identity(), full, robot.linkIndex("r_gripper"));
}

ArmVector randomPosture(const ArmModel& arm, std::mt19937& rng)
{
    ArmVector q;
    for (int i = 0; i < kArmDof; ++i)
        q[i] = std::uniform_real_distribution<double>(arm.joints()[size_t(i)].lower, arm.joints()[size_t(i)].upper)(rng);
    return q;
}

// DH frame 5 expressed in the URDF's r_wrist/r_gripper axes: x5 = -y, y5 = -z, z5 = x.
Eigen::Matrix3d dhToolInUrdfHand()
{
    Eigen::Matrix3d r;
    r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    return r;
}

// With the URDF's elbow offset and pitch removed, the DH table is the URDF's chain exactly:
// same joint values, same hand pose (the shoulder is the world origin of the DH arm).
TEST(MotionArm, DhTableMatchesTheUrdfWithoutTheElbowOffset)
{
    if (sharedDataMissing()) GTEST_SKIP() << kPepperUrdf << " not found";
    test::TempDir dir;
    auto robot = loadPepperKinematics(dir);
    // the idealised URDF: RElbowYaw's origin straight along the upper arm
    std::vector<model::Link> links = robot->links();
    std::vector<model::Joint> joints = robot->joints();
    auto& elbow = joints[size_t(robot->jointIndex("RElbowYaw"))];
    elbow.origin = Eigen::Isometry3d::Identity();
    elbow.origin.translation() << 0.1812, 0.0, 0.0;
    const model::RobotModel ideal(robot->name(), links, joints);
    const Eigen::Vector3d shoulder = joints[size_t(robot->jointIndex("RShoulderPitch"))].origin.translation();

    const ArmModel arm = pepperRightArm();
    std::mt19937 rng(15);
    for (int trial = 0; trial < 200; ++trial) {
        const ArmVector q = randomPosture(arm, rng);
        const Eigen::Isometry3d urdf = urdfHand(ideal, q);
        const Eigen::Isometry3d dh = arm.toolPose(q);
        EXPECT_LT((dh.translation() - (urdf.translation() - shoulder)).norm(), 1e-9) << "trial " << trial;
        EXPECT_LT((dh.linear() - urdf.linear() * dhToolInUrdfHand()).norm(), 1e-9) << "trial " << trial;
    }
}

// Against the real URDF the table ignores the 0.015 m elbow offset and the -9 deg elbow pitch:
// the hand is within 4 cm and 0.16 rad of the URDF's over the joint ranges, and the lengths and
// limits are the URDF's.
TEST(MotionArm, DhTableIsCloseToTheRealUrdf)
{
    if (sharedDataMissing()) GTEST_SKIP() << kPepperUrdf << " not found";
    test::TempDir dir;
    auto robot = loadPepperKinematics(dir);
    const ArmModel arm = pepperRightArm();
    for (int i = 0; i < kArmDof; ++i) {
        const auto& joint = robot->joints()[size_t(robot->jointIndex(arm.joints()[size_t(i)].name))];
        EXPECT_NEAR(joint.limits.lower, arm.joints()[size_t(i)].lower, 1e-6) << joint.name;
        EXPECT_NEAR(joint.limits.upper, arm.joints()[size_t(i)].upper, 1e-6) << joint.name;
    }
    EXPECT_NEAR(robot->joints()[size_t(robot->jointIndex("RElbowYaw"))].origin.translation().x(), arm.upperArmLength(), 1e-9);
    EXPECT_NEAR(robot->joints()[size_t(robot->jointIndex("RWristYaw"))].origin.translation().x(), arm.forearmLength(), 1e-9);
    EXPECT_NEAR(robot->joints()[size_t(robot->jointIndex("RHand"))].origin.translation().x(), arm.toolLength(), 1e-9);

    const Eigen::Vector3d shoulder = robot->joints()[size_t(robot->jointIndex("RShoulderPitch"))].origin.translation();
    std::mt19937 rng(16);
    double worstPosition = 0.0, worstAngle = 0.0;
    for (int trial = 0; trial < 500; ++trial) {
        const ArmVector q = randomPosture(arm, rng);
        const Eigen::Isometry3d urdf = urdfHand(*robot, q);
        const Eigen::Isometry3d dh = arm.toolPose(q);
        worstPosition = std::max(worstPosition, (dh.translation() - (urdf.translation() - shoulder)).norm());
        worstAngle = std::max(worstAngle, rotationAngle(dh.linear(), urdf.linear() * dhToolInUrdfHand()));
    }
    EXPECT_LT(worstPosition, 0.04);
    EXPECT_LT(worstAngle, 0.16);
    EXPECT_GT(worstPosition, 0.005);  // the offset is real: the table is an approximation
}

// The Jacobian is the derivative of the forward kinematics.
TEST(MotionArm, JacobianMatchesFiniteDifferences)
{
    const ArmModel arm = pepperRightArm();
    std::mt19937 rng(3);
    for (int trial = 0; trial < 20; ++trial) {
        const ArmVector q = randomPosture(arm, rng);
        const ArmJacobian j = arm.jacobian(arm.frames(q));
        for (int i = 0; i < kArmDof; ++i) {
            ArmVector a = q, b = q;
            a[i] += 1e-6;
            b[i] -= 1e-6;
            const Eigen::Isometry3d pa = arm.toolPose(a), pb = arm.toolPose(b);
            const Eigen::Vector3d dp = (pa.translation() - pb.translation()) / 2e-6;
            const Eigen::Vector3d dw = rotationError(pb.linear(), pa.linear()) / 2e-6;
            EXPECT_LT((dp - j.block<3, 1>(0, i)).norm(), 1e-6);
            EXPECT_LT((dw - j.block<3, 1>(3, i)).norm(), 1e-6);
        }
    }
}

// Hanging: pitch +pi/2 puts the whole arm straight down from the shoulder.
TEST(MotionArm, PitchOfHalfPiHangsTheArm)
{
    const ArmModel arm = pepperRightArm();
    ArmVector q;
    q << M_PI / 2, -0.00872665, 0.0, 0.00872665, 0.0;
    const Eigen::Vector3d hand = arm.toolPose(q).translation();
    EXPECT_NEAR(hand.z(), -arm.armLength(), 2e-3);
    EXPECT_NEAR(hand.x(), 0.0, 5e-3);
    q << 0.0, -0.00872665, 0.0, 0.00872665, 0.0;
    EXPECT_NEAR(arm.toolPose(q).translation().x(), arm.armLength(), 2e-3);  // zero: straight ahead
}

}  // namespace
}  // namespace sinergia::motion
