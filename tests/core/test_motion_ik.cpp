// Seed 002's metrics, primitives, planning levels and baselines on the 5-DOF arm.

#include "core/motion/arm_scene.h"
#include "core/motion/least_norm_ik.h"
#include "core/motion/movement_primitives.h"
#include "core/motion/planning_levels.h"
#include "core/motion/potential_energy_ik.h"
#include "core/motion/similarity.h"
#include "core/motion/virtual_human.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sinergia::motion {
namespace {

// S = 1 / (1 + dist), dist over range-normalised joints (eqs. 23-24), against hand-computed values.
TEST(MotionMetrics, SimilarityMatchesHandComputedValues)
{
    const ArmModel arm = pepperRightArm();
    const ArmVector ranges = arm.ranges();
    EXPECT_NEAR(ranges[0], 4.17134, 1e-9);
    EXPECT_NEAR(ranges[1], 1.55334335, 1e-9);
    EXPECT_NEAR(ranges[4], 3.64774, 1e-9);
    ArmVector human = ArmVector::Zero(), robot = ArmVector::Zero();
    robot << 0.1, 0.2, 0.0, 0.0, -0.05;
    // sqrt((0.1 / 4.17134)^2 + (0.2 / 1.55334335)^2 + (0.05 / 3.64774)^2)
    EXPECT_NEAR(postureDistance(robot, human, ranges), 0.1316826690, 1e-9);
    EXPECT_NEAR(postureSimilarity(robot, human, ranges), 0.8836399349, 1e-9);
    EXPECT_DOUBLE_EQ(postureSimilarity(human, human, ranges), 1.0);
}

// D_E per joint (eq. 25, p = 1, range-normalised) and for curves of any dimension.
TEST(MotionMetrics, CurveDistanceMatchesHandComputedValues)
{
    const ArmVector ranges = pepperRightArm().ranges();
    ArmVector a0 = ArmVector::Zero(), a1 = ArmVector::Zero();
    a0[0] = 0.1;
    a1[0] = -0.3;
    a0[3] = 0.05;
    a1[3] = 0.15;
    const ArmVector d = curveDistancePerJoint({a0, a1}, {ArmVector::Zero(), ArmVector::Zero()}, ranges);
    EXPECT_NEAR(d[0], 0.0479462235, 1e-9);  // (0.1 + 0.3) / 2 / 4.17134
    EXPECT_NEAR(d[3], 0.0643772673, 1e-9);  // (0.05 + 0.15) / 2 / 1.55334335
    EXPECT_DOUBLE_EQ(d[1], 0.0);
    Eigen::VectorXd p(2), q(2), o = Eigen::VectorXd::Zero(2);
    p << 0, 0;
    q << 3, 4;
    EXPECT_DOUBLE_EQ(curveDistance({p, q}, {o, o}), 2.5);
    const MeanSd m = meanSd({1, 2, 3, 4});
    EXPECT_DOUBLE_EQ(m.mean, 2.5);
    EXPECT_NEAR(m.sd, 1.2909944487, 1e-9);
}

// The distance and orientation thresholds of the HPS (eqs. 1-4) with S6.3's values.
TEST(MotionLevels, ThresholdsAndPrecedence)
{
    const HpsParameters p;
    EXPECT_NEAR(fittsDuration(0.3, p), 0.8360335893, 1e-9);
    EXPECT_NEAR(distanceThreshold(0.3, p), 0.0717674514, 1e-9);
    EXPECT_NEAR(orientationThreshold(p), 0.046875, 1e-12);
    HpsGoal goal;
    goal.pose.translation() << 0.3, 0.0, 0.0;
    goal.initialDistance = 0.3;
    Eigen::Isometry3d hand = Eigen::Isometry3d::Identity();
    EXPECT_EQ(planningLevel(hand, goal, p), PlanningLevel::OrientationHold);  // same orientation
    hand.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    EXPECT_EQ(planningLevel(hand, goal, p), PlanningLevel::Reaching);
    hand.translation() << 0.25, 0.0, 0.0;
    EXPECT_EQ(planningLevel(hand, goal, p), PlanningLevel::Grasping);
}

// Table 1 with S6.2's active joints; the nearest primitive of a level by Hamming distance.
TEST(MotionPrimitives, ActiveJointsLevelsAndNearest)
{
    EXPECT_EQ(activeJointCount(Primitive::SREPWP), 3);
    EXPECT_EQ(activeJointCount(Primitive::SRWP), 1);
    EXPECT_TRUE(activeJoints(Primitive::SRWP)[2]);
    EXPECT_EQ(activeJointCount(Primitive::SREPRWPR), 5);
    for (Primitive p : levelPrimitives(PlanningLevel::Reaching)) EXPECT_FALSE(hasWristRotation(p));
    for (Primitive p : levelPrimitives(PlanningLevel::Grasping)) EXPECT_TRUE(hasWristRotation(p));
    for (int m = 0; m < kModelCount; ++m) EXPECT_EQ(modelIndex(modelLevel(m), modelPrimitive(m)), m);
    EXPECT_EQ(nearestPrimitive({false, false, false, true, false}, PlanningLevel::Reaching), Primitive::ERWP);
    EXPECT_EQ(nearestPrimitive({false, false, false, true, false}, PlanningLevel::Grasping), Primitive::ERWPR);
    EXPECT_EQ(nearestPrimitive({true, true, true, true, true}), Primitive::SREPRWPR);
    EXPECT_EQ(primitiveFromName("SRWPR"), Primitive::SRWPR);
    // a demonstration where only the elbow moves is labelled so in its middle
    std::vector<ArmVector> joints;
    for (int k = 0; k < 50; ++k) {
        ArmVector q = pepperHangingPosture();
        q[3] += 0.01 * k;
        joints.push_back(q);
    }
    const auto moving = movingJoints(joints);
    EXPECT_EQ(nearestPrimitive(moving[25], PlanningLevel::Reaching), Primitive::ERWP);
}

// A smooth path of reachable targets: FK of postures moving within the limits.
std::vector<ArmTarget> reachablePath(const ArmModel& arm, ArmVector& start)
{
    ArmVector a, b;
    a << 0.9, -0.3, 1.2, 1.2, 0.0;
    b << 0.3, -0.6, 1.0, 0.9, 0.4;
    start = pepperHangingPosture();
    std::vector<ArmTarget> targets;
    for (int k = 0; k <= 200; ++k) {
        const double s = double(k) / 200.0;
        targets.push_back({0.01 * k, arm.toolPose(a + s * (b - a)), true});
    }
    return targets;
}

// LNA and TPE reach every target of a reachable path (LNA settles on the first) within 1 mm.
TEST(MotionBaselines, ReachTheirTargetsWhereReachable)
{
    const ArmModel arm = pepperRightArm();
    ArmVector start;
    const auto targets = reachablePath(arm, start);
    const ArmIkResult lna = solveLeastNorm(arm, targets, start);
    EXPECT_EQ(lna.reachedCount(), int(targets.size()));
    EXPECT_LT(lna.maxPositionError(), 1e-3);
    PotentialEnergyOptions energy;
    energy.rest = start;
    const ArmIkResult tpe = solvePotentialEnergy(arm, targets, start, energy);
    EXPECT_EQ(tpe.reachedCount(), int(targets.size()));
    EXPECT_LT(tpe.maxPositionError(), 1e-3);
    for (const auto& f : tpe.frames) EXPECT_TRUE(arm.withinLimits(f.q));
    for (const auto& f : lna.frames) EXPECT_TRUE(arm.withinLimits(f.q));
}

// Out of reach (2 m away) or with too few free joints (CMMP's frozen ones), the methods say
// so: not reached, the error reported.
TEST(MotionBaselines, SaySoWhereNotReachable)
{
    const ArmModel arm = pepperRightArm();
    ArmTarget far;
    far.pose.translation() << 2.0, 0.0, 0.0;
    far.hasOrientation = false;
    const ArmVector start = pepperHangingPosture();
    const ArmIkResult lna = solveLeastNorm(arm, {far}, start);
    EXPECT_EQ(lna.reachedCount(), 0);
    EXPECT_GT(lna.frames[0].positionError, 1.5);
    PotentialEnergyOptions energy;
    energy.rest = start;
    const ArmIkResult tpe = solvePotentialEnergy(arm, {far}, start, energy);
    EXPECT_FALSE(tpe.frames[0].reached);
    EXPECT_GT(tpe.frames[0].positionError, 1.5);
    // only the elbow free: a target that needs the shoulder is missed
    ArmVector q;
    q << 0.4, -0.5, 1.0, 1.0, 0.0;
    ArmTarget needsShoulder{0.0, arm.toolPose(q), true};
    const ArmIkFrame elbowOnly = solvePotentialEnergyFrame(arm, needsShoulder, start, {false, false, false, true, false}, energy);
    EXPECT_FALSE(elbowOnly.reached);
    for (int j : {0, 1, 2, 4}) EXPECT_DOUBLE_EQ(elbowOnly.q[j], start[j]);
    const ArmIkFrame all = solvePotentialEnergyFrame(arm, needsShoulder, start, {true, true, true, true, true}, energy);
    EXPECT_TRUE(all.reached);
}

// TPE minimises its index: at the solution the energy is no larger than at nearby postures
// that reach the same point (a posture of the path itself).
TEST(MotionBaselines, PotentialEnergyIsMinimalAmongPosturesReachingTheTarget)
{
    const ArmModel arm = pepperRightArm();
    PotentialEnergyOptions energy;
    energy.rest = pepperHangingPosture();
    ArmVector q;
    q << 0.6, -0.4, 1.1, 1.0, 0.2;
    ArmTarget target{0.0, arm.toolPose(q), false};
    const ArmIkFrame f = solvePotentialEnergyFrame(arm, target, q, {true, true, true, true, true}, energy);
    ASSERT_TRUE(f.reached);
    EXPECT_LE(potentialEnergy(arm, f.q, energy), potentialEnergy(arm, q, energy) + 1e-9);
}

// The virtual human: seeded, subjects differ, the hand draws what it aims at within a few mm,
// and it is no method's model (TPE does not reproduce it).
TEST(MotionVirtualHuman, SeededDistinctAndNotTheEnergyModel)
{
    const ArmScene scene = pepperArmScene();
    VirtualHumanOptions options;
    options.subjects = 2;
    options.trials = 1;
    const auto subjects = makeVirtualSubjects(options);
    const auto a = recordCircleStudy(scene, subjects, options);
    const auto b = recordCircleStudy(scene, makeVirtualSubjects(options), options);
    ASSERT_EQ(a.size(), 2u);
    ASSERT_EQ(a[0].joints.size(), b[0].joints.size());
    for (size_t k = 0; k < a[0].joints.size(); ++k) EXPECT_EQ(a[0].joints[k], b[0].joints[k]);
    EXPECT_NE(subjects[0].comfort, subjects[1].comfort);
    for (const auto& t : a) {
        EXPECT_GT(t.reachFrames, 50u);
        EXPECT_GT(t.joints.size(), t.reachFrames + 290);  // a circle of 3-5 s at 100 Hz
        EXPECT_LT(t.meanDrawingError(), 0.005);
        for (const auto& q : t.joints) EXPECT_TRUE(scene.model.withinLimits(q));
    }
    PotentialEnergyOptions energy;
    energy.rest = scene.hanging;
    const ArmIkResult tpe = solvePotentialEnergy(scene.model, a[0].targets, a[0].joints[0], energy);
    std::vector<ArmVector> q;
    for (const auto& f : tpe.frames) q.push_back(f.q);
    EXPECT_LT(meanSd(similarityCurve(q, a[0].joints, scene.model.ranges())).mean, 0.99);
}

}  // namespace
}  // namespace sinergia::motion
