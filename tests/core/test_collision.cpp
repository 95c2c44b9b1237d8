// Tests of core/collision on the dual-arm scene: which pairs are checked, collision and
// distance queries, check counting, and one context per thread.

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"

#include "bench/bench_scenes.h"

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace sinergia {
namespace {

using collision::CollisionContext;
using collision::CollisionWorld;
using collision::ExclusionReason;

const std::string kDualArm = std::string(SINERGIA_SOURCE_DIR) + "/scenes/dual_arm/scene.yaml";

/// The dual-arm scene and its collision world, loaded once for the whole file.
class DualArm : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        s_scene = scene::loadScene(kDualArm);
        s_world = std::make_unique<CollisionWorld>(s_scene);
    }
    static void TearDownTestSuite()
    {
        s_world.reset();
        s_scene.reset();
    }

    static const scene::Scene& sceneRef() { return *s_scene; }
    static const CollisionWorld& world() { return *s_world; }

    static Eigen::VectorXd named(const std::string& name)
    {
        auto q = s_scene->namedConfiguration(name);
        EXPECT_TRUE(q.has_value()) << name;
        return q.value_or(Eigen::VectorXd::Zero(s_scene->dofCount()));
    }

    /// Body index of robot/link, failing the test when absent.
    static int body(const std::string& robot, const std::string& link)
    {
        const int r = s_scene->robotIndex(robot);
        const int l = r >= 0 ? s_scene->robots()[r].model->linkIndex(link) : -1;
        const int b = l >= 0 ? s_world->bodyOfLink(r, l) : -1;
        EXPECT_GE(b, 0) << robot << "/" << link;
        return b;
    }

    /// Body index of an obstacle or object by name.
    static int body(const std::string& name)
    {
        const auto& bodies = s_world->bodies();
        for (size_t i = 0; i < bodies.size(); ++i)
            if (bodies[i].name == name) return static_cast<int>(i);
        ADD_FAILURE() << "no body " << name;
        return -1;
    }

    /// Configurations for property tests: the named ones and seeded random ones within limits.
    static std::vector<Eigen::VectorXd> sampleConfigurations(int randomCount, unsigned seed)
    {
        std::vector<Eigen::VectorXd> configurations;
        for (const auto& [name, q] : s_scene->namedConfigurations()) configurations.push_back(q);
        std::mt19937 rng(seed);
        for (int i = 0; i < randomCount; ++i) {
            Eigen::VectorXd q(s_scene->dofCount());
            for (int j = 0; j < q.size(); ++j)
                q[j] = std::uniform_real_distribution<double>(s_scene->lowerLimits()[j], s_scene->upperLimits()[j])(rng);
            configurations.push_back(q);
        }
        return configurations;
    }

    static bool isBodyName(const std::string& name)
    {
        for (const auto& b : s_world->bodies())
            if (b.name == name) return true;
        return false;
    }

private:
    static inline std::shared_ptr<const scene::Scene> s_scene;
    static inline std::unique_ptr<CollisionWorld> s_world;
};

bool involves(const collision::CollisionReport& report, const std::string& name)
{
    for (const auto& [a, b] : report.pairs)
        if (a == name || b == name) return true;
    return false;
}

bool hasPair(const collision::CollisionReport& report, const std::string& x, const std::string& y)
{
    for (const auto& [a, b] : report.pairs)
        if ((a == x && b == y) || (a == y && b == x)) return true;
    return false;
}

/// Colliding pairs as a sorted set of sorted name pairs (the order FCL reports is free).
std::set<std::pair<std::string, std::string>> pairSet(const collision::CollisionReport& report)
{
    std::set<std::pair<std::string, std::string>> pairs;
    for (auto [a, b] : report.pairs) pairs.insert(a < b ? std::pair{a, b} : std::pair{b, a});
    return pairs;
}

// Every named configuration of the scene is collision-free.
TEST_F(DualArm, NamedConfigurationsAreFree)
{
    CollisionContext context(world());
    for (const auto& [name, q] : sceneRef().namedConfigurations()) {
        const collision::CollisionReport report = context.check(q);
        EXPECT_FALSE(report.inCollision) << name;
        EXPECT_TRUE(report.pairs.empty()) << name << ": first pair " << report.pairs.front().first << " - "
                                          << report.pairs.front().second;
        EXPECT_FALSE(context.inCollision(q)) << name;
    }
}

// All joints at zero: the arms hang into the torso.
TEST_F(DualArm, ZeroConfigurationHitsTorso)
{
    CollisionContext context(world());
    const collision::CollisionReport report = context.check(Eigen::VectorXd::Zero(12));
    EXPECT_TRUE(report.inCollision);
    EXPECT_TRUE(involves(report, "torso"));
    EXPECT_TRUE(context.inCollision(Eigen::VectorXd::Zero(12)));
}

// Home with the left elbow opened from -2.51 to -2.0 rad drives the left hand down into
// the table (found by a scan; the shoulder lift alone only grazes the table between
// -0.92 and -0.88 rad). Every reported pair is a real, checked pair of bodies, reported once.
TEST_F(DualArm, LeftHandIntoTable)
{
    CollisionContext context(world());
    Eigen::VectorXd q = named("home");
    q[2] = -2.0;  // left/elbow_joint
    ASSERT_EQ(sceneRef().jointNames()[2], "left/elbow_joint");
    const collision::CollisionReport report = context.check(q);
    ASSERT_TRUE(report.inCollision);
    EXPECT_TRUE(hasPair(report, "left/palm", "table") || hasPair(report, "left/fingers", "table"));
    EXPECT_TRUE(context.inCollision(q));
    const auto& bodies = world().bodies();
    for (const auto& [a, b] : report.pairs) {
        EXPECT_TRUE(isBodyName(a)) << a;
        EXPECT_TRUE(isBodyName(b)) << b;
        int ia = -1, ib = -1;
        for (size_t i = 0; i < bodies.size(); ++i) {
            if (bodies[i].name == a) ia = static_cast<int>(i);
            if (bodies[i].name == b) ib = static_cast<int>(i);
        }
        if (ia >= 0 && ib >= 0) {
            EXPECT_TRUE(world().checked(ia, ib)) << a << " - " << b;
        }
    }
    EXPECT_EQ(pairSet(report).size(), report.pairs.size()) << "a pair reported twice";
    // the right arm is untouched: none of its links collide
    EXPECT_FALSE(involves(report, "right/palm"));
}

// Pair exclusions: adjacent links, rigid groups (including everything fixed to the world),
// and pairs that are checked.
TEST_F(DualArm, Exclusions)
{
    const int shoulder = body("left", "shoulder_link");
    const int upperArm = body("left", "upper_arm_link");
    const int base = body("left", "base_link");
    EXPECT_EQ(world().exclusion(shoulder, upperArm), ExclusionReason::Adjacent);
    EXPECT_EQ(world().exclusion(upperArm, shoulder), ExclusionReason::Adjacent);
    EXPECT_EQ(world().exclusion(base, shoulder), ExclusionReason::Adjacent);
    EXPECT_EQ(world().exclusion(base, upperArm), ExclusionReason::None);
    // wrist_3 -> flange -> tool0 -> palm -> fingers are fixed joints: one rigid group
    EXPECT_EQ(world().exclusion(body("left", "wrist_3_link"), body("left", "palm")), ExclusionReason::RigidlyConnected);
    EXPECT_EQ(world().exclusion(body("left", "palm"), body("left", "fingers")), ExclusionReason::RigidlyConnected);
    // wrist_2 is adjacent to the whole wrist_3 group
    EXPECT_EQ(world().exclusion(body("left", "wrist_2_link"), body("left", "palm")), ExclusionReason::Adjacent);
    EXPECT_EQ(world().exclusion(body("left", "wrist_1_link"), body("left", "palm")), ExclusionReason::None);
    // fixed to the world
    EXPECT_EQ(world().exclusion(base, body("torso")), ExclusionReason::RigidlyConnected);
    EXPECT_EQ(world().exclusion(base, body("right", "base_link")), ExclusionReason::RigidlyConnected);
    EXPECT_EQ(world().exclusion(body("table"), body("cube")), ExclusionReason::RigidlyConnected);
    EXPECT_EQ(world().exclusion(body("bottle"), body("cap")), ExclusionReason::RigidlyConnected);
    // across the arms and against the environment
    EXPECT_EQ(world().exclusion(body("left", "palm"), body("right", "palm")), ExclusionReason::None);
    EXPECT_TRUE(world().checked(body("right", "palm"), body("left", "palm")));
    EXPECT_TRUE(world().checked(body("left", "shoulder_link"), body("right", "shoulder_link")));
    EXPECT_TRUE(world().checked(body("left", "fingers"), body("table")));
    EXPECT_TRUE(world().checked(body("right", "base_link"), body("left", "fingers")));
    // a body is never checked against itself; the matrix is symmetric
    const int n = static_cast<int>(world().bodies().size());
    int checked = 0;
    for (int a = 0; a < n; ++a) {
        EXPECT_EQ(world().exclusion(a, a), ExclusionReason::RigidlyConnected);
        for (int b = 0; b < n; ++b) {
            EXPECT_EQ(world().exclusion(a, b), world().exclusion(b, a));
            if (a < b && world().checked(a, b)) ++checked;
        }
    }
    EXPECT_EQ(world().checkedPairCount(), checked);
    // links without collision geometry have no body
    const int left = sceneRef().robotIndex("left");
    EXPECT_EQ(world().bodyOfLink(left, sceneRef().robots()[left].model->linkIndex("tool0")), -1);
}

// Pairs the scene allows are excluded as AllowedByScene; a robot name stands for all its
// links; an unknown name is an InputError.
TEST_F(DualArm, AllowedCollisions)
{
    scene::Scene::Description d;
    d.name = "allowed";
    d.sourcePath = "allowed.yaml";
    d.robots = sceneRef().robots();
    d.obstacles = sceneRef().obstacles();
    d.allowedCollisions = {{"left/palm", "right/palm"}, {"right", "table"}};
    CollisionWorld allowed(std::make_shared<const scene::Scene>(d));
    auto index = [&](const std::string& name) {
        for (size_t i = 0; i < allowed.bodies().size(); ++i)
            if (allowed.bodies()[i].name == name) return static_cast<int>(i);
        return -1;
    };
    EXPECT_EQ(allowed.exclusion(index("left/palm"), index("right/palm")), ExclusionReason::AllowedByScene);
    EXPECT_EQ(allowed.exclusion(index("right/fingers"), index("table")), ExclusionReason::AllowedByScene);
    EXPECT_EQ(allowed.exclusion(index("right/upper_arm_link"), index("table")), ExclusionReason::AllowedByScene);
    // already excluded pairs keep their reason
    EXPECT_EQ(allowed.exclusion(index("right/base_link"), index("table")), ExclusionReason::RigidlyConnected);
    EXPECT_EQ(allowed.exclusion(index("left/fingers"), index("table")), ExclusionReason::None);

    d.allowedCollisions = {{"left/palm", "no_such_body"}};
    try {
        CollisionWorld bad(std::make_shared<const scene::Scene>(d));
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "allowed_collisions");
        EXPECT_EQ(e.file(), "allowed.yaml");
        EXPECT_NE(e.message().find("no_such_body"), std::string::npos) << e.what();
    }
}

// minimumDistance is positive for a free configuration and 0 for a colliding one, and
// names a checked pair of bodies.
TEST_F(DualArm, MinimumDistance)
{
    CollisionContext context(world());
    const collision::DistanceReport home = context.minimumDistance(named("home"));
    EXPECT_GT(home.distance, 0.0);
    EXPECT_LT(home.distance, 0.5);
    EXPECT_TRUE(isBodyName(home.first)) << home.first;
    EXPECT_TRUE(isBodyName(home.second)) << home.second;

    const collision::DistanceReport zero = context.minimumDistance(Eigen::VectorXd::Zero(12));
    EXPECT_EQ(zero.distance, 0.0);
    // the pair named is one of the colliding pairs
    EXPECT_TRUE(hasPair(context.check(Eigen::VectorXd::Zero(12)), zero.first, zero.second))
        << zero.first << " - " << zero.second;

    Eigen::VectorXd table = named("home");
    table[2] = -2.0;
    EXPECT_EQ(context.minimumDistance(table).distance, 0.0);
}

/// The smallest distance over every checked pair, by FCL on each pair of parts: the
/// reference for minimumDistance. Uses the link poses of the context's last query.
double bruteForceDistance(const CollisionWorld& world, const CollisionContext& context, std::string& first,
                          std::string& second)
{
    const auto& bodies = world.bodies();
    auto pose = [&](int b) {
        return bodies[b].robot >= 0 ? context.linkPoses(bodies[b].robot)[bodies[b].link] : Eigen::Isometry3d::Identity();
    };
    double best = std::numeric_limits<double>::infinity();
    for (int a = 0; a < static_cast<int>(bodies.size()); ++a) {
        for (int b = a + 1; b < static_cast<int>(bodies.size()); ++b) {
            if (!world.checked(a, b)) continue;
            for (const auto& pa : bodies[a].parts) {
                for (const auto& pb : bodies[b].parts) {
                    // the most accurate solver FCL has, tight tolerance
                    fcl::DistanceRequestd request;
                    request.gjk_solver_type = fcl::GST_INDEP;
                    request.distance_tolerance = 1e-9;
                    fcl::DistanceResultd result;
                    fcl::distance(pa.distanceGeometry.get(), fcl::Transform3d(pose(a) * pa.offset),
                                  pb.distanceGeometry.get(), fcl::Transform3d(pose(b) * pb.offset), request, result);
                    if (std::max(0.0, result.min_distance) < best) {
                        best = std::max(0.0, result.min_distance);
                        first = bodies[a].name;
                        second = bodies[b].name;
                    }
                }
            }
        }
    }
    return best;
}

/// Configurations for the distance tests: the named ones, then seeded perturbations of them
/// within the limits.
std::vector<Eigen::VectorXd> nearNamedConfigurations(const scene::Scene& scene, int count)
{
    std::vector<Eigen::VectorXd> configurations;
    const auto& named = scene.namedConfigurations();
    for (const auto& [name, q] : named) configurations.push_back(q);
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 0.3);
    for (int i = 0; i < count; ++i) {
        Eigen::VectorXd q = named[i % named.size()].second;
        for (int j = 0; j < q.size(); ++j) q[j] += noise(rng);
        configurations.push_back(q.cwiseMax(scene.lowerLimits()).cwiseMin(scene.upperLimits()));
    }
    return configurations;
}

// minimumDistance never reports less than the true minimum over the checked pairs (FCL on
// every pair of parts), and the pair it names is at the distance it reports.
TEST_F(DualArm, MinimumDistanceNeverBelowBruteForce)
{
    CollisionContext context(world());
    int free = 0;
    const auto configurations = nearNamedConfigurations(sceneRef(), 300);
    for (size_t i = 0; i < configurations.size(); ++i) {
        const collision::DistanceReport report = context.minimumDistance(configurations[i]);
        if (report.distance == 0.0) {
            EXPECT_TRUE(context.check(configurations[i]).inCollision) << "sample " << i;
            continue;
        }
        ++free;
        std::string a, b;
        const double expected = bruteForceDistance(world(), context, a, b);
        EXPECT_GE(report.distance, expected - 1e-4) << "sample " << i;
        EXPECT_TRUE(world().checked(body(report.first), body(report.second)))
            << report.first << " - " << report.second;
    }
    EXPECT_GT(free, 50);
}

// minimumDistance equals the brute-force minimum over the checked pairs.
TEST_F(DualArm, MinimumDistanceMatchesBruteForce)
{
    CollisionContext context(world());
    const auto configurations = nearNamedConfigurations(sceneRef(), 300);
    for (size_t i = 0; i < configurations.size(); ++i) {
        const collision::DistanceReport report = context.minimumDistance(configurations[i]);
        if (report.distance == 0.0) continue;
        std::string a, b;
        const double expected = bruteForceDistance(world(), context, a, b);
        EXPECT_NEAR(report.distance, expected, 1e-4) << "sample " << i << ": reported " << report.first << " - "
                                                     << report.second << ", nearest " << a << " - " << b;
    }
}

// checkCount counts every query of a configuration (inCollision, check, minimumDistance)
// and resets.
TEST_F(DualArm, CheckCount)
{
    CollisionContext context(world());
    EXPECT_EQ(context.checkCount(), 0u);
    const Eigen::VectorXd home = named("home");
    context.inCollision(home);
    EXPECT_EQ(context.checkCount(), 1u);
    context.check(home);
    EXPECT_EQ(context.checkCount(), 2u);
    context.minimumDistance(home);
    EXPECT_EQ(context.checkCount(), 3u);
    for (int i = 0; i < 10; ++i) context.inCollision(Eigen::VectorXd::Zero(12));
    EXPECT_EQ(context.checkCount(), 13u);
    context.resetCheckCount();
    EXPECT_EQ(context.checkCount(), 0u);
}

// inCollision (stops at the first contact) agrees with the full check.
TEST_F(DualArm, InCollisionAgreesWithCheck)
{
    CollisionContext context(world());
    int colliding = 0;
    const auto configurations = sampleConfigurations(300, 3);
    for (size_t i = 0; i < configurations.size(); ++i) {
        const collision::CollisionReport report = context.check(configurations[i]);
        EXPECT_EQ(context.inCollision(configurations[i]), report.inCollision) << "sample " << i;
        EXPECT_EQ(report.inCollision, !report.pairs.empty()) << "sample " << i;
        colliding += report.inCollision ? 1 : 0;
    }
    // random configurations of two arms this close mostly collide; the named ones do not
    EXPECT_GT(colliding, 0);
    EXPECT_LT(colliding, static_cast<int>(configurations.size()));
}

// Link poses after a query are the forward kinematics of that configuration.
TEST_F(DualArm, LinkPosesFollowQueries)
{
    CollisionContext context(world());
    const Eigen::VectorXd home = named("home");
    context.check(home);
    const int right = sceneRef().robotIndex("right");
    const auto& robot = sceneRef().robots()[right];
    const int root = 0;
    EXPECT_TRUE(context.linkPoses(right)[root].isApprox(robot.base, 1e-12));
    const std::vector<Eigen::Isometry3d> before = context.linkPoses(right);
    Eigen::VectorXd moved = home;
    moved[6] += 0.1;  // right shoulder pan
    context.check(moved);
    const int wrist = robot.model->linkIndex("wrist_3_link");
    EXPECT_FALSE(context.linkPoses(right)[wrist].isApprox(before[wrist], 1e-6));
    EXPECT_TRUE(context.linkPoses(right)[root].isApprox(before[root], 1e-12));
}

/// What a context answers for one configuration.
struct Answer {
    bool inCollision = false;
    std::set<std::pair<std::string, std::string>> pairs;
    double distance = 0.0;
};

/// Same answers; distances within `tolerance` (FCL's GJK differs by ~1e-6 m with the order
/// in which the broadphase hands it a pair, and that order depends on the tree's history).
bool sameAnswer(const Answer& a, const Answer& b, double tolerance)
{
    return a.inCollision == b.inCollision && a.pairs == b.pairs && std::abs(a.distance - b.distance) <= tolerance;
}

Answer answer(CollisionContext& context, const Eigen::VectorXd& q, bool withDistance)
{
    Answer a;
    a.inCollision = context.inCollision(q);
    a.pairs = pairSet(context.check(q));
    if (withDistance) a.distance = context.minimumDistance(q).distance;
    return a;
}

// Two contexts on two threads, sharing one world, answer as one context on one thread
// (the first thread walks the configurations in the reference's order, the second in
// reverse).
TEST_F(DualArm, ContextsOnTwoThreadsAgreeWithOneThread)
{
    const auto configurations = sampleConfigurations(400, 21);
    auto withDistance = [](size_t i) { return i % 4 == 0; };
    std::vector<Answer> reference(configurations.size());
    {
        CollisionContext context(world());
        for (size_t i = 0; i < configurations.size(); ++i)
            reference[i] = answer(context, configurations[i], withDistance(i));
    }

    std::vector<Answer> forward(configurations.size()), backward(configurations.size());
    std::thread first([&] {
        CollisionContext context(world());
        for (size_t i = 0; i < configurations.size(); ++i)
            forward[i] = answer(context, configurations[i], withDistance(i));
    });
    std::thread second([&] {
        CollisionContext context(world());
        for (size_t k = configurations.size(); k-- > 0;)
            backward[k] = answer(context, configurations[k], withDistance(k));
    });
    first.join();
    second.join();

    for (size_t i = 0; i < configurations.size(); ++i) {
        // same order as the reference: bit-identical; the reverse order: same up to GJK noise
        EXPECT_TRUE(sameAnswer(forward[i], reference[i], 0.0)) << "configuration " << i << " (first thread)";
        EXPECT_TRUE(sameAnswer(backward[i], reference[i], 1e-5)) << "configuration " << i << " (second thread)";
    }
}

}  // namespace
}  // namespace sinergia

namespace sinergia {
namespace {

/// Seeded configurations of a scene: half uniform within the limits (mostly in contact), half
/// the named configurations moved by a few tenths of a radian (mostly free, near contact).
std::vector<Eigen::VectorXd> seededConfigurations(const scene::Scene& scene, int count, unsigned seed)
{
    std::mt19937 rng(seed);
    std::vector<Eigen::VectorXd> named;
    for (const auto& [name, q] : scene.namedConfigurations()) named.push_back(q);
    std::vector<Eigen::VectorXd> qs;
    for (int k = 0; k < count; ++k) {
        Eigen::VectorXd q(scene.dofCount());
        const bool near = k % 2 == 1 && !named.empty();
        const Eigen::VectorXd& centre = named.empty() ? q : named[size_t(k / 2) % named.size()];
        for (int i = 0; i < scene.dofCount(); ++i) {
            const double lo = scene.lowerLimits()[i], hi = scene.upperLimits()[i];
            q[i] = near ? std::clamp(centre[i] + std::normal_distribution<double>(0.0, 0.3)(rng), lo, hi)
                        : std::uniform_real_distribution<double>(lo, hi)(rng);
        }
        qs.push_back(q);
    }
    return qs;
}

// the hierarchy (the default search) against the listed pairs: the same answer and the same
// colliding pairs, each reported once, on free, near-contact and deep-contact configurations
TEST(PairSearches, HierarchyMatchesPairList)
{
    // and the real UR5 meshes (OBB hierarchies) in the dual-arm mount, when shared/data is there
    std::vector<std::pair<std::string, int>> scenes;
    for (const char* name : {"dual_arm_hands", "hand_arm", "dual_arm"})
        scenes.emplace_back(std::string(SINERGIA_SOURCE_DIR) + "/scenes/" + name + "/scene.yaml", 6000);
    if (const std::string meshes = bench::meshScene(); !meshes.empty()) scenes.emplace_back(meshes, 1500);
    for (const auto& [path, count] : scenes) {
        SCOPED_TRACE(path);
        auto scene = scene::loadScene(path);
        CollisionWorld world(scene);
        CollisionContext listed(world, collision::PairSearch::PairList);
        CollisionContext tree(world);
        CollisionContext treeFirst(world, collision::PairSearch::Hierarchy);
        // and each configuration again with the first robot where it was: the other robot moves alone
        std::vector<Eigen::VectorXd> qs;
        const int firstDofs = scene->robots().front().model->dofCount();
        for (const auto& q : seededConfigurations(*scene, count, 17)) {
            if (!qs.empty() && scene->robots().size() > 1) {
                Eigen::VectorXd moved = q;
                moved.head(firstDofs) = qs.back().head(firstDofs);
                qs.push_back(moved);
            }
            qs.push_back(q);
        }
        int free = 0, colliding = 0;
        for (const auto& q : qs) {
            const auto expected = listed.check(q);
            const auto found = tree.check(q);
            ASSERT_EQ(found.inCollision, expected.inCollision);
            ASSERT_EQ(found.pairs.size(), pairSet(found).size()) << "a pair reported twice";
            ASSERT_EQ(pairSet(found), pairSet(expected));
            // stop-at-first in a row: the last contact's pair is tried first
            ASSERT_EQ(treeFirst.inCollision(q), expected.inCollision);
            ASSERT_EQ(listed.inCollision(q), expected.inCollision);
            (expected.inCollision ? colliding : free) += 1;
        }
        EXPECT_GT(free, count / 6);
        EXPECT_GT(colliding, count / 6);
    }
}

}  // namespace
}  // namespace sinergia
