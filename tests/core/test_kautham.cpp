// Kautham problems in: problem and control files, the control map, locked and base joints,
// Inventor/VRML models, the import folder read back as the same scene.

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/geometry/inventor_loader.h"
#include "core/experiments/plan_query.h"
#include "core/interop/kautham_import.h"
#include "core/planning/planner_registry.h"
#include "core/planning/synergy_field.h"
#include "core/model/kinematics.h"
#include "core/model/model_edit.h"
#include "core/model/urdf_loader.h"
#include "core/scene/kautham_problem.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/subspace.h"
#include "core/synergy/velocity_partition.h"
#include "tests/support/sanitized.h"
#include "tests/support/shared_data.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

namespace sinergia {
namespace {
namespace fs = std::filesystem;

const std::string kUr5Problem = test::sharedData("kautham/demos/OMPL_geo_demos/UR5/ur5_table.xml");
const std::string kCubeProblem = test::sharedData("kautham/demos/OMPL_geo_demos/Synergies/artificialRRT.xml");
const std::string kEllipseProblem = test::sharedData("kautham/demos/OMPL_geo_demos/Synergies/ellipseVFRRT.xml");
const std::string kFosProblem = test::sharedData("kautham/demos/OMPL_geo_demos/Synergies/artificialRRTStar.xml");
const std::string kVfProblem = test::sharedData("kautham/demos/OMPL_geo_demos/Synergies/artificialVFRRT.xml");
const std::string kEllipseFosProblem = test::sharedData("kautham/demos/OMPL_geo_demos/Synergies/ellipseRRTStar.xml");
const std::string kModels = test::sharedData("kautham/demos/models");

using test::TempDir;

// a planar three-joint arm (links a, b, c, d) beside a box
const char* kArmUrdf = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="a"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <link name="b"><collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="3" effort="1" velocity="1"/></joint>
  <link name="c"><collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></collision></link>
  <joint name="j3" type="revolute"><parent link="c"/><child link="d"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/></joint>
  <link name="d"><collision><origin xyz="0.05 0 0"/><geometry><sphere radius="0.03"/></geometry></collision></link>
</robot>
)";

const char* kBoxUrdf = R"(<?xml version="1.0"?>
<robot name="block"><link name="base"><visual><origin xyz="0 0 0"/><geometry><box size="0.1 0.1 0.1"/></geometry>
  <material><color rgba="0.5 0.5 0.5 1"/></material></visual></link></robot>
)";

/// The arm problem: a coupled control of j1 and j2, j3 held at its offset.
std::string armProblem(const TempDir& dir, const std::string& controls, const std::string& extra = "")
{
    dir.write("models/robots/arm.urdf", kArmUrdf);
    dir.write("models/obstacles/block.urdf", kBoxUrdf);
    dir.write("demos/arm/controls/arm.cntr", controls);
    return dir.write("demos/arm/problem.xml", std::string(R"(<?xml version="1.0"?>
<Problem name="arm">
  <Robot robot="robots/arm.urdf" scale="1"><Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/></Robot>
  <Obstacle obstacle="obstacles/block.urdf" scale="1"><Home X="0.5" Y="0.4" Z="0.1" WX="0" WY="0" WZ="1" TH="0"/></Obstacle>
  <Controls robot="controls/arm.cntr"/>
  <Planner><Parameters><Name>omplRRTConnect</Name>
    <Parameter name="_Max Planning Time">2.5</Parameter><Parameter name="Range">0.3</Parameter>
    <Parameter name="_Speed Factor">1</Parameter>)") + extra + R"(
  </Parameters><Queries><Query><Init>0.2 0.5</Init><Goal>0.8 0.5</Goal></Query></Queries></Planner>
</Problem>
)");
}

const char* kCoupled = R"(<?xml version="1.0"?>
<ControlSet>
  <Offset><DOF name="arm/b" value="0.5"/><DOF name="arm/d" value="0.25"/></Offset>
  <Control name="sweep" eigValue="0.5"><DOF name="arm/b" value="1"/><DOF name="arm/c" value="1"/></Control>
  <Control name="fold" eigValue="0.25"><DOF name="arm/b" value="1"/><DOF name="arm/c" value="-1"/></Control>
</ControlSet>
)";

TEST(KauthamControls, MapAsKauthamDoesAndLockWhatNoControlMoves)
{
    TempDir dir;
    const auto problem = scene::readKauthamProblem(armProblem(dir, kCoupled));
    const auto imported = scene::buildKauthamScene(problem);
    const auto& d = imported.description;
    ASSERT_EQ(d.robots.size(), 1u);
    // j3 (child link d) is moved by no control: locked at low + 0.25 (high - low) = 0.25
    ASSERT_EQ(d.robots[0].edits.locked.size(), 1u);
    EXPECT_EQ(d.robots[0].edits.locked[0].first, "j3");
    EXPECT_DOUBLE_EQ(d.robots[0].edits.locked[0].second, 0.25);
    EXPECT_EQ(d.robots[0].model->dofCount(), 2);

    // p_b = 0.5 + 0.5 (c1 - .5) + 0.25 (c2 - .5), p_c = 0.5 (unlisted) + 0.5 (c1 - .5) - 0.25 (c2 - .5)
    const auto& map = imported.controls;
    ASSERT_EQ(map.controlCount(), 2);
    auto expected = [](double c1, double c2) {
        const double pb = std::clamp(0.5 + 0.5 * (c1 - 0.5) + 0.25 * (c2 - 0.5), 0.0, 1.0);
        const double pc = std::clamp(0.5 + 0.5 * (c1 - 0.5) - 0.25 * (c2 - 0.5), 0.0, 1.0);
        return Eigen::Vector2d(-2.0 + pb * 4.0, -1.0 + pc * 4.0);
    };
    for (const auto& c : {Eigen::Vector2d(0.2, 0.5), Eigen::Vector2d(0.8, 0.5), Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.0, 1.0)})
        EXPECT_TRUE(map.configuration(c).isApprox(expected(c[0], c[1]), 1e-12)) << c.transpose();
    // the queries are those configurations
    ASSERT_EQ(d.configurations.size(), 2u);
    EXPECT_EQ(d.configurations[0].first, "query1_init");
    EXPECT_TRUE(d.configurations[0].second.isApprox(expected(0.2, 0.5), 1e-12));
    EXPECT_TRUE(d.configurations[1].second.isApprox(expected(0.8, 0.5), 1e-12));
}

TEST(KauthamControls, OrthogonalControlsAreASynergyBoxAndTheJointSpaceIsNoBasis)
{
    TempDir dir;
    const auto problem = scene::readKauthamProblem(armProblem(dir, kCoupled));
    const auto imported = scene::buildKauthamScene(problem);
    const scene::Scene scene(imported.description);
    std::string why;
    const auto basis = interop::kauthamControlBasis(imported.controls, scene, &why);
    ASSERT_TRUE(basis) << why;
    EXPECT_EQ(basis->q, 2);
    EXPECT_TRUE((basis->vectors.transpose() * basis->vectors).isIdentity(1e-12));
    EXPECT_GE(basis->sigma[0], basis->sigma[1]);
    // B_q is the control box: z = lambda (2 c - 1) in PMD order (sweep is the longer control)
    const synergy::SubspaceBox box(*basis);
    for (const auto& c : {Eigen::Vector2d(0.3, 0.6), Eigen::Vector2d(0.9, 0.1)}) {
        const Eigen::Vector2d z(basis->lambda * (2 * c[0] - 1), basis->lambda * (2 * c[1] - 1));
        EXPECT_TRUE(box.lift(z).isApprox(imported.controls.configuration(c), 1e-12));
    }

    // two controls along the same direction: no subspace box
    TempDir other;
    const auto skewed = scene::buildKauthamScene(scene::readKauthamProblem(armProblem(other, R"(<ControlSet>
      <Control name="a"><DOF name="arm/b" value="1"/></Control>
      <Control name="b"><DOF name="arm/b" value="1"/><DOF name="arm/c" value="1"/></Control></ControlSet>)")));
    const scene::Scene skewedScene(skewed.description);
    EXPECT_FALSE(interop::kauthamControlBasis(skewed.controls, skewedScene, &why));
    EXPECT_NE(why.find("not orthogonal"), std::string::npos) << why;

    // one control per joint over its whole range: the joint space, no basis
    TempDir full;
    const auto plain = scene::buildKauthamScene(scene::readKauthamProblem(armProblem(full, R"(<ControlSet>
      <Control name="a"><DOF name="arm/b" value="1"/></Control><Control name="b"><DOF name="arm/c" value="1"/></Control></ControlSet>)")));
    const scene::Scene plainScene(plain.description);
    EXPECT_FALSE(interop::kauthamControlBasis(plain.controls, plainScene, &why));
    EXPECT_NE(why.find("joint space"), std::string::npos) << why;
}

TEST(KauthamProblem, WarnsAboutWhatItDoesNotUnderstandWithTheLine)
{
    TempDir dir;
    const auto problem = scene::readKauthamProblem(armProblem(dir, kCoupled, "\n    <Frobnicate level=\"3\"/>"));
    bool element = false;
    for (const auto& w : problem.warnings)
        if (w.find("Parameters/Frobnicate") != std::string::npos && w.find("problem.xml:9:") != std::string::npos) element = true;
    EXPECT_TRUE(element) << ::testing::PrintToString(problem.warnings);
    const auto settings = interop::kauthamPlanSettings(problem, planning::PlannerRegistry::withOmplPlanners());
    EXPECT_EQ(settings.plan.planner, "RRTConnect");
    EXPECT_DOUBLE_EQ(settings.plan.timeLimit, 2.5);
    EXPECT_EQ(settings.plan.params.at("range"), "0.3");
    EXPECT_TRUE(settings.plan.simplify);  // Kautham's default
    bool speed = false;
    for (const auto& w : settings.warnings) speed = speed || w.find("Speed Factor") != std::string::npos;
    EXPECT_TRUE(speed);
}

TEST(KauthamProblem, BadInputNamesFileLineAndField)
{
    TempDir dir;
    auto expectError = [](const std::function<void()>& f, const std::string& file, int line, const std::string& text) {
        try {
            f();
            ADD_FAILURE() << "no error, expected " << text;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
            if (line > 0) {
                EXPECT_EQ(e.line(), line) << e.what();
            }
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
    };
    // an unknown DOF: the control file's line
    const std::string unknown = armProblem(dir, "<ControlSet>\n<Control name=\"x\">\n<DOF name=\"arm/zz\" value=\"1\"/>\n</Control></ControlSet>\n");
    expectError([&] { scene::buildKauthamScene(scene::readKauthamProblem(unknown)); }, "arm.cntr", 3, "no link 'zz'");
    // a query of the wrong size
    TempDir two;
    const std::string wrong = armProblem(two, "<ControlSet><Control><DOF name=\"arm/b\" value=\"1\"/></Control></ControlSet>");
    expectError([&] { scene::buildKauthamScene(scene::readKauthamProblem(wrong)); }, "problem.xml", 0, "has 2 values; the controls are 1");
    // a model that is nowhere: every folder tried is named
    TempDir three;
    const std::string missing = three.write("p.xml", "<Problem><Robot robot=\"robots/none.urdf\"/></Problem>");
    expectError([&] { scene::readKauthamProblem(missing); }, "p.xml", 1, "not found (tried");
    // not a number
    TempDir four;
    const std::string nan = armProblem(four, kCoupled);
    std::string text;
    {
        std::ifstream in(nan);
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    text.replace(text.find("<Init>0.2"), 9, "<Init>nan");
    four.write("demos/arm/problem.xml", text);
    expectError([&] { scene::readKauthamProblem(nan); }, "problem.xml", 0, "Init");
    // a control outside Kautham's [0, 1]: the query's line (imported, it would be a scene the loader refuses)
    TempDir six;
    const std::string outside = armProblem(six, kCoupled);
    text.replace(text.find("<Init>nan"), 9, "<Init>5.0");
    six.write("demos/arm/problem.xml", text);
    expectError([&] { scene::buildKauthamScene(scene::readKauthamProblem(outside)); }, "problem.xml", 0, "controls are in [0, 1]");
    // a planner parameter out of the planner's range: the <Parameter>'s line, under Kautham's name
    TempDir seven;
    const std::string range = armProblem(seven, kCoupled, "\n    <Parameter name=\"Range\">-1</Parameter>");
    expectError([&] { interop::prepareKauthamPlan(scene::readKauthamProblem(range), planning::PlannerRegistry::withOmplPlanners()); },
                "problem.xml", 9, "'Parameter Range'");
    // turning the base cannot be planned
    TempDir five;
    const std::string turns = armProblem(five, "<ControlSet><Control><DOF name=\"arm/X2\" value=\"1\"/></Control>"
                                               "<Control><DOF name=\"arm/b\" value=\"1\"/></Control></ControlSet>");
    expectError([&] { scene::buildKauthamScene(scene::readKauthamProblem(turns)); }, "arm.cntr", 0, "turn the base");
}

TEST(KauthamProblem, ModelsResolveInTheAncestorsModelsFolderOrInModelDirs)
{
    TempDir dir;
    const std::string problem = armProblem(dir, kCoupled);
    EXPECT_EQ(scene::readKauthamProblem(problem).robots[0].urdfPath, fs::path(dir.path("models/robots/arm.urdf")).lexically_normal().string());
    // moved away from its models: found through a given folder
    TempDir elsewhere;
    std::ifstream in(problem);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::string moved = elsewhere.write("p/problem.xml", text);
    elsewhere.write("p/controls/arm.cntr", kCoupled);
    EXPECT_THROW(scene::readKauthamProblem(moved), InputError);
    EXPECT_NO_THROW(scene::readKauthamProblem(moved, {dir.path("models")}));
}

TEST(KauthamScene, ImportFolderReadsBackAsTheSameScene)
{
    TempDir dir;
    const auto problem = scene::readKauthamProblem(armProblem(dir, kCoupled));
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    const auto files = interop::writeKauthamImport(dir.path("out"), problem, registry);
    ASSERT_GE(files.files.size(), 4u);
    const auto direct = scene::loadScene(problem.path);
    const auto yaml = scene::loadScene(dir.path("out/scene.yaml"));
    EXPECT_EQ(yaml->jointNames(), direct->jointNames());
    EXPECT_TRUE(yaml->lowerLimits().isApprox(direct->lowerLimits()));
    EXPECT_TRUE(yaml->upperLimits().isApprox(direct->upperLimits()));
    EXPECT_EQ(yaml->obstacles().size(), direct->obstacles().size());
    EXPECT_NEAR(yaml->motionResolution(), direct->motionResolution(), 1e-12);
    ASSERT_EQ(yaml->namedConfigurations().size(), 2u);
    EXPECT_TRUE(yaml->namedConfiguration("query1_goal")->isApprox(*direct->namedConfiguration("query1_goal"), 1e-12));
    // the same collisions everywhere
    collision::CollisionWorld a(direct), b(yaml);
    collision::CollisionContext ca(a), cb(b);
    std::mt19937 rng(3);
    int colliding = 0;
    for (int i = 0; i < 300; ++i) {
        Eigen::VectorXd q(direct->dofCount());
        for (int j = 0; j < q.size(); ++j)
            q[j] = std::uniform_real_distribution<double>(direct->lowerLimits()[j], direct->upperLimits()[j])(rng);
        const bool hit = ca.inCollision(q);
        EXPECT_EQ(hit, cb.inCollision(q));
        colliding += hit;
    }
    EXPECT_GT(colliding, 0);  // the arm does reach the block
    EXPECT_LT(colliding, 300);
    // the basis file is the controls' box
    const auto basis = synergy::readBasisJson(dir.path("out/controls.basis.json"));
    EXPECT_EQ(basis.q, 2);
}

TEST(KauthamScene, ExportedControlsReadBackAsTheSameControlMap)
{
    TempDir dir;
    const std::string path = armProblem(dir, kCoupled);
    const auto problem = scene::readKauthamProblem(path);
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    interop::writeKauthamImport(dir.path("out"), problem, registry);
    // the problem again, with the exported control file (every offset, the locked joint's too)
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text.replace(text.find("controls/arm.cntr"), 17, dir.path("out/controls.cntr"));
    const auto again = scene::buildKauthamScene(scene::readKauthamProblem(dir.write("demos/arm/again.xml", text)));
    const auto first = scene::buildKauthamScene(problem);
    ASSERT_EQ(again.description.robots[0].edits.locked.size(), 1u);
    EXPECT_NEAR(again.description.robots[0].edits.locked[0].second, 0.25, 1e-12);
    std::mt19937 rng(9);
    for (int i = 0; i < 50; ++i) {
        const Eigen::Vector2d c(std::uniform_real_distribution<double>(0, 1)(rng), std::uniform_real_distribution<double>(0, 1)(rng));
        EXPECT_TRUE(again.controls.configuration(c).isApprox(first.controls.configuration(c), 1e-9)) << c.transpose();
    }
}

TEST(KauthamFixtures, Ur5BesideATable)
{
    SINERGIA_REQUIRE_SHARED(kUr5Problem);
    const auto imported = scene::buildKauthamScene(scene::readKauthamProblem(kUr5Problem));
    const scene::Scene scene(imported.description);
    EXPECT_EQ(scene.dofCount(), 6);
    EXPECT_EQ(scene.obstacles().size(), 1u);  // the table (an unnamed material urdfdom alone refuses)
    // Home TH = 1 about the axis (0, 0, 0): no rotation, as in Kautham
    EXPECT_TRUE(scene.robots()[0].base.linear().isIdentity(1e-12));
    EXPECT_NEAR(scene.robots()[0].base.translation().z(), 0.01, 1e-12);
    // Init 0.438 0.5 0.625 ...: low + c (high - low)
    const auto init = *scene.namedConfiguration("query1_init");
    const double pi2 = 6.2831853;  // the URDF's limits
    EXPECT_NEAR(init[0], -pi2 + 0.438 * 2 * pi2, 1e-12);
    EXPECT_NEAR(init[2], -pi2 + 0.625 * 2 * pi2, 1e-12);
    EXPECT_NEAR(init[1], 0.0, 1e-9);
    // RRT at Range 0.02: OMPL's segment is Range / 5
    EXPECT_NEAR(imported.kauthamMotionStep, 0.004, 1e-12);
    std::string why;
    EXPECT_FALSE(interop::kauthamControlBasis(imported.controls, scene, &why));  // the joint space
}

TEST(KauthamFixtures, FreeFlyingCubeInThePlane)
{
    SINERGIA_REQUIRE_SHARED(kCubeProblem);
    const auto scene = scene::loadScene(kCubeProblem);
    ASSERT_EQ(scene->dofCount(), 2);
    EXPECT_EQ(scene->jointNames()[0], "bigcube/X");
    EXPECT_EQ(scene->jointNames()[1], "bigcube/Y");
    EXPECT_DOUBLE_EQ(scene->lowerLimits()[0], -1.0);
    EXPECT_DOUBLE_EQ(scene->upperLimits()[1], 1.0);
    // X1..X3 at 0.5 turn the cube 180 degrees about (0, -1, 1)/sqrt 2: its thin y side becomes z
    const Eigen::Matrix3d r = scene->robots()[0].base.linear();
    EXPECT_TRUE((r * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12)) << r;
    // Init 0.15 0.85 -> (-0.7, 0.7); the base joints move along the world's x and y
    const auto init = *scene->namedConfiguration("query1_init");
    EXPECT_NEAR(init[0], -0.7, 1e-12);
    EXPECT_NEAR(init[1], 0.7, 1e-12);
    const auto& model = *scene->robots()[0].model;
    std::vector<Eigen::Isometry3d> poses;
    model::computeLinkPoses(model, scene->robots()[0].base, init.data(), poses);
    EXPECT_TRUE(poses.back().translation().isApprox(Eigen::Vector3d(-0.7, 0.7, 0.0), 1e-12)) << poses.back().translation();
    // the Inventor cube collides with nothing over the floor
    collision::CollisionWorld world(scene);
    collision::CollisionContext context(world);
    EXPECT_FALSE(context.inCollision(init));
}

// omplFOSRRTStar is FOSRRTstar on the problem's synergy tree: its path follows the tree's field
// (a lower upstream criterion than RRT*'s on the same query) and Q_P is measured against the tree
TEST(KauthamFixtures, FosRrtStarFollowsTheSynergyTree)
{
    SINERGIA_REQUIRE_SHARED(kFosProblem);
    const auto planners = planning::PlannerRegistry::withOmplPlanners();
    const interop::KauthamPlan plan = interop::prepareKauthamPlan(scene::readKauthamProblem(kFosProblem), planners);
    EXPECT_EQ(plan.settings.plan.planner, "FOSRRTstar");
    ASSERT_TRUE(plan.synergyTree);
    EXPECT_EQ(plan.settings.plan.synergyField, plan.synergyTree);
    for (const auto& w : plan.warnings) EXPECT_EQ(w.find("not reproduced"), std::string::npos) << w;
    // RRT* runs improve until the time limit: over three seeds
    auto cost = [&](const std::string& planner) {
        double sum = 0.0;
        for (std::uint32_t seed = 1; seed <= 3; ++seed) {
            experiments::PlanQuery query;
            std::tie(query.start, query.goal) = plan.query(1);
            query.basis = plan.basis ? &*plan.basis : nullptr;
            query.partition = plan.synergyTree.get();
            query.plan = plan.settings.plan;
            query.plan.planner = planner;
            query.plan.seed = seed;
            query.plan.timeLimit = 0.3 * test::kTimeScale;
            const auto outcome = experiments::runPlanQuery(*plan.scene, planners, query);
            EXPECT_TRUE(outcome.solved()) << planner << ": " << outcome.message;
            EXPECT_TRUE(outcome.metrics.contains("human_likeness"));
            sum += outcome.metrics.value("upstream_criterion", 1e9);
        }
        return sum;
    };
    const double fos = cost("FOSRRTstar"), length = cost("RRTstar");
    // (1.21 against 1.87 in a Release build; a sanitizer's slower runs iterate less: below is what holds)
    EXPECT_LT(fos, length) << "FOSRRTstar " << fos << ", RRTstar " << length;
}

// omplFOSVFRRT is VFRRT with Kautham's parameters; a tree that is no joint partition (the
// ellipse's rotated controls) leaves the base planner, said in a warning
TEST(KauthamFixtures, VfRrtAndATreeThatCannotBeFollowed)
{
    SINERGIA_REQUIRE_SHARED(kVfProblem);
    const auto planners = planning::PlannerRegistry::withOmplPlanners();
    const interop::KauthamPlan vf = interop::prepareKauthamPlan(scene::readKauthamProblem(kVfProblem), planners);
    EXPECT_EQ(vf.settings.plan.planner, "VFRRT");
    EXPECT_EQ(vf.settings.plan.params.at("exploration"), "0.5");
    EXPECT_EQ(vf.settings.plan.params.at("initial_lambda"), "100");
    EXPECT_EQ(vf.settings.plan.params.at("original_extend"), "0");  // "Use Original Extend (0/1)" 0
    for (const auto& w : vf.warnings) EXPECT_EQ(w.find("Original Extend"), std::string::npos) << w;
    ASSERT_TRUE(vf.synergyTree);
    // as Kautham plans it (a goal sample within the range stepped to), every seed reaches the
    // goal well inside the problem's 5 s; OMPL's own extension passes the goal by (exact in 6 of 20
    // seeds, each of the others using the whole limit)
    for (std::uint32_t seed = 1; seed <= 5; ++seed) {
        experiments::PlanQuery query;
        std::tie(query.start, query.goal) = vf.query(1);
        query.partition = vf.synergyTree.get();
        query.plan = vf.settings.plan;
        query.plan.seed = seed;
        const auto outcome = experiments::runPlanQuery(*vf.scene, planners, query);
        EXPECT_TRUE(outcome.solved()) << "seed " << seed << ": " << outcome.message;
    }
    for (const std::string& problem : {kEllipseProblem, kEllipseFosProblem}) {
        const interop::KauthamPlan plan = interop::prepareKauthamPlan(scene::readKauthamProblem(problem), planners);
        EXPECT_FALSE(plan.synergyTree);
        EXPECT_TRUE(plan.settings.plan.planner == "RRT" || plan.settings.plan.planner == "RRTstar") << plan.settings.plan.planner;
        EXPECT_FALSE(plan.settings.plan.params.count("exploration"));
        EXPECT_TRUE(std::any_of(plan.warnings.begin(), plan.warnings.end(),
                                [](const std::string& w) { return w.find("without its synergy tree") != std::string::npos; }));
    }
}

// the import names the tree as the scene's velocity partition: FOSRRTstar plans the imported scene too
TEST(KauthamFixtures, ImportedSceneKeepsTheSynergyTree)
{
    SINERGIA_REQUIRE_SHARED(kFosProblem);
    const auto planners = planning::PlannerRegistry::withOmplPlanners();
    test::TempDir dir;
    interop::writeKauthamImport(dir.path("fos"), scene::readKauthamProblem(kFosProblem), planners);
    const auto scene = scene::loadScene(dir.path("fos") + "/scene.yaml");
    ASSERT_FALSE(scene->velocityPartitionPath().empty());
    const auto tree = synergy::readVelocityPartition(scene->velocityPartitionPath());
    EXPECT_TRUE(synergy::partitionMatches(tree, scene->jointNames()));
}

TEST(KauthamFixtures, HomeFrameLimits)
{
    SINERGIA_REQUIRE_SHARED(kEllipseProblem);
    const auto scene = scene::loadScene(kEllipseProblem);
    // Limits X [-4, 4] with Home X = 0.01: [-4.01, 3.99] in the Home frame; Z min = max stays at Home
    ASSERT_EQ(scene->dofCount(), 2);
    EXPECT_NEAR(scene->lowerLimits()[0], -4.01, 1e-12);
    EXPECT_NEAR(scene->upperLimits()[0], 3.99, 1e-12);
    EXPECT_NEAR(scene->robots()[0].base.translation().z(), 0.056, 1e-12);
}

TEST(InventorLoader, ReadsInventorAndVrml)
{
    TempDir dir;
    const auto cube = geometry::loadTriangleMesh(dir.write("c.iv", "#Inventor V2.1 ascii\nSeparator { Translation { translation 1 0 0 }\n"
                                                                   "Cube { width 0.2 height 0.4 depth 0.6 } }\n"),
                                                 Eigen::Vector3d::Ones());
    EXPECT_EQ(cube->triangles.size(), 12u);
    Eigen::Vector3d lo = cube->vertices[0], hi = cube->vertices[0];
    for (const auto& v : cube->vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(0.9, -0.2, -0.3), 1e-6)) << lo.transpose();
    EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(1.1, 0.2, 0.3), 1e-6)) << hi.transpose();
    const auto box = geometry::loadTriangleMesh(dir.write("b.wrl", "#VRML V2.0 utf8\nShape { geometry Box { size 1 2 3 } }\n"),
                                                Eigen::Vector3d(2, 2, 2));
    EXPECT_EQ(box->triangles.size(), 12u);
    // errors name the line; what reads other files is refused before Coin sees it
    try {
        geometry::loadTriangleMesh(dir.write("bad.iv", "#Inventor V2.1 ascii\nSeparator { Cube { width 1\n height foo } }\n"),
                                   Eigen::Vector3d::Ones());
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 3) << e.what();
    }
    EXPECT_THROW(geometry::loadTriangleMesh(dir.write("f.iv", "#Inventor V2.1 ascii\nFile { name \"/dev/zero\" }\n"), Eigen::Vector3d::Ones()),
                 InputError);
    std::string deep = "#Inventor V2.1 ascii\n";
    for (int i = 0; i < 100; ++i) deep += "Separator {";
    EXPECT_THROW(geometry::loadTriangleMesh(dir.write("deep.iv", deep), Eigen::Vector3d::Ones()), InputError);
}

// Coin reads past its arrays (or through a null node) where a shape's indices or counts exceed
// what it draws from; those are refused naming the node and field (fuzz_inventor found the first)
TEST(InventorLoader, RefusesShapesThatReachPastTheirData)
{
    TempDir dir;
    const std::string iv = "#Inventor V2.1 ascii\nSeparator { Coordinate3 { point [ 0 0 0, 1 0 0, 0 1 0, 1 1 0 ] }\n";
    const std::string vrml = "#VRML V2.0 utf8\nShape { geometry ";
    const std::string points = "coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0, 1 1 0 ] } ";
    const std::vector<std::pair<std::string, std::string>> bad = {
        {iv + "IndexedFaceSet { coordIndex [ 0, 600000, 2, -1 ] } }\n", "coordIndex[1]"},
        {iv + "IndexedFaceSet { coordIndex [ 0, -3, 2, -1 ] } }\n", "coordIndex[1]"},
        {iv + "FaceSet { numVertices [ 300 ] } }\n", "uses 300 vertices"},
        {iv + "FaceSet { startIndex 100 numVertices [ 3 ] } }\n", "startIndex 100"},
        {iv + "FaceSet { numVertices [ 2 ] } }\n", "numVertices[0]"},
        {"#Inventor V2.1 ascii\nSeparator { Coordinate3 { point [ 0 0 0, 1 0 0 ] } FaceSet { } }\n", "the rest of the coordinates"},
        {iv + "FaceSet { numVertices [ 3, -1 ] } }\n", "the rest of the coordinates: 1 vertices"},  // fuzz_inventor's second
        {iv + "TriangleStripSet { numVertices [ 30 ] } }\n", "uses 30 vertices"},
        {iv + "QuadMesh { verticesPerColumn 20 verticesPerRow 20 } }\n", "uses 400 vertices"},
        {iv + "Normal { vector [ 0 0 1 ] } NormalBinding { value PER_VERTEX_INDEXED }\n"
              "IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] normalIndex [ 0, 9, 0, -1 ] } }\n", "normalIndex[1]"},
        {iv + "Normal { vector [ 0 0 1 ] } NormalBinding { value PER_VERTEX }\n"
              "FaceSet { numVertices [ 3 ] } }\n", "3 vertices, 1 normals"},
        {iv + "IndexedTriangleStripSet { vertexProperty VertexProperty { vertex [ 0 0 0, 1 0 0, 0 1 0 ] }\n"
              "coordIndex [ 0, 1, 3, -1 ] } }\n", "coordIndex[2]"},
        {"#VRML V2.0 utf8#VRML V1.0 ascii\nSeparator { Coordinate3 { point [ 0 0 0, 1 0 0, 0 1 0 ] } "
         "IndexedFaceSet { coordIndex [ 0, 6, 2, -1 ] } }\n", "without its Coordinate"},  // fuzz_inventor's crash
        {vrml + "IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] } }\n", "without its Coordinate"},
        {vrml + "IndexedFaceSet { coord Normal { vector [ 0 0 1 ] } coordIndex [ 0, 0, 0, -1 ] } }\n", "without its Coordinate"},
        {vrml + "IndexedFaceSet { " + points + "coordIndex [ 0, 6, 2, -1 ] } }\n", "coordIndex[1]"},
        {vrml + "IndexedFaceSet { " + points + "coordIndex [ 0, 1, 2, -1 ] normal Normal { vector [ 0 0 1 ] } } }\n",
         "the normals' indices"},
        {vrml + "IndexedFaceSet { " + points + "coordIndex [ 0, 1, 2, -1 ] texCoord TextureCoordinate { point [ 0 0 ] } "
                "texCoordIndex [ 0, 0, 5, -1 ] } }\n", "texCoordIndex[2]"},
        {vrml + "ElevationGrid { xDimension 100 zDimension 100 height [ 1 2 3 ] } }\n", "3 heights"},
        {"#Inventor V2.1 ascii\nNurbsSurface { numUControlPoints 4 numVControlPoints 4 }\n", "NURBS"},
    };
    for (size_t i = 0; i < bad.size(); ++i) {
        const std::string file = dir.write("bad" + std::to_string(i) + (bad[i].first[1] == 'V' ? ".wrl" : ".iv"), bad[i].first);
        try {
            geometry::loadTriangleMesh(file, Eigen::Vector3d::Ones());
            ADD_FAILURE() << bad[i].first;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(bad[i].second), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
        }
    }
    // what fits reads as before: faces, strips, a quad mesh, per-face normals, lines skipped
    const std::vector<std::pair<std::string, size_t>> good = {
        {iv + "IndexedFaceSet { coordIndex [ 0, 1, 3, 2, -1 ] } }\n", 2},
        {iv + "FaceSet { numVertices [ 3 ] } TriangleStripSet { startIndex 0 numVertices [ 4 ] } }\n", 3},
        {iv + "QuadMesh { verticesPerColumn 2 verticesPerRow 2 } }\n", 2},
        {iv + "FaceSet { } }\n", 2},                         // numVertices -1: the rest, one quad
        {iv + "TriangleStripSet { numVertices [ -1 ] } }\n", 2},
        {iv + "Normal { vector [ 0 0 1 ] } NormalBinding { value PER_FACE }\n"
              "IndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] } LineSet { numVertices [ 40 ] } }\n", 1},
        {vrml + "IndexedFaceSet { " + points + "coordIndex [ 0, 1, 2, -1, 1, 3, 2, -1 ] normalPerVertex FALSE "
                "normal Normal { vector [ 0 0 1, 0 0 1 ] } } }\n", 2},
        {vrml + "ElevationGrid { xDimension 2 zDimension 2 height [ 0 0 0 0 ] } }\n", 2},
    };
    for (size_t i = 0; i < good.size(); ++i) {
        const std::string file = dir.write("good" + std::to_string(i) + (good[i].first[1] == 'V' ? ".wrl" : ".iv"), good[i].first);
        EXPECT_EQ(geometry::loadTriangleMesh(file, Eigen::Vector3d::Ones())->triangles.size(), good[i].second) << good[i].first;
    }
}

TEST(InventorLoader, KauthamsVrmlOneModel)
{
    const std::string wrl = test::sharedData("kautham/demos/models/robots/UR5/visual/AH_support.wrl");
    SINERGIA_REQUIRE_SHARED(wrl);
    const auto mesh = geometry::loadTriangleMesh(wrl, Eigen::Vector3d::Constant(0.001));
    EXPECT_EQ(mesh->triangles.size(), 1200u);
}

TEST(UrdfModels, ALinkWithOnlyAVisualCollidesWithIt)
{
    TempDir dir;
    const auto model = model::loadUrdf(dir.write("v.urdf", kBoxUrdf));
    ASSERT_EQ(model->links().size(), 1u);
    EXPECT_TRUE(model->links()[0].collidesWithVisual);
    ASSERT_EQ(model->links()[0].collisions.size(), 1u);
    EXPECT_EQ(model->links()[0].collisions[0].shape.kind, geometry::ShapeKind::Box);
}

TEST(ModelEdits, LockedJointsLeaveTheConfigurationAndKeepTheirPose)
{
    TempDir dir;
    const auto arm = model::loadUrdf(dir.write("arm.urdf", kArmUrdf));
    const auto locked = model::withLockedJoints(*arm, {{"j2", 0.7}});
    EXPECT_EQ(locked->dofCount(), 2);
    const Eigen::Vector3d q3(0.3, 0.7, 0.4);
    const Eigen::Vector2d q2(0.3, 0.4);
    std::vector<Eigen::Isometry3d> a, b;
    model::computeLinkPoses(*arm, Eigen::Isometry3d::Identity(), q3.data(), a);
    model::computeLinkPoses(*locked, Eigen::Isometry3d::Identity(), q2.data(), b);
    for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].isApprox(b[i], 1e-12));
    EXPECT_THROW(model::withLockedJoints(*arm, {{"j3", 5.0}}), std::invalid_argument);  // outside [0, 1]
    EXPECT_THROW(model::withLockedJoints(*arm, {{"nope", 0.0}}), std::invalid_argument);
    // base joints come first and carry the root
    const auto moving = model::withBaseJoints(*arm, {{"X", model::JointType::Prismatic, Eigen::Vector3d::UnitX(), -1, 1}});
    EXPECT_EQ(moving->dofCount(), 4);
    EXPECT_EQ(moving->dofNames()[0], "X");
    const Eigen::Vector4d q4(0.5, 0.3, 0.7, 0.4);
    model::computeLinkPoses(*moving, Eigen::Isometry3d::Identity(), q4.data(), b);
    EXPECT_TRUE(b.back().translation().isApprox(a.back().translation() + Eigen::Vector3d(0.5, 0, 0), 1e-12));
    // scale: lengths, not angles
    const auto big = model::scaled(*arm, 2.0);
    model::computeLinkPoses(*big, Eigen::Isometry3d::Identity(), q3.data(), b);
    EXPECT_TRUE(b.back().translation().isApprox(2.0 * a.back().translation(), 1e-12));
}

}  // namespace
}  // namespace sinergia
