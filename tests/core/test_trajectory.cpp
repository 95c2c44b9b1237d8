// Timing paths for controllers and the exports.

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/subspace.h"
#include "core/trajectory/exporters.h"

#include "tests/support/temp_dir.h"
#include "tests/support/trajectory_fixtures.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace sinergia::trajectory {
namespace {

JointLimits limits(int n) { return test::jointLimits(n); }

planning::JointPath path(const std::vector<std::vector<double>>& rows, const std::string& robot = "arm")
{
    return test::jointPath(rows, robot);
}

/// Every sample within limits, times strictly increasing, at rest at both ends, on the path's end.
void expectWellTimed(const Trajectory& t, const planning::JointPath& p, const JointLimits& l, double period)
{
    ASSERT_GE(t.times.size(), 2u);
    EXPECT_DOUBLE_EQ(t.times.front(), 0.0);
    for (size_t i = 1; i < t.times.size(); ++i) {
        // every step a period but the last, which is no shorter than a trajectory's shortest
        // period and at most that much longer than one
        EXPECT_GE(t.times[i] - t.times[i - 1], limits::kMinTrajectoryPeriod * (1 - 1e-9)) << i;
        EXPECT_LE(t.times[i] - t.times[i - 1], period + (i + 1 == t.times.size() ? limits::kMinTrajectoryPeriod : 1e-12)) << i;
    }
    EXPECT_LE(velocityLimitRatio(t, l), 1.0 + 1e-9);
    EXPECT_LE(accelerationLimitRatio(t, l), 1.0 + 1e-9);
    EXPECT_TRUE(t.velocities.front().isZero() && t.velocities.back().isZero());
    EXPECT_TRUE(t.accelerations.front().isZero() && t.accelerations.back().isZero());
    EXPECT_LT((t.positions.front() - p.waypoints.front()).norm(), 1e-12);
    EXPECT_LT((t.positions.back() - p.waypoints.back()).norm(), 1e-12);
    for (const auto& q : t.positions) EXPECT_TRUE((q.array() >= l.lower.array() - 1e-12).all() && (q.array() <= l.upper.array() + 1e-12).all());
    // numerical velocity agrees with the reported one
    for (size_t i = 1; i + 1 < t.times.size(); ++i) {
        const Eigen::VectorXd numeric = (t.positions[i + 1] - t.positions[i - 1]) / (t.times[i + 1] - t.times[i - 1]);
        EXPECT_LT((numeric - t.velocities[i]).cwiseAbs().maxCoeff(), 0.05) << i;
    }
}

// A straight segment, a sharp turn, a return to the start and duplicate waypoints all time well.
TEST(Trapezoids, LimitsMonotonicTimesRestAtEnds)
{
    const JointLimits l = limits(3);
    const std::vector<planning::JointPath> paths = {
        path({{0, 0, 0}, {1.5, -0.5, 0.2}}),
        path({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}),                    // a right angle
        path({{0, 0, 0}, {1, 1, 1}, {1e-9, 0, 0}}),                  // back near the start
        path({{0, 0, 0}, {0, 0, 0}, {0.5, 0, 0}, {0.5, 0, 0}, {0.5, 1e-9, 0}, {0.5, 0.5, 0.5}}),  // duplicates
        path({{0, 0, 0}, {2e-6, 0, 0}}),  // a motion shorter than the shortest period
    };
    for (const auto& p : paths) {
        SCOPED_TRACE(p.waypoints.size());
        expectWellTimed(timeWithTrapezoids(p, l, 0.008), p, l, 0.008);
        expectWellTimed(timeWithTrapezoids(p, l, 0.002), p, l, 0.002);
    }
    EXPECT_EQ(cleanPath(paths[3], l).waypoints.size(), 3u);
    EXPECT_THROW(timeWithTrapezoids(paths[0], l, 0.0), InputError);
    JointLimits bad = l;
    bad.velocity[1] = 0.0;
    EXPECT_THROW(timeWithTrapezoids(paths[0], bad, 0.008), InputError);
    // a single waypoint: one sample at rest
    EXPECT_EQ(timeWithTrapezoids(path({{0.1, 0.2, 0.3}}), l, 0.008).times.size(), 1u);
}

// JSON, CSV and ROS YAML round-trip.
TEST(Exporters, RoundTrips)
{
    const JointLimits l = limits(3);
    const Trajectory t = timeWithTrapezoids(path({{0, 0, 0}, {1, 0.5, -0.5}, {0.2, 1, 0}}), l, 0.01);
    auto same = [&](const Trajectory& back, double tolerance) {
        ASSERT_EQ(back.times.size(), t.times.size());
        EXPECT_EQ(back.jointNames.size(), t.jointNames.size());
        for (size_t i = 0; i < t.times.size(); ++i) {
            EXPECT_NEAR(back.times[i], t.times[i], tolerance);
            EXPECT_LT((back.positions[i] - t.positions[i]).cwiseAbs().maxCoeff(), tolerance);
            EXPECT_LT((back.velocities[i] - t.velocities[i]).cwiseAbs().maxCoeff(), tolerance);
        }
    };
    writeTrajectoryJson(test::scratchFile("t.json"), t, {});
    same(readTrajectoryJson(test::scratchFile("t.json")), 1e-12);
    writeTrajectoryCsv(test::scratchFile("t.csv"), t, true);
    same(readTrajectoryCsv(test::scratchFile("t.csv")), 1e-9);
    writeRosJointTrajectoryYaml(test::scratchFile("t.yaml"), t, "arm");
    const Trajectory ros = readRosJointTrajectoryYaml(test::scratchFile("t.yaml"));
    same(ros, 1e-9);
    EXPECT_EQ(ros.jointNames.front(), "j0") << "joint names without the robot prefix";
}

// URScript: a movej to the start, then one servoj per sample with the arm's 6 joints and the period.
TEST(Exporters, UrScriptStructure)
{
    const std::vector<std::string> ur = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"};
    planning::JointPath twoArms;
    for (const char* robot : {"left", "right"})
        for (const std::string& joint : ur) twoArms.jointNames.push_back(std::string(robot) + "/" + joint);
    twoArms.waypoints = {Eigen::VectorXd::Zero(12), Eigen::VectorXd::LinSpaced(12, 0.1, 1.2)};
    const JointLimits l = limits(12);
    const Trajectory t = timeWithTrapezoids(twoArms, l, 0.008);
    // text from the path file stays in its comment line
    writeUrScript(test::scratchFile("right.script"), t, "right", {"p.json", "RRTConnect\nmovej([0,0,0,0,0,0])", "1", "test"});
    std::ifstream in(test::scratchFile("right.script"));
    std::string line;
    int servos = 0, movejBeforeServo = 0;
    const std::regex servo(R"(^  servoj\(\[([^\]]*)\], 0, 0, 0\.008, 0\.1, 300\)$)");
    while (std::getline(in, line)) {
        std::smatch m;
        EXPECT_NE(line.rfind("movej([0,0,0,0,0,0])", 0), 0u) << "a line of the path file's text";
        if (line.rfind("  movej(", 0) == 0 && servos == 0) ++movejBeforeServo;
        if (line.find("servoj") == std::string::npos || line[0] == '#') continue;
        ASSERT_TRUE(std::regex_match(line, m, servo)) << line;
        std::stringstream values(m[1].str());
        std::vector<double> q;
        for (std::string v; std::getline(values, v, ',');) q.push_back(std::stod(v));
        ASSERT_EQ(q.size(), 6u);
        // the right arm's joints: 0.7 .. 1.2 at the end
        ++servos;
        if (servos == int(t.times.size()) - 1) {
            EXPECT_NEAR(q.back(), 1.2, 1e-9);
        }
    }
    EXPECT_EQ(servos, int(t.times.size()) - 1);
    EXPECT_EQ(movejBeforeServo, 1);
    EXPECT_THROW(writeUrScript(test::scratchFile("x.script"), timeWithTrapezoids(path({{0, 0}, {1, 1}}), limits(2), 0.008), "arm", {}),
                 InputError) << "not a 6-joint arm";
    // the arm of a robot with a hand, and each arm of a robot with two, by ROBOT/PREFIX
    Trajectory hand;
    for (const std::string& joint : ur) hand.jointNames.push_back("right-hand/" + joint);
    hand.jointNames.push_back("right-hand/joint_0.0");
    hand.jointNames.insert(hand.jointNames.begin(), "right-hand/joint_15.0");
    EXPECT_EQ(urArmJoints(hand, "right-hand"), (std::vector<int>{1, 2, 3, 4, 5, 6}));
    Trajectory mobile;
    mobile.jointNames = {"mobile/base_x"};
    for (const char* side : {"left_", "right_"})
        for (const std::string& joint : ur) mobile.jointNames.push_back(std::string("mobile/") + side + joint);
    EXPECT_EQ(urArmJoints(mobile, "mobile/right_"), (std::vector<int>{7, 8, 9, 10, 11, 12}));
    try {
        urArmJoints(mobile, "mobile");
        ADD_FAILURE() << "two arms, none chosen";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--arm mobile/left_, mobile/right_"), std::string::npos) << e.what();
    }
    try {
        urArmJoints(mobile, "left");
        ADD_FAILURE() << "no robot 'left'";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("its arm is --arm mobile/left_"), std::string::npos) << e.what();
    }
    // a robot name that is not an identifier becomes one
    Trajectory dashed = t;
    for (auto& name : dashed.jointNames) name = "ur-5." + name;
    writeUrScript(test::scratchFile("dashed.script"), dashed, "ur-5.right", {});
    std::ifstream script(test::scratchFile("dashed.script"));
    const std::string text((std::istreambuf_iterator<char>(script)), {});
    EXPECT_NE(text.find("\ndef sinergia_ur_5_right():\n"), std::string::npos) << text.substr(0, 400);
}

}  // namespace
}  // namespace sinergia::trajectory
