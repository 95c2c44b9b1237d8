// Files of the 5-DOF arm: OpenSim motions, target CSVs, the arm scene.

#include "core/common/error.h"
#include "core/model/kinematics.h"
#include "core/model/robot_model.h"
#include "core/motion/arm_csv.h"
#include "core/motion/arm_display_scene.h"
#include "core/scene/scene.h"
#include "core/motion/arm_scene_loader.h"
#include "core/motion/opensim_motion.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sinergia::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string motHeader(const std::string& extra) { return "arm26 motion\nversion=1\n" + extra + "endheader\n"; }

/// Expects readMotionFile + mapMotionToArm to throw an InputError at `line` naming `field`.
void expectInputError(const std::string& path, int line, const std::string& field)
{
    try {
        mapMotionToArm(readMotionFile(path), pepperRightArm());
        ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_EQ(e.field(), field) << e.what();
    }
}

// The same motion in tabs and degrees, and in commas and radians, maps to the same joints.
TEST(MotionMot, TabsDegreesAndCommasRadiansGiveTheSameJoints)
{
    test::TempDir dir;
    const std::string tabs = dir.write(
        "a.mot", motHeader("nRows=2\nnColumns=6\ninDegrees=yes\n") +
                     "time\telv_angle\tshoulder_elv\tshoulder_rot\telbow_flexion\tpro_sup\n"
                     "0.00\t90\t90\t0\t0\t10\n"
                     "0.01\t45\t30\t20\t60\t-10\n");
    const std::string commas = dir.write(
        "b.sto", motHeader("inDegrees=no\nnRows=2\n") +
                     "time,shoulder_plane,shoulder_ele,shoulder_rotation,elbow_flexion,pro_sup\n"
                     "0.00," + std::to_string(kPi / 2) + "," + std::to_string(kPi / 2) + ",0,0," + std::to_string(10 * kPi / 180) +
                     "\n0.01," + std::to_string(kPi / 4) + "," + std::to_string(kPi / 6) + "," + std::to_string(20 * kPi / 180) + "," +
                     std::to_string(kPi / 3) + "," + std::to_string(-10 * kPi / 180) + "\n");
    const MotionFile a = readMotionFile(tabs), b = readMotionFile(commas);
    EXPECT_EQ(a.delimiter, '\t');
    EXPECT_EQ(b.delimiter, ',');
    EXPECT_TRUE(a.inDegrees);
    EXPECT_FALSE(b.inDegrees);
    EXPECT_TRUE(a.warnings.empty());
    const ArmRecording ra = mapMotionToArm(a, pepperRightArm()), rb = mapMotionToArm(b, pepperRightArm());
    ASSERT_EQ(ra.joints.size(), 2u);
    ASSERT_EQ(rb.joints.size(), 2u);
    for (size_t k = 0; k < 2; ++k) EXPECT_LT((ra.joints[k] - rb.joints[k]).norm(), 1e-5);
    EXPECT_DOUBLE_EQ(ra.times[1], 0.01);
    EXPECT_EQ(ra.columns.at("elevation"), "shoulder_elv");
    EXPECT_EQ(rb.columns.at("elevation"), "shoulder_ele");
    // forward flexion to the horizontal: the arm straight ahead (pitch 0, roll at its limit near 0)
    EXPECT_NEAR(ra.joints[0][0], 0.0, 1e-9);
    EXPECT_NEAR(ra.joints[0][1], -0.00872665, 1e-9);
    EXPECT_NEAR(ra.joints[0][4], 10 * kPi / 180, 1e-9);
    EXPECT_NEAR(ra.joints[1][3], kPi / 3, 1e-9);
}

// The correspondence at its anchors: hanging (pitch pi/2, the elbow flexing forwards at yaw
// pi/2, internal rotation turning it to the body), abduction (roll -pi/2), flexion (pitch 0).
TEST(MotionMot, CorrespondenceAtItsAnchors)
{
    ArmVector q = armJointsFromUpperLimb(0.0, 0.0, 0.0, 0.5, 0.0);
    EXPECT_NEAR(q[0], kPi / 2, 1e-9);
    EXPECT_NEAR(q[1], 0.0, 1e-9);
    EXPECT_NEAR(q[2], kPi / 2, 1e-9);
    EXPECT_NEAR(q[3], 0.5, 1e-12);
    q = armJointsFromUpperLimb(1.0, 0.0, 0.3, 0.5, 0.0);  // hanging: the plane does not matter
    EXPECT_NEAR(q[2], kPi / 2 - 0.3, 1e-9);
    q = armJointsFromUpperLimb(0.0, kPi / 2, 0.0, 0.0, 0.0);
    EXPECT_NEAR(q[1], -kPi / 2, 1e-9);
    q = armJointsFromUpperLimb(kPi / 2, kPi / 2, 0.0, 0.0, 0.0);
    EXPECT_NEAR(q[0], 0.0, 1e-9);
    EXPECT_NEAR(q[1], 0.0, 1e-9);
    EXPECT_NEAR(q[2], kPi / 2, 1e-9);  // the forearm flexes upwards
}

// A header whose nRows disagrees with the data is reported, and the data are used; no
// inDegrees is a warning (radians); a missing pro_sup holds the wrist with a warning.
TEST(MotionMot, LyingHeaderAndMissingWristAreWarnings)
{
    test::TempDir dir;
    const std::string path = dir.write("lying.mot", "version=1\nnRows=100\nnColumns=3\nendheader\n"
                                                    "time elv_angle shoulder_elv r_shoulder_rot elbow_flexion_r\n"
                                                    "0 0 0 0 0.2\n0.01 0 0.1 0 0.3\n0.02 0 0.2 0 0.4\n");
    const MotionFile f = readMotionFile(path);
    EXPECT_EQ(f.delimiter, ' ');
    ASSERT_EQ(f.rows.size(), 3u);
    const ArmRecording r = mapMotionToArm(f, pepperRightArm());
    EXPECT_EQ(r.joints.size(), 3u);
    auto mentions = [&](const std::string& word) {
        for (const auto& w : r.warnings)
            if (w.find(word) != std::string::npos) return true;
        return false;
    };
    EXPECT_TRUE(mentions("nRows=100"));
    EXPECT_TRUE(mentions("nColumns=3"));
    EXPECT_TRUE(mentions("inDegrees"));
    EXPECT_TRUE(mentions("pronation"));
    EXPECT_EQ(r.columns.at("rotation"), "r_shoulder_rot");
    for (const auto& q : r.joints) EXPECT_DOUBLE_EQ(q[4], 0.0);
    EXPECT_GT(r.clampedValues, 0);  // roll 0 lies above the limit -0.0087
}

// Bad files: the error names the file, the line and the field.
TEST(MotionMot, BadFilesNameFileLineAndField)
{
    test::TempDir dir;
    const std::string columns = "time\telv_angle\tshoulder_elv\tshoulder_rot\telbow_flexion\n";
    expectInputError(dir.write("noend.mot", "name\nversion=1\ntime\telv_angle\n0\t1\n"), 4, "endheader");
    expectInputError(dir.write("notime.mot", motHeader("inDegrees=yes\n") + "t\telv_angle\n0\t1\n"), 5, "time");
    expectInputError(dir.write("text.mot", motHeader("inDegrees=yes\n") + columns + "0\t1\t2\t3\t4\n0.01\t1\tx\t3\t4\n"), 7,
                     "shoulder_elv");
    expectInputError(dir.write("short.mot", motHeader("inDegrees=yes\n") + columns + "0\t1\t2\t3\n"), 6, "");
    expectInputError(dir.write("back.mot", motHeader("inDegrees=yes\n") + columns + "0.1\t1\t2\t3\t4\n0.0\t1\t2\t3\t4\n"), 7,
                     "time");
    expectInputError(dir.write("empty.mot", motHeader("inDegrees=yes\n") + columns), 5, "");
    expectInputError(dir.write("degrees.mot", motHeader("inDegrees=maybe\n") + columns + "0\t1\t2\t3\t4\n"), 3, "inDegrees");
    // a coordinate missing (only the left arm's elbow): the message lists the accepted names
    const std::string left = dir.write("left.mot", motHeader("inDegrees=yes\n") +
                                                       "time\telv_angle\tshoulder_elv\tshoulder_rot\telbow_flexion_l\n0\t1\t2\t3\t4\n");
    expectInputError(left, 5, "elbow_flexion");
    try {
        mapMotionToArm(readMotionFile(left), pepperRightArm());
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("elbow_flex"), std::string::npos);
    }
    expectInputError(dir.path("absent.mot"), 0, "");
    EXPECT_THROW(readMotionFile(dir.write("many.mot", motHeader("") + columns + "0\t1\t2\t3\t4\n1\t1\t2\t3\t4\n"), 1), InputError);
}

// Targets CSV: positions with roll/pitch/yaw or quaternions, round trip, and errors.
TEST(MotionCsv, TargetsReadWriteAndErrors)
{
    test::TempDir dir;
    const ArmModel arm = pepperRightArm();
    ArmVector q;
    q << 0.5, -0.4, 1.0, 1.1, 0.2;
    const std::vector<ArmTarget> targets = {{0.0, arm.toolPose(q), true}, {0.02, arm.toolPose(0.9 * q), true}};
    const std::string path = dir.path("t.csv");
    writeArmTargets(path, targets);
    const auto back = readArmTargets(path);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_DOUBLE_EQ(back[1].time, 0.02);
    EXPECT_TRUE(back[0].hasOrientation);
    EXPECT_LT((back[1].pose.matrix() - targets[1].pose.matrix()).norm(), 1e-8);
    const auto positions = readArmTargets(dir.write("p.csv", "x,y,z\n0.2,0,0\n0.2,0.01,0\n"));
    EXPECT_FALSE(positions[0].hasOrientation);
    EXPECT_DOUBLE_EQ(positions[1].time, 0.01);
    const auto quaternions = readArmTargets(dir.write("q.csv", "x,y,z,qw,qx,qy,qz\n0.2,0,0,1,0,0,0\n"));
    EXPECT_TRUE(quaternions[0].pose.linear().isIdentity(1e-12));
    EXPECT_THROW(readArmTargets(dir.write("noz.csv", "x,y\n1,2\n")), InputError);
    EXPECT_THROW(readArmTargets(dir.write("half.csv", "x,y,z,roll\n1,2,3,0\n")), InputError);
    try {
        readArmTargets(dir.write("bad.csv", "x,y,z\n1,2,3\n1,two,3\n"));
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.field(), "y");
    }
}

// The bundled scene is the arm built in code: same DH rows, limits, hanging posture and task.
TEST(MotionScene, BundledSceneIsTheArmOfTheSeed)
{
    const ArmScene file = loadArmScene(SINERGIA_SOURCE_DIR "/scenes/pepper_arm/scene.yaml");
    const ArmScene code = pepperArmScene();
    EXPECT_EQ(file.model.jointNames(), code.model.jointNames());
    EXPECT_LT((file.model.base().matrix() - code.model.base().matrix()).norm(), 1e-12);
    for (int i = 0; i < kArmDof; ++i) {
        EXPECT_DOUBLE_EQ(file.model.rows()[size_t(i)].d, code.model.rows()[size_t(i)].d);
        EXPECT_NEAR(file.model.rows()[size_t(i)].alpha, code.model.rows()[size_t(i)].alpha, 1e-15);
        EXPECT_NEAR(file.model.rows()[size_t(i)].offset, code.model.rows()[size_t(i)].offset, 1e-15);
        EXPECT_DOUBLE_EQ(file.model.joints()[size_t(i)].lower, code.model.joints()[size_t(i)].lower);
        EXPECT_DOUBLE_EQ(file.model.joints()[size_t(i)].upper, code.model.joints()[size_t(i)].upper);
    }
    EXPECT_EQ(file.hanging, code.hanging);
    EXPECT_NEAR(file.circle.wallDistance, code.circle.wallDistance, 1e-5);
    EXPECT_LT((file.circle.centre - code.circle.centre).norm(), 1e-5);
    EXPECT_NEAR(file.circle.radius, code.circle.radius, 1e-5);
    // the wall is the subjects' 40 cm scaled to the arm, with Pepper's elbow limit (0.75 L)
    EXPECT_NEAR(file.circle.wallDistance / file.model.armLength(), 0.75, 1e-4);
}

// A bad arm file names the field and its line.
TEST(MotionScene, BadArmFileNamesTheField)
{
    test::TempDir dir;
    const std::string path = dir.write("arm.yaml", "arm: a\ndh:\n  - {joint: j, alpha: 0, a: 0, d: 0, lower: 1, upper: 0}\n");
    try {
        loadArmModel(path);
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "dh");  // five rows expected
        EXPECT_EQ(e.line(), 3);
    }
    const std::string rows = "dh:\n" + [] {
        std::string r;
        for (int i = 0; i < 5; ++i) r += "  - {joint: j" + std::to_string(i) + ", alpha: 0, a: 0, d: 0.1, lower: -1, upper: 1}\n";
        return r;
    }();
    EXPECT_NO_THROW(loadArmModel(dir.write("ok.yaml", "arm: a\n" + rows)));
    try {
        loadArmModel(dir.write("unknown.yaml", "arm: a\n" + rows + "colour: red\n"));
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "colour");
        EXPECT_EQ(e.line(), 8);
    }
}

// The arms of a display scene move as the DH arm: the robot model's hand link is the arm's tool
// at every posture, placed where the placement puts the shoulder; the wall's near face is the wall.
TEST(MotionDisplayScene, ArmsMoveAsTheDhArm)
{
    const ArmScene arm = loadArmScene(SINERGIA_SOURCE_DIR "/scenes/pepper_arm/scene.yaml");
    const Eigen::Vector4f grey(0.5f, 0.5f, 0.5f, 1.0f);
    const ArmDisplayScene display = makeArmDisplayScene(arm, {{"human", grey}, {"IHMP", grey}, {"TPE", grey}});
    ASSERT_EQ(display.scene->robots().size(), 3u);
    EXPECT_EQ(display.scene->dofCount(), 15);
    EXPECT_EQ(display.scene->jointNames()[5], "IHMP/RShoulderPitch");
    ArmVector a, b, c;
    a << 0.9, -0.3, 1.2, 1.2, 0.0;
    b << -0.5, -1.2, -1.0, 0.4, 1.3;
    c = arm.hanging;
    const std::vector<double> q = display.configuration({a, b, c});
    ASSERT_EQ(q.size(), 15u);
    const std::vector<ArmVector> postures = {a, b, c};
    for (size_t r = 0; r < 3; ++r) {
        const auto& robot = display.scene->robots()[r];
        std::vector<Eigen::Isometry3d> poses;
        model::computeLinkPoses(*robot.model, robot.base, q.data() + robot.dofOffset, poses);
        const Eigen::Isometry3d expected = display.placements[r] * arm.model.toolPose(postures[r]);
        EXPECT_LT((poses.back().translation() - expected.translation()).norm(), 1e-12) << r;
        EXPECT_LT((poses.back().linear() - expected.linear()).norm(), 1e-12) << r;
        EXPECT_EQ(display.toWorld(r, Eigen::Vector3d::Zero()), display.placements[r].translation());
    }
    // side by side along y, the first on the left seen from behind (+y)
    EXPECT_GT(display.placements[0].translation().y(), display.placements[1].translation().y());
    EXPECT_NEAR(display.placements[0].translation().z(), 0.9, 1e-12);
    const scene::SceneBody* wall = nullptr;
    for (const auto& o : display.scene->obstacles())
        if (o.name == "wall") wall = &o;
    ASSERT_NE(wall, nullptr);
    EXPECT_NEAR(wall->shape.origin.translation().x() - wall->shape.shape.size.x() / 2.0, arm.circle.wallDistance, 1e-12);
}

}  // namespace
}  // namespace sinergia::motion
