// Tests of core/scene: the dual-arm scene file, bare URDF scenes, configuration parsing and
// the location (file, line, field) of every scene-file error.

#include "core/common/error.h"
#include "core/scene/scene.h"
#include "core/scene/scene_links.h"
#include "core/scene/scene_loader.h"

#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <unistd.h>

namespace sinergia {
namespace {

namespace fs = std::filesystem;

const std::string kSourceDir = SINERGIA_SOURCE_DIR;
const std::string kDualArm = kSourceDir + "/scenes/dual_arm/scene.yaml";
const std::string kBundledUrdf = kSourceDir + "/scenes/robots/ur5_hand.urdf";

using test::TempDir;

/// The InputError that loading `path` throws (fails the test when none is thrown).
InputError loadError(const std::string& path)
{
    try {
        scene::loadScene(path);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError for " << path;
    return InputError("", 0, "", "");
}

/// First lines of a valid one-robot scene; the robot is lines 2-4.
std::string sceneHead()
{
    return "scene: bad\n"
           "robots:\n"
           "  - name: left\n"
           "    urdf: " + kBundledUrdf + "\n";
}

void expectLocation(const InputError& e, const std::string& file, int line, const std::string& field)
{
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
}

// The dual-arm scene: two robots, 12 qualified joints, its obstacles, objects and every
// named configuration of the seed's tasks, each within the limits.
TEST(SceneLoader, DualArmScene)
{
    auto scene = scene::loadScene(kDualArm);
    EXPECT_EQ(scene->name(), "dual_arm");
    EXPECT_EQ(scene->sourcePath(), kDualArm);
    ASSERT_EQ(scene->robots().size(), 2u);
    EXPECT_EQ(scene->robots()[0].name, "left");
    EXPECT_EQ(scene->robots()[1].name, "right");
    EXPECT_EQ(scene->robots()[0].dofOffset, 0);
    EXPECT_EQ(scene->robots()[1].dofOffset, 6);
    EXPECT_EQ(scene->robotIndex("right"), 1);
    EXPECT_EQ(scene->robotIndex("middle"), -1);
    EXPECT_EQ(scene->dofCount(), 12);
    ASSERT_EQ(scene->jointNames().size(), 12u);
    EXPECT_EQ(scene->jointNames()[0], "left/shoulder_pan_joint");
    EXPECT_EQ(scene->jointNames()[1], "left/shoulder_lift_joint");
    EXPECT_EQ(scene->jointNames()[5], "left/wrist_3_joint");
    EXPECT_EQ(scene->jointNames()[6], "right/shoulder_pan_joint");
    EXPECT_EQ(scene->jointNames()[11], "right/wrist_3_joint");
    EXPECT_DOUBLE_EQ(scene->motionResolution(), 0.02);
    EXPECT_NEAR((scene->robots()[0].base.translation() - Eigen::Vector3d(-0.2396, 0.0, 0.6099)).norm(), 0.0, 1e-12);

    ASSERT_EQ(scene->obstacles().size(), 3u);
    EXPECT_EQ(scene->obstacles()[0].name, "torso");
    EXPECT_FALSE(scene->obstacles()[0].graspable);
    EXPECT_EQ(scene->objects().size(), 7u);
    for (const auto& object : scene->objects()) EXPECT_TRUE(object.graspable) << object.name;
    ASSERT_EQ(scene->allowedCollisions().size(), 1u);
    EXPECT_EQ(scene->allowedCollisions()[0], std::make_pair(std::string("bottle"), std::string("cap")));

    const char* names[] = {"home",         "assembly_start", "assembly_goal", "pouring_start",
                           "pouring_goal", "box_start",      "box_goal",      "bottle_start",
                           "bottle_goal",  "free_start",     "free_goal"};
    ASSERT_EQ(scene->namedConfigurations().size(), std::size(names));
    for (size_t i = 0; i < std::size(names); ++i) {
        EXPECT_EQ(scene->namedConfigurations()[i].first, names[i]);  // file order
        auto q = scene->namedConfiguration(names[i]);
        ASSERT_TRUE(q.has_value()) << names[i];
        EXPECT_EQ(q->size(), 12);
        EXPECT_TRUE(scene->withinLimits(*q)) << names[i];
    }
    EXPECT_FALSE(scene->namedConfiguration("zero").has_value());
    // per-robot values land at the robot's offset
    const Eigen::VectorXd home = *scene->namedConfiguration("home");
    EXPECT_DOUBLE_EQ(home[0], 2.4386);
    EXPECT_DOUBLE_EQ(home[6], -2.4386);
    EXPECT_DOUBLE_EQ(home[11], 2.5374);
}

// A bare URDF loads as a one-robot scene with its zero configuration named "zero".
TEST(SceneLoader, BareUrdf)
{
    auto scene = scene::loadScene(kBundledUrdf);
    ASSERT_EQ(scene->robots().size(), 1u);
    EXPECT_EQ(scene->robots()[0].name, "ur5_hand");
    EXPECT_EQ(scene->dofCount(), 6);
    EXPECT_EQ(scene->jointNames()[0], "ur5_hand/shoulder_pan_joint");
    EXPECT_TRUE(scene->obstacles().empty());
    EXPECT_TRUE(scene->objects().empty());
    auto zero = scene->namedConfiguration("zero");
    ASSERT_TRUE(zero.has_value());
    EXPECT_EQ(*zero, Eigen::VectorXd::Zero(6));
}

// A missing file names itself.
TEST(SceneLoader, MissingFile)
{
    TempDir dir;
    const std::string path = dir.path("absent.yaml");
    expectLocation(loadError(path), path, 0, "");
}

// No 'robots' field: the error is on the root map (line 1), field 'robots'.
TEST(SceneErrors, MissingRobots)
{
    TempDir dir;
    const std::string path = dir.write("scene.yaml", "scene: bad\nobstacles: []\n");
    expectLocation(loadError(path), path, 1, "robots");
}

// A typo in a robot's keys ('bse' for 'base') is reported at that key.
TEST(SceneErrors, RobotKeyTypo)
{
    TempDir dir;
    const std::string path = dir.write("scene.yaml", sceneHead() + "    bse: {position: [0, 0, 0]}\n");
    const InputError e = loadError(path);
    expectLocation(e, path, 5, "robots[0].bse");
    EXPECT_NE(e.message().find("unknown field"), std::string::npos) << e.what();
}

// An unknown top-level key is reported at that key.
TEST(SceneErrors, TopLevelKeyTypo)
{
    TempDir dir;
    const std::string path = dir.write("scene.yaml", sceneHead() + "obstacle: []\n");
    expectLocation(loadError(path), path, 5, "obstacle");
}

// An unknown shape is reported at the shape's value.
TEST(SceneErrors, UnknownShape)
{
    TempDir dir;
    const std::string path = dir.write("scene.yaml", sceneHead() +
                                                         "obstacles:\n"
                                                         "  - name: thing\n"
                                                         "    shape: cone\n"
                                                         "    radius: 0.1\n");
    const InputError e = loadError(path);
    expectLocation(e, path, 7, "obstacles[0].shape");
    EXPECT_NE(e.message().find("cone"), std::string::npos) << e.what();
}

// A configuration with the wrong number of values, as a list and per robot.
TEST(SceneErrors, ConfigurationWrongCount)
{
    TempDir dir;
    const std::string list = dir.write("list.yaml", sceneHead() +
                                                        "configurations:\n"
                                                        "  home: [0, 0, 0, 0, 0]\n");
    const InputError e = loadError(list);
    expectLocation(e, list, 6, "configurations.home");
    EXPECT_NE(e.message().find("expected 6 numbers, got 5"), std::string::npos) << e.what();

    const std::string perRobot = dir.write("map.yaml", sceneHead() +
                                                           "configurations:\n"
                                                           "  home: {left: [0, 0, 0]}\n");
    expectLocation(loadError(perRobot), perRobot, 6, "configurations.home.left");
}

// A configuration outside the joint limits names the joint.
TEST(SceneErrors, ConfigurationOutOfLimits)
{
    TempDir dir;
    const std::string path = dir.write("scene.yaml", sceneHead() +
                                                         "configurations:\n"
                                                         "  home: [0, 0, 0, 0, 0, 0]\n"
                                                         "  far: [0, 0, 4.0, 0, 0, 0]\n");
    const InputError e = loadError(path);
    expectLocation(e, path, 7, "configurations.far");
    EXPECT_NE(e.message().find("left/elbow_joint"), std::string::npos) << e.what();
}

// A YAML syntax error gives the line of the error.
TEST(SceneErrors, YamlSyntax)
{
    TempDir dir;
    const std::string path = dir.write("scene.yaml", sceneHead() +
                                                         "obstacles:\n"
                                                         "  - {name: thing, shape: box, size: [1, 1, 1]\n"
                                                         "configurations: {}\n");
    const InputError e = loadError(path);
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.message().find("YAML syntax error"), std::string::npos) << e.what();
    // the flow map opened on line 6 is not closed: yaml-cpp notices on line 7
    EXPECT_EQ(e.line(), 7) << e.what();

    const std::string colon = dir.write("colon.yaml", "scene: bad\nrobots: a: b\n");
    const InputError c = loadError(colon);
    expectLocation(c, colon, 2, "");
    EXPECT_NE(c.message().find("YAML syntax error"), std::string::npos) << c.what();
}

// A value that is not a number is reported with its full path.
TEST(SceneErrors, NonNumericValue)
{
    TempDir dir;
    const std::string path = dir.write("scene.yaml", sceneHead() + "    base: {position: [0, abc, 0]}\n");
    const InputError e = loadError(path);
    expectLocation(e, path, 5, "robots[0].base.position[1]");
    EXPECT_NE(e.message().find("abc"), std::string::npos) << e.what();
}

// A robot whose URDF does not exist is reported at its 'urdf' field.
TEST(SceneErrors, MissingUrdf)
{
    TempDir dir;
    const std::string path = dir.write("scene.yaml", "scene: bad\n"
                                                     "robots:\n"
                                                     "  - name: left\n"
                                                     "    urdf: no_such_robot.urdf\n");
    const InputError e = loadError(path);
    expectLocation(e, path, 4, "robots[0].urdf");
    EXPECT_NE(e.message().find("no_such_robot.urdf"), std::string::npos) << e.what();
}

// Two robots with one name are rejected.
TEST(SceneErrors, DuplicateRobotName)
{
    TempDir dir;
    const std::string path = dir.write("scene.yaml", sceneHead() +
                                                         "  - name: left\n"
                                                         "    urdf: " + kBundledUrdf + "\n");
    const InputError e = loadError(path);
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.field(), "robots");
}

// parseConfiguration accepts a name or exactly dofCount comma-separated numbers.
TEST(ParseConfiguration, NamesAndNumbers)
{
    auto scene = scene::loadScene(kDualArm);
    const Eigen::VectorXd home = *scene->namedConfiguration("home");
    EXPECT_EQ(scene->parseConfiguration("home", "start"), home);
    EXPECT_EQ(scene->parseConfiguration("pouring_goal", "goal"), *scene->namedConfiguration("pouring_goal"));

    std::ostringstream text;
    text.precision(17);
    for (int i = 0; i < home.size(); ++i) text << (i ? "," : "") << home[i];
    EXPECT_EQ(scene->parseConfiguration(text.str(), "start"), home);
    EXPECT_EQ(scene->parseConfiguration("0,0,0,0,0,0,0,0,0,0,0,-1e-3", "start")[11], -1e-3);
}

// parseConfiguration throws InputError naming the field for anything else.
TEST(ParseConfiguration, Garbage)
{
    auto scene = scene::loadScene(kDualArm);
    for (const std::string bad : {"home,1", "homer", "", "1,2,3", "0,0,0,0,0,0,0,0,0,0,0,0,0", "0,0,0,0,0,0,0,0,0,0,0,x",
                                  "0,0,0,0,0,,0,0,0,0,0,0", "0,0,0,0,0,0,0,0,0,0,0,nan", "0,0,0,0,0,0,0,0,0,0,0,1e999"}) {
        try {
            scene->parseConfiguration(bad, "goal");
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), "goal") << bad;
            EXPECT_TRUE(e.file().empty()) << bad;
        }
    }
}

TEST(SceneLinks, FindLinkNamesWhatIsWrong)
{
    auto scene = scene::loadScene(kDualArm);
    const scene::LinkRef ref = scene::findLink(*scene, "right/tcp", "--link");
    EXPECT_EQ(ref.robot, 1);
    EXPECT_EQ(scene->robots()[1].model->links()[ref.link].name, "tcp");
    for (const char* bad : {"tcp", "middle/tcp", "right/no_link"}) {
        try {
            scene::findLink(*scene, bad, "--link");
            ADD_FAILURE() << "no InputError for " << bad;
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), "--link") << bad;
        }
    }
}

TEST(SceneLinks, IkSolutionsReachTheTargetAndKeepTheOtherArm)
{
    auto scene = scene::loadScene(kDualArm);
    const Eigen::VectorXd home = *scene->namedConfiguration("home");
    const Eigen::VectorXd goal = *scene->namedConfiguration("assembly_goal");
    const scene::LinkRef ref = scene::findLink(*scene, "left/tcp", "link");
    const Eigen::Isometry3d target = scene::linkPose(*scene, goal, ref);
    const scene::LinkIkSolutions ik = scene::solveLinkIk(*scene, ref, target, home);
    EXPECT_EQ(ik.method, "ur5-analytic");
    ASSERT_FALSE(ik.configs.empty());
    bool foundGoal = false;
    for (const auto& q : ik.configs) {
        EXPECT_TRUE(scene::linkPose(*scene, q, ref).isApprox(target, 1e-6));
        EXPECT_TRUE(q.tail(6) == home.tail(6));  // the right arm keeps the reference
        foundGoal = foundGoal || (q.head(6) - goal.head(6)).norm() < 1e-6;
    }
    EXPECT_TRUE(foundGoal);
}

}  // namespace
}  // namespace sinergia
