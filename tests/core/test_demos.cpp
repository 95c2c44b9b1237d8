// Demonstrations: recordings, the virtual demonstrator, mapping onto the dual arm, BVH import,
// and the shape of seed 001's Tables I and III on the bundled scene.

#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/demos/bvh.h"
#include "core/scene/hand_chains.h"
#include "core/demos/mapping.h"
#include "core/demos/virtual_demonstrator.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/likeness.h"
#include "core/synergy/synergy_basis.h"

#include "tests/support/shared_data.h"
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace sinergia::demos {
namespace {

namespace fs = std::filesystem;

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
    const scene::HandChains chains(*scene);
    for (Eigen::Index r = 0; r < result.joints.samples.rows(); r += 17) {
        const Eigen::VectorXd q = result.joints.samples.row(r).transpose();
        for (int h = 0; h < 2; ++h) {
            const Eigen::Isometry3d fk = chains.handPose(h, q);
            const Eigen::Isometry3d recorded = recording.samples[size_t(r)].wrists[size_t(h)].handPose();
            EXPECT_LT((fk.translation() - recorded.translation()).norm(), 1e-6);
            EXPECT_LT(Eigen::AngleAxisd(fk.linear().transpose() * recorded.linear()).angle(), 1e-6);
        }
    }
    // one run per execution here: the demonstrator's arms never leave their branch
    EXPECT_EQ(result.runs, 2);
    EXPECT_EQ(result.splits, 0);
    EXPECT_LE(result.largestStep, 0.5);
}

/// Every run of a mapped table is continuous: no joint moves more than maxJointSpeed * dt
/// between two of its samples, a run never spans two executions, runs are numbered from 0 in
/// each execution, and the counts agree with the table.
void expectContinuousRuns(const MappingResult& mapped, const std::string& what)
{
    const synergy::JointTable& table = mapped.joints;
    ASSERT_EQ(table.runs.size(), size_t(table.samples.rows())) << what;
    ASSERT_EQ(table.times.size(), size_t(table.samples.rows())) << what;
    const auto runs = synergy::tableRuns(table);
    EXPECT_EQ(long(runs.size()), mapped.runs) << what;
    std::set<std::pair<int, int>> executions;
    for (const auto& run : runs) {
        const synergy::RunId& id = table.runs[size_t(run.begin)];
        const bool first = executions.insert({id.operatorId, id.execution}).second;
        EXPECT_EQ(id.run == 0, first) << what << ": runs are numbered from 0 in each execution";
        for (Eigen::Index i = run.begin + 1; i < run.end; ++i) {
            const double dt = table.times[size_t(i)] - table.times[size_t(i - 1)];
            const double step = (table.samples.row(i) - table.samples.row(i - 1)).cwiseAbs().maxCoeff();
            ASSERT_LE(step, kMaxJointSpeed * dt + 1e-9) << what << ", row " << i;
        }
    }
    EXPECT_EQ(mapped.splits, mapped.runs - long(executions.size())) << what;
    long long byReason = 0;
    for (long long n : mapped.splitsBy) byReason += n;
    EXPECT_EQ(byReason, mapped.splits) << what;
    EXPECT_EQ(mapped.mapped + mapped.dropped, mapped.samples) << what;
}

// For every bundled task and three demonstrator seeds, mapped as `demo map` does and as the
// bases are (collision-aware, colliding samples left out): every run is continuous.
TEST(Mapping, RunsAreContinuousForEveryTaskAndSeed)
{
    const auto scene = dualArm();
    for (const char* name : {"assembly", "pouring", "box", "free"}) {
        const scene::TaskDefinition& task = *scene->task(name);
        const collision::CollisionWorld world(scene->forTask(task));
        for (std::uint32_t seed : {1u, 2u, 3u}) {
            DemonstratorOptions options;
            options.operators = 1;
            options.executions = 3;
            options.seed = seed;
            const Recording recording = recordDemonstrations(*scene, task, options);
            const std::string what = std::string(name) + " seed " + std::to_string(seed);
            expectContinuousRuns(mapRecording(*scene, recording, *scene->namedConfiguration("home")), what);
            MappingOptions aware;
            aware.world = &world;
            aware.dropColliding = true;
            expectContinuousRuns(mapRecording(*scene, recording, *scene->namedConfiguration("home"), aware), what + " (collision-aware)");
        }
    }
}

/// Two executions in which the left hand turns about its own axis by +-1.2 rad from home's
/// pose, 0.02 rad a sample at 50 Hz, the right hand still: home's left wrist_3 is -2.54 rad,
/// so one of the two turns takes it past -pi, out of the bundled UR5's limits.
Recording turningLeftWrist(const scene::Scene& scene)
{
    const scene::HandChains chains(scene);
    const Eigen::VectorXd home = *scene.namedConfiguration("home");
    Recording recording;
    long long id = 0;
    for (int execution = 0; execution < 2; ++execution)
        for (int k = 0; k <= 60; ++k) {
            RecordingSample sample;
            sample.id = id++;
            sample.time = 0.02 * k;
            sample.execution = execution;
            for (int h = 0; h < 2; ++h) {
                Eigen::Isometry3d pose = chains.handPose(h, home);
                if (h == 0) pose.rotate(Eigen::AngleAxisd((execution ? 1 : -1) * 0.02 * k, Eigen::Vector3d::UnitZ()));
                sample.wrists[size_t(h)].position = pose.translation();
                sample.wrists[size_t(h)].orientation = Eigen::Quaterniond(pose.linear());
            }
            recording.samples.push_back(sample);
        }
    return recording;
}

// A wrist path that forces the branch out of its limits is split there, not jumped: the split
// is counted with its reason, arm and joint, and the next run goes on from the solution nearest
// the last good sample.
TEST(Mapping, BranchLeavingItsLimitsIsSplit)
{
    const auto scene = dualArm();
    const Recording recording = turningLeftWrist(*scene);
    const MappingResult result = mapRecording(*scene, recording, *scene->namedConfiguration("home"));
    EXPECT_EQ(result.mapped, result.samples);
    EXPECT_EQ(result.runs, 3);
    ASSERT_EQ(result.splits, 1);
    EXPECT_EQ(result.splitsBy[size_t(SplitReason::Limits)], 1);
    const RunSplit& split = result.splitList.front();
    EXPECT_EQ(split.reason, SplitReason::Limits);
    EXPECT_EQ(split.hand, 0);
    EXPECT_EQ(split.joint, "left/wrist_3_joint");
    EXPECT_GT(split.step, 0.5);
    expectContinuousRuns(result, "turning wrist");
    // without the bound (a speed no data reaches), the same recording jumps inside one run
    MappingOptions unbounded;
    unbounded.maxJointSpeed = 1e6;
    const MappingResult jumped = mapRecording(*scene, recording, *scene->namedConfiguration("home"), unbounded);
    EXPECT_EQ(jumped.splits, 0);
    EXPECT_GT(jumped.largestStep, 1.0);
}

// With the real UR5's +-2 pi limits the same turn goes on without a split.
TEST(Mapping, WiderLimitsKeepTheRunAndTheAdjustmentKeepsItContinuous)
{
    test::TempDir dir;
    std::ifstream urdfIn(SINERGIA_SOURCE_DIR "/scenes/robots/ur5_hand.urdf");
    std::string urdf((std::istreambuf_iterator<char>(urdfIn)), std::istreambuf_iterator<char>());
    auto replaceAll = [](std::string& text, const std::string& from, const std::string& to) {
        for (size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to);
    };
    replaceAll(urdf, "lower=\"-3.14159265359\" upper=\"3.14159265359\"", "lower=\"-6.28318530718\" upper=\"6.28318530718\"");
    fs::create_directories(dir.path("robots"));
    std::ofstream(dir.path("robots/ur5_wide.urdf")) << urdf;
    std::ifstream sceneIn(kScene);
    std::string yaml((std::istreambuf_iterator<char>(sceneIn)), std::istreambuf_iterator<char>());
    replaceAll(yaml, "../robots/ur5_hand.urdf", "robots/ur5_wide.urdf");
    replaceAll(yaml, "velocity_partition: free.partition.json", "");
    std::ofstream(dir.path("scene.yaml")) << yaml;
    const auto wide = scene::loadScene(dir.path("scene.yaml"));
    ASSERT_NEAR(wide->upperLimits()[5], 2.0 * M_PI, 1e-9);
    const Recording recording = turningLeftWrist(*wide);
    const MappingResult result = mapRecording(*wide, recording, *wide->namedConfiguration("home"));
    EXPECT_EQ(result.splits, 0);
    EXPECT_EQ(result.runs, 2);
    expectContinuousRuns(result, "wide limits");
    EXPECT_LT(result.largestStep, 0.05);
}

// The circular-mean adjustment shifts whole runs: a run that crosses theta_bar + pi is moved by
// 2 pi as a whole (value by value it would be torn in two), and a run that would leave the
// limits stays where it is.
TEST(Mapping, CircularMeanAdjustmentShiftsWholeRuns)
{
    synergy::JointTable table;
    table.jointNames = {"a", "b"};
    table.samples.resize(80, 2);
    for (int i = 0; i < 80; ++i) {
        const bool second = i >= 60;
        table.runs.push_back({0, second ? 1 : 0, 0});
        table.times.push_back(0.02 * (second ? i - 60 : i));
        // joint a: a run around 0, then one from 2.9 to 3.6 (across theta_bar + pi); joint b:
        // a run at 2.9, then one at -3.5 (2.78 on the circle)
        table.samples(i, 0) = second ? 2.9 + 0.7 * (i - 60) / 19.0 : 0.01 * (i % 5);
        table.samples(i, 1) = second ? -3.5 : 2.9;
    }
    const Eigen::Vector2d lower(-2 * M_PI, -3.6), upper(2 * M_PI, 3.6);
    synergy::JointTable adjusted = table;
    const long long shifted = adjustRunsAroundCircularMean(adjusted, lower, upper);
    // joint a's second run moved by -2 pi whole; joint b's second run (-3.5 + 2 pi = 2.78) is within limits too
    EXPECT_EQ(shifted, 40);
    for (int i = 60; i < 80; ++i) EXPECT_NEAR(adjusted.samples(i, 0), table.samples(i, 0) - 2 * M_PI, 1e-12);
    EXPECT_NEAR(adjusted.samples(70, 1), -3.5 + 2 * M_PI, 1e-12);
    EXPECT_NEAR(synergy::largestStepWithinRuns(adjusted), synergy::largestStepWithinRuns(table), 1e-12);
    // narrower limits: a shift that would leave them is not made
    synergy::JointTable kept = table;
    EXPECT_EQ(adjustRunsAroundCircularMean(kept, Eigen::Vector2d(-3.2, -3.6), Eigen::Vector2d(3.4, 2.5)), 0);
    EXPECT_TRUE(kept.samples.isApprox(table.samples, 0.0));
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
    SINERGIA_REQUIRE_SHARED(file);
    const BvhMotion motion = readBvh(file);
    EXPECT_EQ(motion.frames.rows(), 504);
    EXPECT_NEAR(motion.frameTime, 1.0 / 120.0, 1e-6);
    EXPECT_GE(motion.jointIndex("rHand"), 0);
    const auto scene = dualArm();
    const Recording recording = importBvh(*scene, file);
    EXPECT_NEAR(double(recording.samples.size()), 503.0 / 120.0 * 50.0, 2.0);
    const MappingResult mapped = mapRecording(*scene, recording, *scene->namedConfiguration("home"));
    EXPECT_GT(double(mapped.mapped), 0.9 * double(mapped.samples));
    expectContinuousRuns(mapped, "CMU 14_37");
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
