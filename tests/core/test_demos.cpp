// Demonstrations: recordings, the virtual demonstrator, mapping onto the dual arm, BVH import,
// and the shape of seed 001's Tables I and III on the bundled scene.

#include "core/common/error.h"
#include "core/demos/bvh.h"
#include "core/demos/hand_chains.h"
#include "core/demos/mapping.h"
#include "core/demos/virtual_demonstrator.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/likeness.h"
#include "core/synergy/synergy_basis.h"

#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

namespace sinergia::demos {
namespace {

const std::string kScene = SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml";

std::shared_ptr<const scene::Scene> dualArm()
{
    static auto scene = scene::loadScene(kScene);
    return scene;
}

/// Bases of the bundled tasks from the virtual demonstrator (3 operators x 10 executions, seed 1).
const std::map<std::string, synergy::SynergyBasis>& bundledBases()
{
    static const auto bases = [] {
        std::map<std::string, synergy::SynergyBasis> out;
        const auto scene = dualArm();
        for (const char* name : {"assembly", "pouring", "box", "free"}) {
            const Recording recording = recordDemonstrations(*scene, *scene->task(name));
            const MappingResult mapped = mapRecording(*scene, recording, *scene->namedConfiguration("home"));
            out[name] = synergy::computeSynergyBasis(mapped.joints);
        }
        return out;
    }();
    return bases;
}

// The demonstrator is reproducible and seeded; a recording round-trips through its CSV.
TEST(VirtualDemonstrator, SeededAndRoundTrips)
{
    const auto scene = dualArm();
    DemonstratorOptions options;
    options.operators = 2;
    options.executions = 2;
    const Recording a = recordDemonstrations(*scene, *scene->task("assembly"), options);
    const Recording b = recordDemonstrations(*scene, *scene->task("assembly"), options);
    options.seed = 2;
    const Recording c = recordDemonstrations(*scene, *scene->task("assembly"), options);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    EXPECT_TRUE(a.samples[40].wrists[0].position.isApprox(b.samples[40].wrists[0].position, 0.0));
    EXPECT_FALSE(a.samples[40].wrists[0].position.isApprox(c.samples[40].wrists[0].position, 1e-9));
    // 50 Hz, several operators and executions
    EXPECT_NEAR(a.samples[1].time - a.samples[0].time, 0.02, 1e-12);
    EXPECT_EQ(a.samples.back().operatorId, 1);
    EXPECT_EQ(a.samples.back().execution, 1);

    const std::string file = test::scratchFile("rec.csv");
    writeRecordingCsv(file, a);
    const Recording back = readRecordingCsv(file);
    EXPECT_EQ(back.task, "assembly");
    ASSERT_EQ(back.samples.size(), a.samples.size());
    EXPECT_TRUE(back.samples[7].wrists[1].handPose().isApprox(a.samples[7].wrists[1].handPose(), 1e-8));
    EXPECT_THROW(recordDemonstrations(*scene, *scene->task("bottle")), InputError) << "Bottle has no demonstration";
}

// Malformed recordings are rejected with file and line, never silently.
TEST(Recording, RejectsMalformedRows)
{
    const auto scene = dualArm();
    DemonstratorOptions options;
    options.operators = 1;
    options.executions = 1;
    const std::string file = test::scratchFile("good.csv");
    writeRecordingCsv(file, recordDemonstrations(*scene, *scene->task("box"), options));
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    auto lineOfError = [&](int row, int column, const std::string& value) {
        auto copy = lines;
        std::vector<std::string> cells;
        std::stringstream stream(copy[size_t(row)]);
        for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
        cells[size_t(column)] = value;
        std::string joined;
        for (size_t i = 0; i < cells.size(); ++i) joined += (i ? "," : "") + cells[i];
        copy[size_t(row)] = joined;
        std::ofstream out(test::scratchFile("bad.csv"));
        for (const auto& l : copy) out << l << "\n";
        out.close();
        try {
            readRecordingCsv(test::scratchFile("bad.csv"));
        } catch (const InputError& e) {
            return e.line();
        }
        return -1;
    };
    // line 1 is the task comment, 2 the header, row k of the data is line k + 3
    EXPECT_EQ(lineOfError(10, 4, "nan"), 11) << "NaN position";
    EXPECT_EQ(lineOfError(12, 7, "2.0"), 13) << "non-unit quaternion";
    EXPECT_EQ(lineOfError(20, 1, "-1"), 21) << "time going backwards";
}

// Mapped samples reproduce the recorded hand poses by forward kinematics (1e-6 m and rad).
TEST(Mapping, MappedSamplesReproduceTheRecordedPoses)
{
    const auto scene = dualArm();
    DemonstratorOptions options;
    options.operators = 1;
    options.executions = 2;
    const Recording recording = recordDemonstrations(*scene, *scene->task("assembly"), options);
    const MappingResult result = mapRecording(*scene, recording, *scene->namedConfiguration("home"));
    EXPECT_EQ(result.samples, long(recording.samples.size()));
    EXPECT_EQ(result.mapped + result.unreachable, result.samples);
    EXPECT_EQ(result.unreachable, 0);
    ASSERT_EQ(result.joints.jointNames, scene->jointNames());
    const HandChains chains(*scene);
    for (Eigen::Index r = 0; r < result.joints.samples.rows(); r += 17) {
        const Eigen::VectorXd q = result.joints.samples.row(r).transpose();
        for (int h = 0; h < 2; ++h) {
            const Eigen::Isometry3d fk = chains.handPose(h, q);
            const Eigen::Isometry3d recorded = recording.samples[size_t(r)].wrists[size_t(h)].handPose();
            EXPECT_LT((fk.translation() - recorded.translation()).norm(), 1e-6);
            EXPECT_LT(Eigen::AngleAxisd(fk.linear().transpose() * recorded.linear()).angle(), 1e-6);
        }
    }
    // continuity: no joint jumps by more than 0.5 rad between consecutive samples of an execution
    for (Eigen::Index r = 1; r < result.joints.samples.rows(); ++r) {
        if (recording.samples[size_t(r)].execution != recording.samples[size_t(r - 1)].execution) continue;
        EXPECT_LT((result.joints.samples.row(r) - result.joints.samples.row(r - 1)).cwiseAbs().maxCoeff(), 0.5) << r;
    }
}

// An unreachable wrist is counted and listed, not invented.
TEST(Mapping, UnreachableSamplesAreCounted)
{
    const auto scene = dualArm();
    Recording recording;
    RecordingSample far;
    far.wrists[0].position = Eigen::Vector3d(-3.0, 0.0, 0.0);
    far.wrists[1].position = Eigen::Vector3d(0.2, 0.4, 0.4);
    recording.samples.push_back(far);
    const MappingResult result = mapRecording(*scene, recording, *scene->namedConfiguration("home"));
    EXPECT_EQ(result.unreachable, 1);
    EXPECT_EQ(result.mapped, 0);
    EXPECT_EQ(result.unreachableIds, std::vector<long long>{0});
}

// Table I's shape: few PMDs for the specific tasks, many for free movement.
TEST(BundledDemonstrations, TaskBasesNeedFewPmdsFreeMovementMany)
{
    const auto& bases = bundledBases();
    for (const char* task : {"assembly", "pouring", "box"}) {
        EXPECT_LE(bases.at(task).q, 3) << task;
        EXPECT_GT(bases.at(task).samples, 3000) << task;
    }
    EXPECT_GE(bases.at("free").q, 5);
    EXPECT_GT(bases.at("free").totalVariance(), bases.at("assembly").totalVariance());
    EXPECT_GT(bases.at("free").samples, 10000) << "seed 001: more than 10 000 samples";
}

// Table III's pattern: each task is far more like free movement than the tasks are like each other.
TEST(BundledDemonstrations, TasksAreFarMoreLikeFreeMovementThanLikeEachOther)
{
    const auto& bases = bundledBases();
    const std::vector<std::string> tasks = {"assembly", "pouring", "box"};
    double largestBetweenTasks = 0.0;
    for (size_t i = 0; i < tasks.size(); ++i)
        for (size_t j = i + 1; j < tasks.size(); ++j)
            largestBetweenTasks = std::max(largestBetweenTasks, synergy::likeness(bases.at(tasks[i]), bases.at(tasks[j])));
    for (const auto& task : tasks) {
        const double withFree = synergy::likeness(bases.at(task), bases.at("free"));
        EXPECT_GT(withFree, 100.0 * largestBetweenTasks) << task;
    }
}

// The CMU "drink soda" trial imports and maps onto the dual arm (skipped without shared data).
TEST(Bvh, CmuDrinkSodaImportsAndMaps)
{
    const std::string file = SINERGIA_SOURCE_DIR "/../shared/data/mocap_cmu/14_37.bvh";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << "shared/data not found: " << file;
    const BvhMotion motion = readBvh(file);
    EXPECT_EQ(motion.frames.rows(), 504);
    EXPECT_NEAR(motion.frameTime, 1.0 / 120.0, 1e-6);
    EXPECT_GE(motion.jointIndex("rHand"), 0);
    const auto scene = dualArm();
    const Recording recording = importBvh(*scene, file);
    EXPECT_NEAR(double(recording.samples.size()), 503.0 / 120.0 * 50.0, 2.0);
    const MappingResult mapped = mapRecording(*scene, recording, *scene->namedConfiguration("home"));
    EXPECT_GT(double(mapped.mapped), 0.9 * double(mapped.samples));
    // the wrists stay within arm's reach of the robot shoulders
    for (const auto& s : recording.samples)
        for (int h = 0; h < 2; ++h) EXPECT_LT((s.wrists[size_t(h)].position - Eigen::Vector3d(h ? 0.24 : -0.24, 0, 0.61)).norm(), 1.0);
}

// A BVH with a broken hierarchy names its line.
TEST(Bvh, MalformedFileNamesTheLine)
{
    const std::string file = test::scratchFile("broken.bvh");
    std::ofstream(file) << "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Wrotation\n}\n";
    try {
        readBvh(file);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 5);
    }
}

}  // namespace
}  // namespace sinergia::demos
