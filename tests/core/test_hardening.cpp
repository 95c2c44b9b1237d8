// Hardening (issue 18): limits that keep every read bounded, planners that cannot abort in
// low-dimensional spaces, motion checks that never skip a state, writes that leave no
// temporary files. The malformed files themselves are in the corpus test (tests/corpus).

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/json_file.h"
#include "core/model/urdf_loader.h"
#include "core/planning/motion_planner.h"
#include "core/planning/path_io.h"
#include "core/planning/path_validator.h"
#include "core/planning/planner_registry.h"
#include "core/planning/planning_space.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/velocity_partition.h"
#include "core/trajectory/exporters.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {
using namespace sinergia;
namespace fs = std::filesystem;
using test::TempDir;

/// A planar arm of `joints` revolute joints (1 or 2) about x, links 0.5 m long, for spaces of
/// low dimension.
std::string planarArm(const TempDir& dir, int joints)
{
    std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"planar\">\n<link name=\"l0\"/>\n";
    for (int j = 1; j <= joints; ++j) {
        urdf += "<link name=\"l" + std::to_string(j) +
                "\"><collision><origin xyz=\"0 0 0.25\"/><geometry><box size=\"0.05 0.05 0.5\"/></geometry></collision></link>\n";
        urdf += "<joint name=\"j" + std::to_string(j) + "\" type=\"revolute\"><parent link=\"l" + std::to_string(j - 1) +
                "\"/><child link=\"l" + std::to_string(j) + "\"/><origin xyz=\"0 0 " + (j == 1 ? "0" : "0.5") +
                "\"/><axis xyz=\"1 0 0\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>\n";
    }
    return dir.write("planar" + std::to_string(joints) + ".urdf", urdf + "</robot>\n");
}

// KPIECE1, BKPIECE1 and SBL grid a projection of the space; in 1 and 2 dimensions OMPL 1.5's
// default projection aborted the process. Every registry planner plans there now.
TEST(LowDimensionalSpaces, EveryPlannerPlansIn1And2Dimensions)
{
    TempDir dir;
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    for (int joints : {1, 2}) {
        const auto scene = scene::loadScene(planarArm(dir, joints));
        const collision::CollisionWorld world(scene);
        const planning::JointSpace space(*scene);
        const Eigen::VectorXd start = Eigen::VectorXd::Constant(joints, -0.5), goal = Eigen::VectorXd::Constant(joints, 0.5);
        for (const auto& name : registry.names()) {
            planning::PlanRequest request;
            request.planner = name;
            request.timeLimit = 0.5;
            if (registry.find(name)->field != planning::PlannerInfo::Field::None)  // a field along start -> goal
                request.synergyField = std::make_shared<const synergy::VelocityPartition>(
                    synergy::uniformPartition(scene->jointNames(), scene->lowerLimits(), scene->upperLimits(), goal - start));
            const planning::PlanResult result = planning::planMotion(world, space, registry, start, goal, request);
            EXPECT_TRUE(result.status == planning::PlanStatus::Exact || result.status == planning::PlanStatus::Timeout ||
                        result.status == planning::PlanStatus::Approximate)
                << name << " in " << joints << "-D";
            if (name == "KPIECE1" || name == "BKPIECE1" || name == "SBL") {
                EXPECT_TRUE(result.solved()) << name << " in " << joints << "-D";
            }
        }
    }
}

// The number of states of a segment is computed without overflow; past the cap a segment is
// never called free unchecked.
TEST(MotionSteps, NoOverflowAndACap)
{
    EXPECT_EQ(motionSteps(0.0, 0.02), 1);
    EXPECT_EQ(motionSteps(0.1, 0.02), 5);
    EXPECT_EQ(motionSteps(0.1000001, 0.02), 6);
    EXPECT_EQ(motionSteps(1.0, 1e-10), limits::kMaxMotionSteps + 1);
    EXPECT_EQ(motionSteps(1e300, 1e-300), limits::kMaxMotionSteps + 1);
    EXPECT_EQ(motionSteps(std::numeric_limits<double>::infinity(), 0.02), limits::kMaxMotionSteps + 1);
}

// At a resolution of 1e-10 the step count used to overflow to one check per segment, and a
// path through the box of the single-arm scene came out valid. Resolutions that fine are
// refused, and a segment too long to check at its resolution is not valid.
TEST(MotionSteps, ValidationNeverSkipsThroughABox)
{
    const auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/single_arm/scene.yaml");
    const collision::CollisionWorld world(scene);
    planning::JointPath path;
    path.jointNames = scene->jointNames();
    path.waypoints = {*scene->namedConfiguration("start"), *scene->namedConfiguration("goal")};
    // straight from start to goal goes through the box on the table
    EXPECT_FALSE(planning::validatePath(world, path, scene->motionResolution()).valid);
    EXPECT_THROW(planning::validatePath(world, path, 1e-10), InputError);
    std::uint64_t checks = 0;
    collision::CollisionContext context(world);
    EXPECT_FALSE(planning::segmentFree(world, context, path.waypoints[0], path.waypoints[1], 1e-9, checks));
    EXPECT_EQ(checks, 0u);
}

// Special files are refused before a byte is read; so are files over their limit.
TEST(InputFiles, SpecialFilesAndSizes)
{
    TempDir dir;
    EXPECT_THROW(readTextFile("/dev/zero"), InputError);
    EXPECT_THROW(readTextFile(dir.path("")), InputError);
    const std::string fifo = dir.path("fifo");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const auto begin = std::chrono::steady_clock::now();
    EXPECT_THROW(readTextFile(fifo), InputError);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(), 1.0);
    const std::string big = dir.write("big.json", std::string(1000, ' '));
    EXPECT_THROW(readTextFile(big, 999), InputError);
    EXPECT_EQ(readTextFile(big, 1000).size(), 1000u);
    try {
        readTextFile("/dev/zero");
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "/dev/zero");
    }
}

// JSON: nesting, overflow and wrong types are InputErrors naming the file and field.
TEST(JsonFiles, LimitsAndTypes)
{
    EXPECT_THROW(parseJsonText(std::string(100000, '[') + std::string(100000, ']'), "deep.json"), InputError);
    EXPECT_NO_THROW(parseJsonText(std::string(limits::kMaxNestingDepth, '[') + std::string(limits::kMaxNestingDepth, ']'), "ok.json"));
    EXPECT_THROW(parseJsonText("[1e400]", "big.json"), InputError);
    const JsonFields fields("f.json");
    try {
        fields.integer(nlohmann::json("two"), "q", 1, 12);
        FAIL() << "a text q was taken";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "f.json");
        EXPECT_EQ(e.field(), "q");
    }
    EXPECT_THROW(fields.integer(nlohmann::json(1.5), "q", 1, 12), InputError);
    EXPECT_EQ(fields.integer(nlohmann::json(2.0), "q", 1, 12), 2);
    EXPECT_THROW(fields.names(nlohmann::json::array({"a", "a"}), "joint_names", 10), InputError);
    EXPECT_TRUE(isValidUtf8("caf\xc3\xa9"));
    EXPECT_FALSE(isValidUtf8("caf\xe9"));
    EXPECT_FALSE(isValidUtf8("\xc0\xaf"));  // overlong
    EXPECT_FALSE(isValidUtf8("\xed\xa0\x80"));  // a surrogate
    EXPECT_EQ(dumpJson(nlohmann::json("\xff")), "\"\xef\xbf\xbd\"");
}

// Atomic writes: a folder as the target is named as such; no temporary file is left on an
// error; temporary files of writers that no longer run are removed.
TEST(AtomicWrites, NoTemporaryFilesLeft)
{
    TempDir dir;
    try {
        writeFileAtomically(dir.path(""), "x");
        FAIL() << "wrote over a folder";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("folder"), std::string::npos) << e.what();
    }
    EXPECT_THROW(writeFileAtomically(dir.path("missing/file.json"), "x"), InputError);
    // a writer killed in its window: a child that exits leaves a PID that no longer runs
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    const std::string target = dir.path("file.json");
    const std::string stale = target + ".tmp-" + std::to_string(child);
    dir.write("file.json.tmp-" + std::to_string(child), "half a file");
    const std::string live = target + ".tmp-1";  // init runs: not ours to remove
    dir.write("file.json.tmp-1", "someone else's");
    writeFileAtomically(target, "whole");
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_TRUE(fs::exists(live));
    EXPECT_EQ(readTextFile(target), "whole");
    int files = 0;
    for (const auto& entry : fs::directory_iterator(dir.path(""))) files += entry.is_regular_file();
    EXPECT_EQ(files, 2);  // the file and the live writer's
}

TEST(AtomicWrites, SpecialFilesAreWrittenInPlaceAndLinksKept)
{
    TempDir dir;
    // /dev/full stays a device: the write fails, nothing replaces it
    try {
        writeFileAtomically("/dev/full", "x");
        FAIL() << "wrote to /dev/full";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("space"), std::string::npos) << e.what();
    }
    struct stat info {};
    ASSERT_EQ(::stat("/dev/full", &info), 0);
    EXPECT_TRUE(S_ISCHR(info.st_mode));
    writeFileAtomically("/dev/null", "x");
    ASSERT_EQ(::stat("/dev/null", &info), 0);
    EXPECT_TRUE(S_ISCHR(info.st_mode));
    // a FIFO nobody reads is refused at once, not waited on
    const std::string fifo = dir.path("fifo");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    try {
        writeFileAtomically(fifo, "x");
        FAIL() << "wrote to a FIFO without a reader";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no process reads"), std::string::npos) << e.what();
    }
    ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
    EXPECT_TRUE(S_ISFIFO(info.st_mode));
    // the process's own stream is written to, whatever it is open on: a file opened for
    // appending is appended to, not replaced
    {
        const std::string log = dir.path("log.txt");
        dir.write("log.txt", "old line\n");
        const int saved = ::dup(2);
        const int appended = ::open(log.c_str(), O_WRONLY | O_APPEND);
        ASSERT_GE(appended, 0);
        ::dup2(appended, 2);
        writeFileAtomically("/dev/stderr", "new line\n");
        ::dup2(saved, 2);
        ::close(appended);
        ::close(saved);
        EXPECT_EQ(readTextFile(log), "old line\nnew line\n");
    }
    // a symbolic link stays a link; the file it names gets the contents
    dir.write("real.json", "old");
    const std::string link = dir.path("link.json");
    fs::create_symlink(dir.path("real.json"), link);
    writeFileAtomically(link, "new");
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(readTextFile(dir.path("real.json")), "new");
    fs::create_symlink(dir.path("missing.json"), dir.path("dangling.json"));
    EXPECT_THROW(writeFileAtomically(dir.path("dangling.json"), "x"), InputError);
    EXPECT_TRUE(fs::is_symlink(dir.path("dangling.json")));
}

// A URDF whose joints close a cycle (or join a link to itself) is refused; urdfdom's model of it
// holds itself by shared pointers and leaked (found by fuzz_urdf; the ASan build checks leaks).
TEST(UrdfFiles, CyclesAreRefusedAndFreed)
{
    TempDir dir;
    const std::string link = "<link name=\"a\"><collision><geometry><box size=\"0.1 0.1 0.1\"/></geometry></collision></link>";
    const std::string joint = "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"a\"/></joint>";
    EXPECT_THROW(model::loadUrdf(dir.write("self.urdf", "<robot name=\"r\">" + link + joint + "</robot>")), InputError);
    std::string deep = "<robot name=\"r\">";
    for (int i = 0; i < 200000; ++i) deep += "<a>";
    for (int i = 0; i < 200000; ++i) deep += "</a>";
    EXPECT_THROW(model::loadUrdf(dir.write("deep.urdf", deep + "</robot>")), InputError);
}

// The trajectory readers no CLI command uses (CSV, ROS YAML) check what every trajectory must
// be: times that increase by at least the shortest period, finite values, each joint once.
TEST(TrajectoryFiles, CsvAndRosYamlAreChecked)
{
    TempDir dir;
    EXPECT_NO_THROW(trajectory::readTrajectoryCsv(dir.write("ok.csv", "time_from_start,a,b\n0,0,0\n0.01,0.1,0.1\n")));
    EXPECT_THROW(trajectory::readTrajectoryCsv(dir.write("back.csv", "time_from_start,a,b\n0,0,0\n0.02,0,0\n0.01,0,0\n")),
                 InputError);
    EXPECT_THROW(trajectory::readTrajectoryCsv(dir.write("tiny.csv", "time_from_start,a\n0,0\n8e-12,0\n")), InputError);
    EXPECT_THROW(trajectory::readTrajectoryCsv(dir.write("twice.csv", "time_from_start,a,a\n0,0,0\n")), InputError);
    const std::string point = "  - {positions: [0], velocities: [0], accelerations: [0], time_from_start: {sec: 0, nanosec: 0}}\n";
    EXPECT_NO_THROW(trajectory::readRosJointTrajectoryYaml(dir.write("ok.yaml", "joint_names: [a]\npoints:\n" + point)));
    EXPECT_THROW(trajectory::readRosJointTrajectoryYaml(dir.write("dup.yaml", "joint_names: [a]\njoint_names: [b]\npoints:\n" + point)),
                 InputError);
    EXPECT_THROW(trajectory::readRosJointTrajectoryYaml(dir.write("same.yaml", "joint_names: [a]\npoints:\n" + point + point)),
                 InputError);
    EXPECT_THROW(trajectory::readRosJointTrajectoryYaml("/dev/zero"), InputError);
}

// metadata.scene opens from any working folder: absolute as plan writes it, or relative to the
// path file's folder.
TEST(PathFiles, SceneResolvesFromTheFilesFolder)
{
    TempDir dir;
    planning::PathFile file;
    file.metadata["scene"] = "scene.yaml";
    dir.write("scene.yaml", "scene: x\n");
    const std::string path = dir.path("path.json");
    EXPECT_EQ(planning::resolveScenePath(file, path), dir.path("scene.yaml"));
    file.metadata["scene"] = "/elsewhere/scene.yaml";
    EXPECT_EQ(planning::resolveScenePath(file, path), "/elsewhere/scene.yaml");
    EXPECT_TRUE(fs::path(planning::absoluteScenePath("scenes/dual_arm/scene.yaml")).is_absolute());
}

}  // namespace
