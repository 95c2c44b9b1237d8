// Tests of core/planning: the planner registry and its parameters, planMotion on the
// dual-arm scene (outcomes, metrics, reproducibility, time limits, cancelling, progress,
// simplification), path validation and path files.

#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/stop_token.h"
#include "core/planning/joint_path.h"
#include "core/planning/motion_planner.h"
#include "core/planning/ompl_setup.h"
#include "core/planning/path_io.h"
#include "core/planning/path_validator.h"
#include "core/planning/planner_registry.h"
#include "core/planning/planning_space.h"
#include "core/planning/synergy_field.h"
#include "core/synergy/velocity_partition.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>

namespace sinergia {
namespace {

namespace fs = std::filesystem;
using planning::PlanRequest;
using planning::PlanResult;
using planning::PlanStatus;

const std::string kDualArm = std::string(SINERGIA_SOURCE_DIR) + "/scenes/dual_arm/scene.yaml";

using test::TempDir;

std::string readFile(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The text form a declared parameter's default takes on a command line.
std::string defaultText(const planning::ParamDecl& decl)
{
    if (decl.type != planning::ParamType::Real) return std::to_string(static_cast<long long>(std::llround(decl.defaultValue)));
    std::ostringstream text;
    text.precision(17);
    text << decl.defaultValue;
    return text.str();
}

// The registry offers the planners Sinergia documents.
TEST(PlannerRegistry, HasTheDocumentedPlanners)
{
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    for (const char* name : {"RRTConnect", "RRT", "RRTstar", "PRM", "KPIECE1", "BiTRRT"}) {
        const planning::PlannerInfo* info = registry.find(name);
        ASSERT_NE(info, nullptr) << name;
        EXPECT_EQ(info->name, name);
        EXPECT_TRUE(static_cast<bool>(info->factory)) << name;
        EXPECT_FALSE(info->description.empty()) << name;
    }
    EXPECT_EQ(registry.find("NoSuchPlanner"), nullptr);
    EXPECT_EQ(registry.names().size(), registry.planners().size());
    auto copy = registry;
    EXPECT_THROW(copy.add(*registry.find("RRT")), std::logic_error);
}

// Every declared parameter of every planner is a parameter of the OMPL planner it builds
// (so setParam cannot silently miss), its default lies in its range, and the planner
// accepts the default in the text form planMotion passes.
TEST(PlannerRegistry, DeclaredParamsExistInOmpl)
{
    namespace ob = ompl::base;
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    for (const planning::PlannerInfo& info : registry.planners()) {
        const std::map<std::string, double> defaults = registry.resolveParams(info.name, {});
        planning::PlannerContext context;
        context.params = &defaults;
        context.field = [](const ob::State*) { return Eigen::VectorXd::Zero(2); };
        std::shared_ptr<ob::Planner> planner = info.factory(si, context);
        ASSERT_NE(planner, nullptr) << info.name;
        for (const planning::ParamDecl& decl : info.params) {
            if (!decl.atConstruction) {  // the others are the factory's, set through PlannerContext
                EXPECT_TRUE(planner->params().hasParam(decl.name)) << info.name << " has no parameter '" << decl.name << "'";
            }
            EXPECT_LE(decl.minimum, decl.defaultValue) << info.name << "." << decl.name;
            EXPECT_LE(decl.defaultValue, decl.maximum) << info.name << "." << decl.name;
            EXPECT_FALSE(decl.help.empty()) << info.name << "." << decl.name;
            if (planner->params().hasParam(decl.name)) {
                EXPECT_TRUE(planner->params().setParam(decl.name, defaultText(decl)))
                    << info.name << "." << decl.name << " = " << defaultText(decl);
            }
        }
    }
}

// resolveParams fills in defaults and converts text; it rejects unknown planners and
// parameters, values out of range, non-integers for integers and bad booleans.
TEST(PlannerRegistry, ResolveParams)
{
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    auto values = registry.resolveParams("RRT", {});
    EXPECT_DOUBLE_EQ(values.at("goal_bias"), 0.05);
    EXPECT_DOUBLE_EQ(values.at("range"), 0.0);
    values = registry.resolveParams("RRT", {{"goal_bias", "0.25"}, {"intermediate_states", "true"}});
    EXPECT_DOUBLE_EQ(values.at("goal_bias"), 0.25);
    EXPECT_DOUBLE_EQ(values.at("intermediate_states"), 1.0);
    EXPECT_DOUBLE_EQ(registry.resolveParams("PRM", {{"max_nearest_neighbors", "20"}}).at("max_nearest_neighbors"), 20.0);

    auto expectError = [&](const std::string& planner, const std::map<std::string, std::string>& given,
                           const std::string& field) {
        try {
            registry.resolveParams(planner, given);
            ADD_FAILURE() << "accepted " << planner << " " << (given.empty() ? "" : given.begin()->first);
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), field) << e.what();
        }
    };
    expectError("NoSuchPlanner", {}, "planner");
    expectError("RRT", {{"no_such_param", "1"}}, "param no_such_param");
    expectError("PRM", {{"range", "1"}}, "param range");  // RRT's parameter, not PRM's
    expectError("RRT", {{"goal_bias", "1.5"}}, "param goal_bias");
    expectError("RRT", {{"goal_bias", "-0.1"}}, "param goal_bias");
    expectError("RRT", {{"range", "abc"}}, "param range");
    expectError("RRT", {{"range", ""}}, "param range");
    expectError("RRT", {{"range", "1.0x"}}, "param range");
    expectError("RRT", {{"range", "nan"}}, "param range");
    expectError("PRM", {{"max_nearest_neighbors", "2.5"}}, "param max_nearest_neighbors");
    expectError("PRM", {{"max_nearest_neighbors", "0"}}, "param max_nearest_neighbors");
    expectError("RRT", {{"intermediate_states", "yes"}}, "param intermediate_states");
}

/// The dual-arm scene, its world, joint space and registry, loaded once for the file.
class DualArmPlanning : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        s_scene = scene::loadScene(kDualArm);
        s_world = std::make_unique<collision::CollisionWorld>(s_scene);
        s_space = std::make_unique<planning::JointSpace>(*s_scene);
        s_registry = std::make_unique<planning::PlannerRegistry>(planning::PlannerRegistry::withOmplPlanners());
    }
    static void TearDownTestSuite()
    {
        s_registry.reset();
        s_space.reset();
        s_world.reset();
        s_scene.reset();
    }

    static const scene::Scene& sceneRef() { return *s_scene; }
    static const collision::CollisionWorld& world() { return *s_world; }

    static Eigen::VectorXd named(const std::string& name)
    {
        auto q = s_scene->namedConfiguration(name);
        EXPECT_TRUE(q.has_value()) << name;
        return q.value_or(Eigen::VectorXd::Zero(s_scene->dofCount()));
    }

    static PlanResult plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, const PlanRequest& request,
                           const StopToken& stop = {}, const planning::PlanProgressCallback& progress = {})
    {
        return planning::planMotion(*s_world, *s_space, *s_registry, start, goal, request, stop, progress);
    }

    static PlanRequest request(std::uint32_t seed, double timeLimit)
    {
        PlanRequest r;
        r.planner = "RRTConnect";
        r.seed = seed;
        r.timeLimit = timeLimit;
        return r;
    }

    /// The ends of a slow query: the left arm changes IK branch (shoulder pan 2.62 -> -0.97),
    /// so the straight line is blocked close to both ends and each RRT-Connect connect step
    /// stops early; with extensions of 0.1 mrad the ~30 rad path needs some 300 000 of them.
    /// (RRT-Connect checks its time limit only between connect steps: on a free straight line
    /// one step could run for seconds.)
    static Eigen::VectorXd slowStart()
    {
        Eigen::VectorXd q(12);
        q << 2.6181, -1.9799, -2.3490, -1.6471, -0.7628, -2.6045, -2.1665, -1.0474, 2.2816, 1.6812, -1.1993, -0.6792;
        return q;
    }
    static Eigen::VectorXd slowGoal()
    {
        Eigen::VectorXd q(12);
        q << -0.9653, -1.0320, 2.2670, -1.5388, 2.3682, -2.5540, -2.1288, -1.0514, 2.3697, -0.7853, 1.6322, 2.2155;
        return q;
    }

    /// A query that takes long: slowStart() -> slowGoal() with extensions of 0.1 mrad.
    static PlanRequest slowRequest(std::uint32_t seed, double timeLimit)
    {
        PlanRequest r = request(seed, timeLimit);
        r.params["range"] = "0.0001";
        return r;
    }

private:
    static inline std::shared_ptr<const scene::Scene> s_scene;
    static inline std::unique_ptr<collision::CollisionWorld> s_world;
    static inline std::unique_ptr<planning::JointSpace> s_space;
    static inline std::unique_ptr<planning::PlannerRegistry> s_registry;
};

// RRTConnect solves home -> assembly_goal exactly; the path joins start to goal, is valid
// at the scene's resolution, and the metrics are consistent.
TEST_F(DualArmPlanning, ExactPathAndMetrics)
{
    const Eigen::VectorXd start = named("home"), goal = named("assembly_goal");
    const PlanResult result = plan(start, goal, request(5, 10.0));
    ASSERT_EQ(result.status, PlanStatus::Exact) << planning::planStatusName(result.status) << ": " << result.message;
    EXPECT_TRUE(result.solved());
    ASSERT_GE(result.path.waypoints.size(), 2u);
    EXPECT_EQ(result.path.jointNames, sceneRef().jointNames());
    EXPECT_LT((result.path.waypoints.front() - start).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((result.path.waypoints.back() - goal).cwiseAbs().maxCoeff(), 1e-12);
    for (const auto& w : result.path.waypoints) EXPECT_TRUE(sceneRef().withinLimits(w));

    EXPECT_DOUBLE_EQ(result.motionResolution, sceneRef().motionResolution());
    const planning::PathValidation validation = planning::validatePath(world(), result.path, sceneRef().motionResolution());
    EXPECT_TRUE(validation.valid) << validation.reason << " (segment " << validation.firstInvalidSegment << ")";
    EXPECT_EQ(validation.firstInvalidSegment, -1);
    EXPECT_GT(validation.checkedStates, result.path.waypoints.size() - 1);

    const planning::PlanMetrics& m = result.metrics;
    EXPECT_GT(m.collisionChecks, 0u);
    EXPECT_GT(m.treeNodes, 0u);
    EXPECT_GT(m.motionChecks, 0u);
    EXPECT_GT(m.iterations, 0u);
    EXPECT_GT(m.validSegments, 0.0);
    EXPECT_LE(m.validSegments, 100.0);
    EXPECT_GT(m.timeSeconds, 0.0);
    EXPECT_LT(m.timeSeconds, 10.0);
    EXPECT_EQ(m.lengthRad, result.path.lengthL1());
    EXPECT_EQ(m.lengthBeforeSimplifyRad, m.lengthRad);
    EXPECT_GE(m.lengthRad, (goal - start).cwiseAbs().sum() - 1e-9);  // no shorter than straight
    EXPECT_EQ(m.simplifyChecks, 0u);
    EXPECT_TRUE(result.usedParams.count("range")) << "the planner's parameters as it ran";
}

// The same seed in the same process gives the same path, waypoint for waypoint.
/// A space that steers every state a planner steps to 0.3 rad back along the first joint
/// (within its limits): a step of 0.1 rad ends further from where it was going than it began.
class PushedBackSpace final : public planning::PlanningSpace {
public:
    explicit PushedBackSpace(const scene::Scene& scene) : m_lower(scene.lowerLimits()), m_upper(scene.upperLimits()) {}
    int dimension() const override { return static_cast<int>(m_lower.size()); }
    const Eigen::VectorXd& lowerBounds() const override { return m_lower; }
    const Eigen::VectorXd& upperBounds() const override { return m_upper; }
    void lift(const Eigen::VectorXd& z, Eigen::VectorXd& q) const override { q = z; }
    const char* kind() const override { return "pushed-back joint space"; }
    bool isSubspace() const override { return false; }
    bool steers() const override { return true; }
    void project(Eigen::VectorXd& z) const override { z[0] = std::max(m_lower[0], z[0] - 0.3); }

private:
    Eigen::VectorXd m_lower, m_upper;
};

// A step the space's projection takes back makes no tree state. Otherwise RRTConnect's
// connect step, which extends from the tree state nearest its target for as long as the
// motions are free, would step from the same state to the same state again and again, a new
// tree state each time, until the time limit (in the mobile-base study, 100 000 copies of one
// state, whose nearest-neighbour structure then overflowed the stack).
TEST_F(DualArmPlanning, StepsAProjectionTakesBackAddNoStates)
{
    const PushedBackSpace space(sceneRef());
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    PlanRequest r = request(3, 0.5);
    r.params["range"] = "0.1";
    const PlanResult result = planning::planMotion(world(), space, registry, named("home"), named("assembly_goal"), r);
    EXPECT_NE(result.status, PlanStatus::Error) << result.message;
    EXPECT_GT(result.metrics.iterations, 0u);
    // at most one state per sample and a few more: no copies
    EXPECT_LT(result.metrics.treeNodes, result.metrics.iterations + 10) << planning::planStatusName(result.status);
}

// A motion's states are checked end first, then coarse to fine (every 2^k-th state, k from the
// largest down, in the spirit of OMPL's DiscreteMotionValidator): the same answer as in order
// along the motion (as when the last free state is asked for), every state once when it is free
// (motions of 1, 2, 3, 5 and more states), and a blocked motion found with far fewer checks when
// its contact is not near its start.
TEST_F(DualArmPlanning, MotionChecksHalveTheMotion)
{
    namespace ob = ompl::base;
    const scene::Scene& scene = sceneRef();
    const planning::JointSpace space(scene);
    auto stateSpace = std::make_shared<ob::RealVectorStateSpace>(unsigned(scene.dofCount()));
    ob::RealVectorBounds bounds(unsigned(scene.dofCount()));
    for (int i = 0; i < scene.dofCount(); ++i) bounds.setLow(unsigned(i), scene.lowerLimits()[i]), bounds.setHigh(unsigned(i), scene.upperLimits()[i]);
    stateSpace->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(stateSpace);
    planning::detail::RunCounters counters;
    planning::detail::SceneValidityChecker checker(si, world(), space, counters);
    const double resolution = 0.01;
    planning::detail::JointMotionValidator validator(si, checker, resolution, counters);
    ob::State* a = si->allocState();
    ob::State* b = si->allocState();
    ob::State* last = si->allocState();
    // each check with both orders: the same answer; the states each one checked
    auto both = [&](const Eigen::VectorXd& from, const Eigen::VectorXd& to, std::uint64_t& halving, std::uint64_t& inOrder, double& lastFree) {
        planning::detail::toState(from, a);
        planning::detail::toState(to, b);
        const std::uint64_t s0 = counters.states.load();
        const bool free = validator.checkMotion(a, b);
        const std::uint64_t s1 = counters.states.load();
        std::pair<ob::State*, double> lastValid{last, 0.0};
        const bool freeInOrder = validator.checkMotion(a, b, lastValid);
        halving = s1 - s0;
        inOrder = counters.states.load() - s1;
        lastFree = free ? 1.0 : lastValid.second;
        EXPECT_EQ(free, freeInOrder);
        return free;
    };
    const Eigen::VectorXd home = named("home");
    const Eigen::VectorXd goal = named("assembly_goal");
    std::uint64_t halving = 0, inOrder = 0;
    double lastFree = 0.0;
    // free: every state, in either order, for short motions too (1, 2, 3, 5, 8, 13 states)
    const Eigen::VectorXd nearHome = home + 0.05 * (goal - home);
    ASSERT_TRUE(both(home, nearHome, halving, inOrder, lastFree));
    EXPECT_EQ(halving, inOrder);
    const double largest = (goal - home).cwiseAbs().maxCoeff();
    for (int n : {1, 2, 3, 5, 8, 13}) {
        const Eigen::VectorXd to = home + ((n - 0.5) * resolution / largest) * (goal - home);
        ASSERT_TRUE(both(home, to, halving, inOrder, lastFree)) << n;
        EXPECT_EQ(halving, std::uint64_t(n)) << n << " states";
        EXPECT_EQ(inOrder, std::uint64_t(n)) << n << " states";
    }
    // blocked: the straight line from home to a colliding state, continued as far again past it
    // (so that the contact is about the middle of the motion)
    bool found = false;
    for (const auto& [name, q] : scene.namedConfigurations()) {
        if (!checker.isValidConfiguration(q)) continue;
        for (int k = 1; k <= 12 && !found; ++k) {
            Eigen::VectorXd to = home + (double(k) / 4.0) * (q - home);
            to = to.cwiseMax(scene.lowerLimits()).cwiseMin(scene.upperLimits());
            if (both(home, to, halving, inOrder, lastFree) || lastFree < 0.3) continue;
            found = true;
            EXPECT_LT(halving * 4, inOrder) << name << ": contact at " << lastFree << " of the motion";
        }
        if (found) break;
    }
    EXPECT_TRUE(found) << "no blocked straight motion from home among the named configurations";
    si->freeState(a);
    si->freeState(b);
    si->freeState(last);
}

TEST_F(DualArmPlanning, SameSeedSamePath)
{
    const PlanResult first = plan(named("home"), named("assembly_goal"), request(5, 10.0));
    const PlanResult second = plan(named("home"), named("assembly_goal"), request(5, 10.0));
    ASSERT_EQ(first.status, PlanStatus::Exact);
    ASSERT_EQ(second.status, PlanStatus::Exact);
    ASSERT_EQ(first.path.waypoints.size(), second.path.waypoints.size());
    for (size_t i = 0; i < first.path.waypoints.size(); ++i)
        EXPECT_EQ(first.path.waypoints[i], second.path.waypoints[i]) << "waypoint " << i;
    EXPECT_EQ(first.metrics.collisionChecks, second.metrics.collisionChecks);
    EXPECT_EQ(first.metrics.iterations, second.metrics.iterations);
}

// A start in collision is an outcome, InvalidStart, whose message says why.
TEST_F(DualArmPlanning, CollidingStartIsInvalid)
{
    const PlanResult result = plan(Eigen::VectorXd::Zero(12), named("assembly_goal"), request(5, 10.0));
    EXPECT_EQ(result.status, PlanStatus::InvalidStart);
    EXPECT_NE(result.message.find("collision"), std::string::npos) << result.message;
    EXPECT_NE(result.message.find("torso"), std::string::npos) << result.message;
    EXPECT_TRUE(result.path.empty());
    EXPECT_FALSE(result.solved());
}

// A goal in collision, a start out of limits and a start of the wrong size are outcomes too.
TEST_F(DualArmPlanning, OtherInvalidEndpoints)
{
    const PlanResult goal = plan(named("home"), Eigen::VectorXd::Zero(12), request(5, 10.0));
    EXPECT_EQ(goal.status, PlanStatus::InvalidGoal);
    EXPECT_NE(goal.message.find("collision"), std::string::npos) << goal.message;

    Eigen::VectorXd outside = named("home");
    outside[3] = 4.0;
    const PlanResult limits = plan(outside, named("assembly_goal"), request(5, 10.0));
    EXPECT_EQ(limits.status, PlanStatus::InvalidStart);
    EXPECT_NE(limits.message.find("outside"), std::string::npos) << limits.message;

    const PlanResult size = plan(Eigen::VectorXd::Zero(11), named("assembly_goal"), request(5, 10.0));
    EXPECT_EQ(size.status, PlanStatus::InvalidStart);
}

// Bad input (unknown planner, bad parameter, non-positive time limit) throws InputError.
TEST_F(DualArmPlanning, BadRequestThrows)
{
    PlanRequest unknown = request(5, 10.0);
    unknown.planner = "NoSuchPlanner";
    EXPECT_THROW(plan(named("home"), named("assembly_goal"), unknown), InputError);
    PlanRequest badParam = request(5, 10.0);
    badParam.params = {{"goal_bias", "0.1"}};  // not an RRTConnect parameter
    EXPECT_THROW(plan(named("home"), named("assembly_goal"), badParam), InputError);
    EXPECT_THROW(plan(named("home"), named("assembly_goal"), request(5, 0.0)), InputError);
}

// Parameters given by the user reach the planner.
TEST_F(DualArmPlanning, ParamsReachThePlanner)
{
    PlanRequest r = request(5, 10.0);
    r.params = {{"range", "0.75"}};
    const PlanResult result = plan(named("home"), named("assembly_goal"), r);
    ASSERT_EQ(result.status, PlanStatus::Exact);
    ASSERT_TRUE(result.usedParams.count("range"));
    EXPECT_DOUBLE_EQ(std::stod(result.usedParams.at("range")), 0.75);
}

// A tiny time limit on a slow query ends without an exact solution: Timeout without a
// path, or Approximate (RRTConnect then offers the nearest connection of its trees).
TEST_F(DualArmPlanning, TinyTimeLimitTimesOut)
{
    const PlanResult result = plan(slowStart(), slowGoal(), slowRequest(5, 1e-3));
    EXPECT_TRUE(result.status == PlanStatus::Timeout || result.status == PlanStatus::Approximate)
        << planning::planStatusName(result.status);
    if (result.status == PlanStatus::Timeout) {
        EXPECT_TRUE(result.path.empty());
    }
    EXPECT_FALSE(result.solved());
}

// requestStop() from another thread, once the run has drawn samples, ends a 30 s run with
// status Cancelled and no path (without the stop it would time out, or solve).
TEST_F(DualArmPlanning, CancelFromAnotherThread)
{
    StopSource source;
    std::mutex mutex;
    std::condition_variable running;
    bool sampled = false;
    PlanResult result;
    std::thread planner([&] {
        result = plan(slowStart(), slowGoal(), slowRequest(5, 30.0), source.token(), [&](const planning::PlanProgress& p) {
            if (p.iterations == 0) return;
            std::lock_guard<std::mutex> lock(mutex);
            sampled = true;
            running.notify_one();
        });
        std::lock_guard<std::mutex> lock(mutex);  // a run that ended first does not leave the test waiting
        sampled = true;
        running.notify_one();
    });
    {
        std::unique_lock<std::mutex> lock(mutex);
        running.wait(lock, [&] { return sampled; });
    }
    source.requestStop();
    planner.join();
    EXPECT_EQ(result.status, PlanStatus::Cancelled) << planning::planStatusName(result.status);
    EXPECT_TRUE(result.path.empty());
}

// A stop requested inside the run (from its own progress report) ends it at the next sample:
// cancelling is counted in samples, not timed.
TEST_F(DualArmPlanning, CancelEndsTheRunWithinASample)
{
    StopSource source;
    std::uint64_t atRequest = 0;
    const PlanResult result =
        plan(slowStart(), slowGoal(), slowRequest(5, 30.0), source.token(), [&](const planning::PlanProgress& p) {
            if (atRequest == 0 && p.iterations >= 100) {
                atRequest = p.iterations;
                source.requestStop();
            }
        });
    ASSERT_GE(atRequest, 100u);
    EXPECT_EQ(result.status, PlanStatus::Cancelled);
    EXPECT_GE(result.metrics.iterations, atRequest);
    EXPECT_LE(result.metrics.iterations - atRequest, 1u);
}

// A source that is already stopped cancels before any planning.
TEST_F(DualArmPlanning, AlreadyCancelled)
{
    StopSource source;
    source.requestStop();
    const PlanResult result = plan(slowStart(), slowGoal(), slowRequest(5, 30.0), source.token());
    EXPECT_EQ(result.status, PlanStatus::Cancelled);
}

// The progress callback is called, from the planning call, with growing figures, on a run
// longer than 0.3 s.
TEST_F(DualArmPlanning, ProgressIsReported)
{
    std::vector<planning::PlanProgress> reports;
    const std::thread::id caller = std::this_thread::get_id();
    bool sameThread = true;
    const PlanResult result =
        plan(slowStart(), slowGoal(), slowRequest(5, 0.5), {}, [&](const planning::PlanProgress& p) {
            reports.push_back(p);
            sameThread = sameThread && std::this_thread::get_id() == caller;
        });
    EXPECT_FALSE(result.solved()) << planning::planStatusName(result.status);
    EXPECT_GE(result.metrics.timeSeconds, 0.45);
    ASSERT_GE(reports.size(), 1u);
    EXPECT_TRUE(sameThread);
    for (size_t i = 0; i < reports.size(); ++i) {
        EXPECT_GT(reports[i].collisionChecks, 0u);
        EXPECT_LE(reports[i].collisionChecks, result.metrics.collisionChecks);
        EXPECT_LE(reports[i].elapsedSeconds, result.metrics.timeSeconds + 0.05);
        if (i > 0) {
            EXPECT_GE(reports[i].elapsedSeconds, reports[i - 1].elapsedSeconds);
            EXPECT_GE(reports[i].collisionChecks, reports[i - 1].collisionChecks);
        }
    }
}

/// Plans with simplification and checks that the path stays valid, joins the same ends and
/// gets no longer.
void expectSimplifiedPathValid(const PlanResult& result, const collision::CollisionWorld& world,
                               const Eigen::VectorXd& start, const Eigen::VectorXd& goal)
{
    ASSERT_EQ(result.status, PlanStatus::Exact);
    const planning::PathValidation validation = planning::validatePath(world, result.path, world.scene().motionResolution());
    EXPECT_TRUE(validation.valid) << validation.reason;
    EXPECT_LT((result.path.waypoints.front() - start).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((result.path.waypoints.back() - goal).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(result.metrics.lengthRad, result.path.lengthL1());
    EXPECT_LE(result.metrics.lengthRad, result.metrics.lengthBeforeSimplifyRad + 1e-9);
    EXPECT_GT(result.metrics.simplifyChecks, 0u);
    EXPECT_GT(result.metrics.simplifySeconds, 0.0);
}

// Simplification keeps the path valid and makes it no longer (home -> assembly_goal and
// two more task queries).
TEST_F(DualArmPlanning, SimplifiedPathStaysValidAndShorter)
{
    for (auto [from, to] : {std::pair{"home", "assembly_goal"}, {"box_start", "box_goal"}, {"bottle_start", "bottle_goal"}}) {
        SCOPED_TRACE(std::string(from) + " -> " + to);
        PlanRequest r = request(5, 10.0);
        r.simplify = true;
        const PlanResult result = plan(named(from), named(to), r);
        expectSimplifiedPathValid(result, world(), named(from), named(to));
        // the run before simplification is the unsimplified run of the same seed
        const PlanResult raw = plan(named(from), named(to), request(5, 10.0));
        ASSERT_EQ(raw.status, PlanStatus::Exact);
        EXPECT_EQ(result.metrics.lengthBeforeSimplifyRad, raw.metrics.lengthRad);
    }
}

// Shortcutting never lengthens the path (seed 5 on Assembly once made OMPL's simplifier
// return a longer path in both metrics; the longer one is not kept).
TEST_F(DualArmPlanning, SimplifyNeverLengthensAssembly)
{
    PlanRequest r = request(5, 10.0);
    r.simplify = true;
    const PlanResult result = plan(named("assembly_start"), named("assembly_goal"), r);
    expectSimplifiedPathValid(result, world(), named("assembly_start"), named("assembly_goal"));
}

// validatePath finds the first invalid segment of a path through a collision, and rejects
// a path whose joints are not the scene's.
TEST_F(DualArmPlanning, ValidatePathFindsCollisions)
{
    planning::JointPath path;
    path.jointNames = sceneRef().jointNames();
    Eigen::VectorXd table = named("home");
    table[2] = -2.0;  // left hand in the table
    path.waypoints = {named("home"), table, named("home")};
    const planning::PathValidation bad = planning::validatePath(world(), path, sceneRef().motionResolution());
    EXPECT_FALSE(bad.valid);
    EXPECT_EQ(bad.firstInvalidSegment, 0);
    EXPECT_GT(bad.firstInvalidFraction, 0.0);
    EXPECT_LE(bad.firstInvalidFraction, 1.0);
    // on the way down the fingers meet the cylindrical box before the table
    EXPECT_NE(bad.reason.find("collision left/fingers - cylindrical_box"), std::string::npos) << bad.reason;

    path.waypoints = {named("home")};
    EXPECT_TRUE(planning::validatePath(world(), path, sceneRef().motionResolution()).valid);
    path.waypoints.clear();
    EXPECT_FALSE(planning::validatePath(world(), path, sceneRef().motionResolution()).valid);

    path.jointNames.pop_back();
    EXPECT_THROW(planning::validatePath(world(), path, sceneRef().motionResolution()), InputError);
}

/// A small path with awkward numbers.
planning::PathFile samplePathFile()
{
    planning::PathFile file;
    file.path.jointNames = {"left/shoulder_pan_joint", "left/elbow_joint", "right/wrist_3_joint"};
    Eigen::VectorXd a(3), b(3), c(3);
    a << 0.1, -2.5076, M_PI;
    b << 1.0 / 3.0, 1e-17, -123456.789012345678;
    c << -0.0, 6.283185307179586, 2.0 / 7.0;
    file.path.waypoints = {a, b, c};
    file.metadata = {{"scene", "dual_arm"}, {"planner", "RRTConnect"}, {"seed", 5}};
    return file;
}

// writePathJson then readPathJson gives back the same names, the same numbers (bit for
// bit) and the metadata.
TEST(PathIo, JsonRoundTrip)
{
    TempDir dir;
    const planning::PathFile written = samplePathFile();
    const std::string file = dir.path("path.json");
    planning::writePathJson(file, written);
    const planning::PathFile read = planning::readPathJson(file);
    EXPECT_EQ(read.path.jointNames, written.path.jointNames);
    ASSERT_EQ(read.path.waypoints.size(), written.path.waypoints.size());
    for (size_t i = 0; i < read.path.waypoints.size(); ++i)
        EXPECT_EQ(read.path.waypoints[i], written.path.waypoints[i]) << "waypoint " << i;
    EXPECT_EQ(read.metadata, written.metadata);
    // no temporary file left behind
    int files = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(file).parent_path())) files += entry.is_regular_file();
    EXPECT_EQ(files, 1);
}

// readPathJson names the waypoint of the wrong size, and the file.
TEST(PathIo, JsonWrongWaypointSize)
{
    TempDir dir;
    const std::string file = dir.write("bad.json", R"({"joint_names": ["a", "b"],
        "waypoints": [[0.0, 1.0], [0.5], [1.0, 2.0]]})");
    try {
        planning::readPathJson(file);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), file);
        EXPECT_EQ(e.field(), "waypoints[1]");
        EXPECT_NE(std::string(e.what()).find("waypoints[1]"), std::string::npos) << e.what();
    }
}

// readPathJson rejects other malformed files with an InputError naming the file.
TEST(PathIo, JsonOtherErrors)
{
    TempDir dir;
    auto expectError = [&](const std::string& name, const std::string& contents, const std::string& field) {
        const std::string file = dir.write(name, contents);
        try {
            planning::readPathJson(file);
            ADD_FAILURE() << "accepted " << name;
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), file) << name;
            EXPECT_EQ(e.field(), field) << name << ": " << e.what();
        }
    };
    expectError("syntax.json", "{\"joint_names\": [", "");
    expectError("array.json", "[1, 2]", "");
    expectError("names.json", R"({"waypoints": []})", "joint_names");
    expectError("waypoints.json", R"({"joint_names": ["a"]})", "waypoints");
    expectError("text.json", R"({"joint_names": ["a"], "waypoints": [[0.0], ["x"]]})", "waypoints[1]");
    const std::string missing = dir.path("missing.json");
    try {
        planning::readPathJson(missing);
        ADD_FAILURE() << "read a missing file";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), missing);
    }
}

// writePathCsv writes the header "index,<joint names>" then one row per waypoint; with
// times the first column is "time".
TEST(PathIo, Csv)
{
    TempDir dir;
    const planning::PathFile path = samplePathFile();
    const std::string file = dir.path("path.csv");
    planning::writePathCsv(file, path.path);
    std::istringstream csv(readFile(file));
    std::string line;
    ASSERT_TRUE(std::getline(csv, line));
    EXPECT_EQ(line, "index,left/shoulder_pan_joint,left/elbow_joint,right/wrist_3_joint");
    int rows = 0;
    while (std::getline(csv, line)) {
        EXPECT_EQ(line.rfind(std::to_string(rows) + ",", 0), 0u) << line;
        EXPECT_EQ(std::count(line.begin(), line.end(), ','), 3) << line;
        ++rows;
    }
    EXPECT_EQ(rows, 3);

    const std::vector<double> times = {0.0, 0.5, 1.25};
    planning::writePathCsv(file, path.path, &times);
    std::istringstream timed(readFile(file));
    ASSERT_TRUE(std::getline(timed, line));
    EXPECT_EQ(line, "time,left/shoulder_pan_joint,left/elbow_joint,right/wrist_3_joint");
    std::getline(timed, line);
    std::getline(timed, line);
    EXPECT_EQ(line.rfind("0.5,", 0), 0u) << line;
}

// The L1 length is the sum over segments of the absolute joint changes.
TEST(JointPathTest, LengthL1)
{
    planning::JointPath path;
    EXPECT_EQ(path.lengthL1(), 0.0);
    Eigen::VectorXd a(2), b(2), c(2);
    a << 0.0, 0.0;
    b << 1.0, -2.0;
    c << 1.5, -2.0;
    path.waypoints = {a};
    EXPECT_EQ(path.lengthL1(), 0.0);
    path.waypoints = {a, b, c};
    EXPECT_DOUBLE_EQ(path.lengthL1(), 3.5);
}

// Checking a path takes each segment's steps (its largest change over the resolution, rounded
// up): 20 + 5 here, never fewer than the straight segment between its ends (20).
TEST(JointPathTest, CheckedStatesAreTheSegmentsSteps)
{
    Eigen::VectorXd a(2), b(2), c(2);
    a << 0.0, 0.0;
    b << 1.0, -2.0;
    c << 1.5, -2.0;
    EXPECT_EQ((planning::JointPath{{}, {a, b, c}}.checkedStates(0.1)), 25u);
    EXPECT_EQ((planning::JointPath{{}, {a, c}}.checkedStates(0.1)), 20u);
    EXPECT_EQ((planning::JointPath{{}, {a, b, c}}.checkedStates(0.3)), 7u + 2u);
    EXPECT_EQ((planning::JointPath{{}, {a}}.checkedStates(0.1)), 0u);
}


// The field of a velocity partition: the unit mean velocity of the leaf holding the
// configuration, zero where it is; the upstream criterion along, against and across it
TEST(SynergyField, UnitMeanVelocityOfTheLeafAndItsUpstreamCriterion)
{
    const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml");
    const int n = scene->dofCount();
    synergy::VelocityPartition partition;
    partition.jointNames = scene->jointNames();
    synergy::PartitionCell root, left, right;
    root.axis = 0;
    root.split = 0.0;
    root.left = 1;
    root.right = 2;
    for (auto* c : {&root, &left, &right}) {
        c->lower = scene->lowerLimits();
        c->upper = scene->upperLimits();
        c->mean = Eigen::VectorXd::Zero(n);
    }
    left.mean[1] = 3.0;  // q0 < 0: along +q1
    partition.nodes = {root, left, right};  // q0 >= 0: no motion (zero field)
    const planning::JointSpace space(*scene);
    const planning::SynergyField field(partition, space, scene->jointNames());
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
    q[0] = -0.5;
    EXPECT_TRUE(field(q).isApprox(Eigen::VectorXd::Unit(n, 1)));
    q[0] = 0.5;
    EXPECT_EQ(field(q).norm(), 0.0);
    Eigen::VectorXd a = Eigen::VectorXd::Zero(n), b = a;
    a[0] = b[0] = -0.5;
    b[1] = 0.4;
    EXPECT_NEAR(planning::upstreamCriterion(field, {a, b}, 0.01), 0.0, 1e-12);  // along
    EXPECT_NEAR(planning::upstreamCriterion(field, {b, a}, 0.01), 0.8, 1e-9);   // against: 2 |dq|
    Eigen::VectorXd c = a;
    c[2] = 0.3;
    EXPECT_NEAR(planning::upstreamCriterion(field, {a, c}, 0.01), 0.3, 1e-9);   // across: |dq|
    // another robot's partition is refused
    synergy::VelocityPartition other = partition;
    other.jointNames.pop_back();
    EXPECT_THROW(planning::SynergyField(other, space, scene->jointNames()), InputError);
}

// FOSRRTstar and VFRRT need a partition to follow; with one they plan
TEST(SynergyField, FosPlannersNeedAPartition)
{
    const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml");
    const collision::CollisionWorld world(scene);
    const planning::JointSpace space(*scene);
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    planning::PlanRequest request;
    request.planner = "FOSRRTstar";
    request.timeLimit = 0.2;
    const Eigen::VectorXd start = *scene->namedConfiguration("home"), goal = *scene->namedConfiguration("assembly_goal");
    try {
        planning::planMotion(world, space, registry, start, goal, request);
        FAIL() << "planned without a partition";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("FOSRRTstar"), std::string::npos) << e.what();
    }
    request.synergyField = std::make_shared<const synergy::VelocityPartition>(  // the field points at the goal
        synergy::uniformPartition(scene->jointNames(), scene->lowerLimits(), scene->upperLimits(), goal - start));
    for (const char* planner : {"FOSRRTstar", "VFRRT"}) {
        request.planner = planner;
        request.timeLimit = 2.0;
        const planning::PlanResult r = planning::planMotion(world, space, registry, start, goal, request);
        EXPECT_EQ(r.status, planning::PlanStatus::Exact) << planner << ": " << r.message;
    }
    // both extensions (OMPL's; Kautham's, a goal sample within the range stepped to) solve it, and
    // VFRRT's 1000 draws for the field's mean norm are not counted as iterations (a planner run
    // in slices of iterations, as the task planner runs them, would otherwise never search)
    request.planner = "VFRRT";
    for (const char* originalExtend : {"1", "0"}) {
        request.params["original_extend"] = originalExtend;
        const planning::PlanResult r = planning::planMotion(world, space, registry, start, goal, request);
        EXPECT_EQ(r.status, planning::PlanStatus::Exact) << originalExtend << ": " << r.message;
        EXPECT_LT(r.metrics.iterations, 1000u) << originalExtend << ": " << r.metrics.iterations << " iterations";
    }
}

}  // namespace
}  // namespace sinergia
