// The Allegro hand written here (scripts/generate_ur5_allegro_urdf.py) against the public
// description, and the scenes with hands.

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/hands/allegro_hand.h"
#include "core/model/kinematics.h"
#include "core/model/urdf_loader.h"
#include "core/scene/scene_loader.h"

#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <random>

namespace {
using namespace sinergia;

const std::string kRobots = SINERGIA_SOURCE_DIR "/scenes/robots/";

hands::HandVector randomHand(const hands::AllegroHand& hand, std::mt19937& rng)
{
    hands::HandVector h;
    for (int j = 0; j < hands::kHandJoints; ++j)
        h[j] = hand.lower()[j] + (hand.upper()[j] - hand.lower()[j]) * std::uniform_real_distribution<double>(0, 1)(rng);
    return h;
}

void compareWithDescription(const std::string& side)
{
    const std::string real = test::sharedData("allegro/allegro_hand_" + side + "_relpath.urdf");
    SINERGIA_REQUIRE_SHARED(real);
    const auto ours = model::loadUrdf(kRobots + "ur5_allegro_" + side + ".urdf");
    const auto theirs = model::loadUrdf(real);
    const hands::AllegroHand a(*ours, "palm"), b(*theirs, "base_link");
    for (int j = 0; j < hands::kHandJoints; ++j) {
        EXPECT_DOUBLE_EQ(a.lower()[j], b.lower()[j]) << side << " joint " << j;
        EXPECT_DOUBLE_EQ(a.upper()[j], b.upper()[j]) << side << " joint " << j;
    }
    std::mt19937 rng(14);
    for (int trial = 0; trial < 200; ++trial) {
        const hands::HandVector h = randomHand(a, rng);
        const auto ta = a.fingertips(h), tb = b.fingertips(h);
        for (int d = 0; d < hands::kDigits; ++d)
            EXPECT_LT((ta[size_t(d)] - tb[size_t(d)]).norm(), 1e-9) << side << " " << hands::digitName(d) << " trial " << trial;
        for (int j = 0; j < hands::kHandJoints; ++j)
            EXPECT_LT((a.axisInPalm(h, j) - b.axisInPalm(h, j)).norm(), 1e-9) << side << " joint " << j;
    }
    // the finger chain inside the whole robot: the palm's fingertips from full FK agree
    Eigen::VectorXd q = Eigen::VectorXd::Zero(ours->dofCount());
    const hands::HandVector h = randomHand(a, rng);
    a.toRobot(h, q);
    std::vector<Eigen::Isometry3d> poses;
    model::computeLinkPoses(*ours, Eigen::Isometry3d::Identity(), q.data(), poses);
    for (int d = 0; d < hands::kDigits; ++d) {
        const Eigen::Vector3d tip = (poses[size_t(a.palmLink())].inverse() * poses[size_t(a.tipLink(d))]).translation();
        EXPECT_LT((tip - a.fingertips(h)[size_t(d)]).norm(), 1e-12);
    }
}

TEST(AllegroModel, RightHandMatchesThePublicDescription) { compareWithDescription("right"); }
TEST(AllegroModel, LeftHandMatchesThePublicDescription) { compareWithDescription("left"); }

TEST(AllegroModel, ArmAndHandHave22JointsAndCapsules)
{
    const auto robot = model::loadUrdf(kRobots + "ur5_allegro_right.urdf");
    EXPECT_EQ(robot->dofCount(), 22);
    int capsules = 0;
    for (const auto& link : robot->links())
        for (const auto& s : link.collisions) capsules += s.shape.kind == geometry::ShapeKind::Capsule;
    EXPECT_EQ(capsules, 11);  // three phalanges per finger, two on the thumb
    // the palm sits on the flange: 0.095 m from tool0 along its z
    Eigen::VectorXd q = Eigen::VectorXd::Zero(22);
    const hands::AllegroHand hand(*robot);
    hand.toRobot(hand.clamp(hands::HandVector::Zero()), q);
    std::vector<Eigen::Isometry3d> poses;
    model::computeLinkPoses(*robot, Eigen::Isometry3d::Identity(), q.data(), poses);
    const Eigen::Isometry3d toolToPalm = poses[size_t(robot->linkIndex("tool0"))].inverse() * poses[size_t(hand.palmLink())];
    EXPECT_NEAR(toolToPalm.translation().z(), 0.095, 1e-12);
}

TEST(HandScenes, HomeIsCollisionFree)
{
    for (const std::string name : {"hand_arm", "dual_arm_hands"}) {
        const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/" + name + "/scene.yaml");
        EXPECT_EQ(scene->dofCount(), name == "hand_arm" ? 22 : 44);
        const collision::CollisionWorld world(scene);
        collision::CollisionContext context(world);
        const auto report = context.check(*scene->namedConfiguration("home"));
        std::string pairs;
        for (const auto& [a, b] : report.pairs) pairs += a + " - " + b + "; ";
        EXPECT_FALSE(report.inCollision) << name << ": " << pairs;
    }
}

}  // namespace

namespace {
// The hand's own links collide rarely over random postures (the fingers can touch each other and
// the palm when curled, as the real hand's); the pairs that always touch are allowed in the scenes.
TEST(HandScenes, RandomHandPosturesRarelySelfCollide)
{
    const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/hand_arm/scene.yaml");
    const collision::CollisionWorld world(scene);
    collision::CollisionContext context(world);
    const hands::AllegroHand hand(*scene->robots()[0].model);
    Eigen::VectorXd q = *scene->namedConfiguration("home");
    std::mt19937 rng(3);
    std::map<std::string, int> pairs;
    int colliding = 0;
    const int trials = 2000;
    for (int t = 0; t < trials; ++t) {
        hand.toRobot(randomHand(hand, rng), q);
        const auto report = context.check(q);
        colliding += report.inCollision;
        for (const auto& [a, b] : report.pairs) ++pairs[a + " - " + b];
    }
    for (const auto& [name, count] : pairs) std::cout << name << ": " << count << "\n";
    std::cout << "tcp " << context.linkPoses(0)[size_t(scene->robots()[0].model->linkIndex("tcp"))].translation().transpose() << "\n";
    EXPECT_LT(colliding, trials / 2);
}
}  // namespace

namespace {
// The listed-pairs search (hand clusters skipped by their boxes, capsules in closed form, the
// slab test of capsules against boxes) finds what FCL's broadphase and narrowphase find.
TEST(HandScenes, ListedPairsAgreeWithFclBroadphase)
{
    for (const std::string name : {"hand_arm", "dual_arm_hands"}) {
        const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/" + name + "/scene.yaml");
        const collision::CollisionWorld world(scene);
        collision::CollisionContext listed(world), broad(world, collision::PairSearch::Broadphase);
        std::mt19937 rng(11);
        const Eigen::VectorXd home = *scene->namedConfiguration("home");
        int colliding = 0;
        for (int t = 0; t < 1500; ++t) {
            Eigen::VectorXd q = home;
            // near home (hands in every posture, arms within 0.6 rad), where hands meet things
            for (int i = 0; i < scene->dofCount(); ++i) {
                const double lo = std::max(scene->lowerLimits()[i], home[i] - 0.6), hi = std::min(scene->upperLimits()[i], home[i] + 0.6);
                q[i] = lo + (hi - lo) * std::uniform_real_distribution<double>(0, 1)(rng);
            }
            auto a = listed.check(q).pairs, b = broad.check(q).pairs;
            for (auto* pairs : {&a, &b}) {
                for (auto& [x, y] : *pairs)
                    if (x > y) std::swap(x, y);
                std::sort(pairs->begin(), pairs->end());
            }
            ASSERT_EQ(a, b) << name << " configuration " << t;
            EXPECT_EQ(listed.inCollision(q), !b.empty());
            colliding += !b.empty();
        }
        EXPECT_GT(colliding, 100) << name;
        EXPECT_LT(colliding, 1400) << name;
    }
}
}  // namespace
