// The hand-arm study of seed 000 in core/experiments: grasp goals on the bundled scene, the
// guidance of the proper and mismatched cases, and a small study run end to end.

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/experiments/grasp_goals.h"
#include "core/experiments/hand_arm_study.h"
#include "core/hands/allegro_hand.h"
#include "core/hands/virtual_glove.h"
#include "core/model/kinematics.h"
#include "core/planning/planner_registry.h"
#include "core/planning/synergy_guidance.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace {
using namespace sinergia;

std::shared_ptr<const scene::Scene> handArmScene()
{
    return scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/hand_arm/scene.yaml");
}

experiments::HandArmStudyOptions smallStudy()
{
    experiments::HandArmStudyOptions options;
    options.glove.operators = 1;
    options.glove.repetitions = 2;
    options.runs = 2;
    options.timeLimit = 10.0;
    return options;
}

// every valid goal: within limits, collision-free, the tcp at the grasp (the demonstrations'
// approach, kGraspHeight above the can, backed off along the palm normal), the hand at its family's
// mean final posture (GraspHand::Mean) or, by default, that posture with the digits that stop
// short of the can closed on until one more step would touch it (GraspHand::Contact)
TEST(HandArmStudy, GraspGoalsAreCollisionFreeGraspsOfTheCan)
{
    const auto scene = handArmScene();
    auto options = smallStudy();
    options.goalHand = experiments::GraspHand::Mean;
    const experiments::HandArmSetup mean = experiments::prepareHandArm(*scene, options);
    options.goalHand = experiments::GraspHand::Contact;
    const experiments::HandArmSetup r = experiments::prepareHandArm(*scene, options);
    ASSERT_EQ(r.goals.size(), r.synergies.grouping.names.size());
    ASSERT_EQ(mean.goals.size(), r.goals.size());
    const collision::CollisionWorld world(scene);
    collision::CollisionContext context(world);
    const auto& robot = scene->robots()[0];
    const hands::AllegroHand hand(*robot.model);
    const int tcp = robot.model->linkIndex("tcp");
    const scene::SceneBody* can = nullptr;
    for (const auto& o : scene->objects())
        if (o.name == "soda_can") can = &o;
    ASSERT_NE(can, nullptr);
    int valid = 0, digitsOnCan = 0;
    for (size_t k = 0; k < r.goals.size(); ++k) {
        const auto& g = r.goals[k];
        if (!g.valid) {
            EXPECT_FALSE(g.why.empty());
            continue;
        }
        ++valid;
        EXPECT_TRUE(scene->withinLimits(g.q));
        EXPECT_FALSE(context.inCollision(g.q));
        const Eigen::Isometry3d pose = model::linkPose(*robot.model, robot.base, g.q, tcp);
        EXPECT_LE(std::abs(g.azimuth), experiments::kGraspAzimuthStep * (experiments::kGraspAzimuthTurns / 2) + 1e-12);
        EXPECT_GE(g.tilt, 0.0);
        EXPECT_LE(g.tilt, experiments::kGraspAzimuthStep * (experiments::kGraspTilts - 1) + 1e-12);
        const Eigen::Matrix3d grasp = Eigen::AngleAxisd(g.azimuth, Eigen::Vector3d::UnitZ()).toRotationMatrix() * hands::graspOrientation() *
                                      Eigen::AngleAxisd(-g.tilt, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        EXPECT_LT((pose.linear() - grasp).norm(), 1e-6);
        const Eigen::Vector3d expected = can->shape.origin.translation() + Eigen::Vector3d(0, 0, hands::kGraspHeight) -
                                         grasp.col(2) * (g.standoff + g.backedOff);
        EXPECT_LT((pose.translation() - expected).norm(), 1e-6);

        // the mean posture, and the same placement of the arm with either hand
        const std::vector<int> members = r.synergies.grouping.members(g.family);
        const hands::HandVector h = hand.clamp(experiments::meanHandPosture(r.mapping, members, 0.95, 1.01));
        ASSERT_TRUE(mean.goals[k].valid);
        EXPECT_LT((hand.fromRobot(mean.goals[k].q) - h).cwiseAbs().maxCoeff(), 1e-12);
        Eigen::VectorXd arm = g.q;
        hand.toRobot(h, arm);
        EXPECT_LT((arm - mean.goals[k].q).cwiseAbs().maxCoeff(), 1e-12);

        // each digit closed k/100 of its mean closing motion further; one more step of a digit
        // on the can touches it
        const hands::HandVector open = hand.clamp(experiments::meanHandPosture(r.mapping, members, experiments::kGraspPreShape.first,
                                                                               experiments::kGraspPreShape.second));
        const hands::HandVector step = (h - open) / double(experiments::kGraspClosingSteps);
        const hands::HandVector actual = hand.fromRobot(g.q);
        for (int d = 0; d < hands::kDigits; ++d) {
            const double past = g.closedPast[size_t(d)];
            EXPECT_GE(past, 0.0);
            EXPECT_LE(past, 1.0);
            if (!g.onObject[size_t(d)]) {
                // touches nothing on the can: back at the mean, unless that collides
                if (past > 0.0) {
                    hands::HandVector back = actual;
                    for (int j = 4 * d; j < 4 * d + 4; ++j) back[j] = h[j];
                    Eigen::VectorXd q = g.q;
                    hand.toRobot(back, q);
                    EXPECT_TRUE(context.inCollision(q)) << "digit " << d << " of goal " << k << " could go back to the mean";
                }
                continue;
            }
            ++digitsOnCan;
            hands::HandVector further = h, next = h;
            for (int j = 4 * d; j < 4 * d + 4; ++j) {
                further[j] += past * double(experiments::kGraspClosingSteps) * step[j];
                next[j] = further[j] + step[j];
            }
            for (int j = 4 * d; j < 4 * d + 4; ++j) EXPECT_NEAR(actual[j], hand.clamp(further)[j], 1e-9);
            hands::HandVector closer = actual;
            for (int j = 4 * d; j < 4 * d + 4; ++j) closer[j] = hand.clamp(next)[j];
            Eigen::VectorXd touching = g.q;
            hand.toRobot(closer, touching);
            const auto report = context.check(touching);
            EXPECT_TRUE(std::any_of(report.pairs.begin(), report.pairs.end(), [](const auto& p) {
                return p.first == "soda_can" || p.second == "soda_can";
            })) << "digit " << d << " of goal " << k << " one step further does not touch the can";
        }
    }
    // the bundled scene leaves every family's grasp room, and the fingers of most grasps reach the can
    EXPECT_EQ(valid, int(r.goals.size()));
    EXPECT_GE(digitsOnCan, 6);
}

// proper: goal k's tree steers along its family's grasp synergies; mismatched along the next family's
TEST(HandArmStudy, MismatchedGuidanceIsACyclicDerangementOfTheFamilies)
{
    const auto scene = handArmScene();
    const auto planners = planning::PlannerRegistry::withOmplPlanners();
    auto options = smallStudy();
    options.runs = 1;
    const auto r = experiments::runHandArmStudy(*scene, planners, options);
    const auto proper = experiments::handArmGuidance(r.synergies, r.mapping, r.goals, false);
    const auto mismatched = experiments::handArmGuidance(r.synergies, r.mapping, r.goals, true);
    const int families = int(r.synergies.families.size());
    size_t k = 0;
    for (const auto& g : r.goals) {
        if (!g.valid) continue;
        ASSERT_LT(k, proper->goals.size());
        // each box's centre has its own q (the mismatched family's q differs: ThreadSanitizer saw
        // the proper box's centre read past its end by the mismatched box)
        const auto centre = [](const synergy::SubspaceBox& box) { return Eigen::VectorXd::Zero(box.dimension()).eval(); };
        EXPECT_TRUE(proper->goals[k]->lift(centre(*proper->goals[k])).isApprox(r.synergies.families[size_t(g.family)].mean));
        EXPECT_TRUE(mismatched->goals[k]->lift(centre(*mismatched->goals[k]))
                        .isApprox(r.synergies.families[size_t((g.family + 1) % families)].mean));
        ++k;
    }
    EXPECT_EQ(k, proper->goals.size());
    EXPECT_EQ(proper->handCoordinates, r.mapping.handColumns);
}

// the three cases over the same seeds: every run solved, its goal one of the valid ones, the
// figures the summary reports consistent with the runs
// the ablation's cases follow the three on the same goals and seeds; each valid goal's straight
// segment from the start is measured
TEST(HandArmStudy, AblationAddsTheUnguidedAndUniformSamplingCases)
{
    const auto scene = handArmScene();
    const auto planners = planning::PlannerRegistry::withOmplPlanners();
    auto options = smallStudy();
    options.ablation = true;
    const auto r = experiments::runHandArmStudy(*scene, planners, options);
    ASSERT_EQ(r.cases.size(), experiments::kHandArmCases.size() + experiments::kHandArmAblationCases.size());
    for (size_t c = 0; c < experiments::kHandArmAblationCases.size(); ++c) {
        const auto& cs = r.cases[experiments::kHandArmCases.size() + c];
        EXPECT_EQ(cs.name, experiments::kHandArmAblationCases[c]);
        EXPECT_EQ(cs.planner, "SynergyRRTConnect");
        EXPECT_EQ(cs.solved, 2) << cs.name;
        ASSERT_EQ(cs.records.size(), 2u);
        EXPECT_EQ(cs.records[0].value("seed", 0), 1);
        EXPECT_EQ(cs.records[1].value("seed", 0), 2);
    }
    for (const auto& g : r.goals) {
        if (!g.valid) continue;
        EXPECT_NEAR(g.straightLength, (g.q - r.start).cwiseAbs().sum(), 1e-9);
    }
}

// the tall-boxes variant: every family's goal is valid, and on the way from the start to some
// goal a finger is the first thing to meet an obstacle
TEST(HandArmStudy, TallBoxesPutTheFingersInTheWay)
{
    const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/hand_arm/tall_boxes.yaml");
    const auto planners = planning::PlannerRegistry::withOmplPlanners();
    auto options = smallStudy();
    options.runs = 1;
    const auto r = experiments::runHandArmStudy(*scene, planners, options);
    int fingers = 0;
    for (const auto& g : r.goals) {
        EXPECT_TRUE(g.valid) << g.why;
        if (g.straightBlocked.find("/link_") != std::string::npos) ++fingers;
    }
    EXPECT_GE(fingers, 1);
    for (const auto& c : r.cases) EXPECT_EQ(c.solved, 1) << c.name;
}

TEST(HandArmStudy, RunsTheThreeCasesOnTheSameGoals)
{
    const auto scene = handArmScene();
    const auto planners = planning::PlannerRegistry::withOmplPlanners();
    const auto r = experiments::runHandArmStudy(*scene, planners, smallStudy());
    ASSERT_EQ(r.cases.size(), 3u);
    // the hand-only Q_P partition: the hand's 16 joints, of the 22 the study's is over
    ASSERT_EQ(r.handPartition.jointNames.size(), 16u);
    EXPECT_EQ(r.partition.jointNames.size(), 22u);
    for (int column : r.mapping.handColumns)
        EXPECT_NE(std::find(r.handPartition.jointNames.begin(), r.handPartition.jointNames.end(), r.mapping.joints.jointNames[size_t(column)]),
                  r.handPartition.jointNames.end());
    // the same velocities as the 22-D partition's, restricted to the hand: the roots agree on the
    // hand's columns (samples, box and mean velocity)
    ASSERT_EQ(r.partition.jointNames, r.mapping.joints.jointNames);
    const auto &root = r.partition.nodes.at(0), &handRoot = r.handPartition.nodes.at(0);
    EXPECT_EQ(handRoot.samples, root.samples);
    for (size_t j = 0; j < r.mapping.handColumns.size(); ++j) {
        const Eigen::Index c = r.mapping.handColumns[j], h = Eigen::Index(j);
        EXPECT_EQ(r.handPartition.jointNames[j], r.partition.jointNames[size_t(c)]);
        EXPECT_NEAR(handRoot.mean[h], root.mean[c], 1e-12) << j;
        EXPECT_NEAR(handRoot.lower[h], root.lower[c], 1e-12) << j;
        EXPECT_NEAR(handRoot.upper[h], root.upper[c], 1e-12) << j;
    }
    for (size_t c = 0; c < 3; ++c) {
        const auto& cs = r.cases[c];
        EXPECT_EQ(cs.name, experiments::kHandArmCases[c]);
        EXPECT_EQ(cs.planner, c == 0 ? "RRTConnect" : "SynergyRRTConnect");
        EXPECT_EQ(cs.runs, 2);
        EXPECT_EQ(cs.solved, 2) << cs.name;
        EXPECT_DOUBLE_EQ(cs.successRate, 1.0);
        ASSERT_EQ(cs.records.size(), 2u);
        int reached = 0;
        for (const auto& record : cs.records) {
            const int goal = record.value("goal_index", -1);
            ASSERT_GE(goal, 0);
            ASSERT_LT(size_t(goal), r.goals.size());
            EXPECT_TRUE(r.goals[size_t(goal)].valid);
            EXPECT_GT(record.value("length_rad", 0.0), 0.0);
            // every path here moves the hand (from rest to a grasp): its hand-only Q_P is there
            ASSERT_TRUE(record.contains("human_likeness_hand")) << cs.name;
            EXPECT_GT(record["human_likeness_hand"].get<double>(), 0.0);
            EXPECT_LE(record["human_likeness_hand"].get<double>(), 1.0);
        }
        for (int n : cs.goalsReached) reached += n;
        EXPECT_EQ(reached, 2);
        EXPECT_GT(cs.iterations.median, 0.0);
        EXPECT_GT(cs.checks.median, cs.iterations.median);
        EXPECT_GT(cs.humanLikeness.median, 0.0);
        EXPECT_LE(cs.humanLikeness.median, 1.0);
        EXPECT_GT(cs.handLikeness.median, 0.0);
        EXPECT_NE(cs.handLikeness.median, cs.humanLikeness.median);  // another partition, over other joints
    }
}

}  // namespace
