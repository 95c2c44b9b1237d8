// Grasp demonstrations (glove files, the virtual glove), the glove -> Allegro mapping, phases,
// families and their synergies.

#include "core/common/error.h"
#include "core/hands/glove_mapping.h"
#include "core/hands/grasp_synergies.h"
#include "core/hands/virtual_glove.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/joint_table.h"

#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <fstream>
#include <iostream>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

namespace {
using namespace sinergia;

const std::string kScene = SINERGIA_SOURCE_DIR "/scenes/hand_arm/scene.yaml";

struct Pipeline {
    std::shared_ptr<const scene::Scene> scene = scene::loadScene(kScene);
    Eigen::VectorXd home = *scene->namedConfiguration("home");
    hands::GloveRecording recording;
    hands::GraspMapping mapping;
};

const Pipeline& pipeline()
{
    static const Pipeline made = [] {
        Pipeline p;
        hands::VirtualGloveOptions options;
        p.recording = hands::recordGraspDemonstrations(*p.scene, "right", p.home, options);
        p.mapping = hands::mapGloveRecording(*p.scene, "right", p.recording, p.home);
        return p;
    }();
    return made;
}

const hands::GraspSynergies& synergies()
{
    static const hands::GraspSynergies made = hands::computeGraspSynergies(pipeline().mapping, hands::defaultGraspFamilies());
    return made;
}

std::string readText(const std::string& path)
{
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

/// The InputError a call throws (fails the test when it throws none).
template <typename F>
InputError errorOf(F&& f)
{
    try {
        f();
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError";
    return InputError("", 0, "", "");
}

TEST(GloveRecording, VirtualGloveIsSeededAndAsLargeAsTheSeeds)
{
    const Pipeline& p = pipeline();
    // 15 types x 3 operators x 4 repetitions, 2 s +- 15% at 50 Hz
    EXPECT_GT(p.recording.samples.size(), 15000u);
    std::set<std::tuple<int, int, int>> demonstrations;
    for (const auto& s : p.recording.samples) demonstrations.insert({s.operatorId, s.graspType, s.repetition});
    EXPECT_EQ(demonstrations.size(), 180u);
    const auto again = hands::recordGraspDemonstrations(*p.scene, "right", p.home, {});
    ASSERT_EQ(again.samples.size(), p.recording.samples.size());
    for (size_t i = 0; i < again.samples.size(); i += 97) EXPECT_EQ(again.samples[i].sensors, p.recording.samples[i].sensors);
    hands::VirtualGloveOptions other;
    other.seed = 2;
    EXPECT_NE(hands::recordGraspDemonstrations(*p.scene, "right", p.home, other).samples[50].sensors, p.recording.samples[50].sensors);
}

TEST(GloveRecording, CsvRoundTripsAndNamesBadCells)
{
    const Pipeline& p = pipeline();
    test::TempDir dir;
    hands::GloveRecording small;
    small.samples.assign(p.recording.samples.begin(), p.recording.samples.begin() + 300);
    const std::string path = dir.path("glove.csv");
    hands::writeGloveCsv(path, small);
    const auto read = hands::readGloveCsv(path);
    ASSERT_EQ(read.samples.size(), small.samples.size());
    EXPECT_NEAR(read.rate, 50.0, 1e-6);
    for (size_t i = 0; i < read.samples.size(); ++i) {
        EXPECT_EQ(read.samples[i].sensors, small.samples[i].sensors);
        EXPECT_EQ(read.samples[i].graspType, small.samples[i].graspType);
        EXPECT_TRUE(read.samples[i].position.isApprox(small.samples[i].position, 1e-15));
    }
    const std::string text = readText(path);
    // a missing sensor: the header's line and the sensor's name
    std::string missing;
    {
        // drop the palm_arch column from every line
        std::istringstream lines(text);
        std::string line;
        int column = -1;
        while (std::getline(lines, line)) {
            if (line.empty() || line[0] == '#') {
                missing += line + "\n";
                continue;
            }
            std::vector<std::string> cells;
            std::istringstream fields(line);
            for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
            if (column < 0) column = int(std::find(cells.begin(), cells.end(), "palm_arch") - cells.begin());
            cells.erase(cells.begin() + column);
            for (size_t c = 0; c < cells.size(); ++c) missing += (c ? "," : "") + cells[c];
            missing += "\n";
        }
    }
    writeText(dir.path("missing.csv"), missing);
    const InputError e1 = errorOf([&] { hands::readGloveCsv(dir.path("missing.csv")); });
    EXPECT_EQ(e1.field(), "palm_arch");
    EXPECT_EQ(e1.line(), 2);
    // an unknown grasp type on the fourth data row (line 6: a comment, the header, rows)
    std::string unknown = text;
    size_t at = 0;
    for (int line = 0; line < 5; ++line) at = unknown.find('\n', at) + 1;
    const std::string type = hands::graspTypes()[size_t(small.samples[3].graspType)].name;
    unknown.replace(unknown.find(type, at), type.size(), "platform");
    writeText(dir.path("unknown.csv"), unknown);
    {
        // a sensor beyond one turn, and a row 2 s after the one before it in its demonstration
        std::istringstream lines(text);
        std::string line, header, first, second;
        while (std::getline(lines, line)) {
            if (line.empty() || line[0] == '#') continue;
            if (header.empty()) header = line;
            else if (first.empty()) first = line;
            else if (second.empty()) second = line;
        }
        std::vector<std::string> names, cells;
        std::stringstream h(header), r(second);
        for (std::string c; std::getline(h, c, ',');) names.push_back(c);
        for (std::string c; std::getline(r, c, ',');) cells.push_back(c);
        const auto join = [](const std::vector<std::string>& v) {
            std::string out;
            for (size_t c = 0; c < v.size(); ++c) out += (c ? "," : "") + v[c];
            return out;
        };
        const size_t pip = size_t(std::find(names.begin(), names.end(), "index_pip") - names.begin());
        const size_t time = size_t(std::find(names.begin(), names.end(), "time") - names.begin());
        std::vector<std::string> turned = cells, late = cells;
        turned[pip] = "100000";
        late[time] = std::to_string(std::stod(cells[time]) + 2.0);
        writeText(dir.path("turn.csv"), header + "\n" + first + "\n" + join(turned) + "\n");
        const InputError e3 = errorOf([&] { hands::readGloveCsv(dir.path("turn.csv")); });
        EXPECT_EQ(e3.field(), "index_pip");
        EXPECT_EQ(e3.line(), 3);
        writeText(dir.path("late.csv"), header + "\n" + first + "\n" + join(late) + "\n");
        const InputError e4 = errorOf([&] { hands::readGloveCsv(dir.path("late.csv")); });
        EXPECT_EQ(e4.field(), "time");
        EXPECT_EQ(e4.line(), 3);
    }
    const InputError e2 = errorOf([&] { hands::readGloveCsv(dir.path("unknown.csv")); });
    EXPECT_EQ(e2.field(), "grasp_type");
    EXPECT_EQ(e2.line(), 6);
    EXPECT_EQ(e2.file(), dir.path("unknown.csv"));
}

TEST(GraspFamilies, FileRoundTripsAndRejectsATypeNamedTwice)
{
    test::TempDir dir;
    const auto families = hands::defaultGraspFamilies();
    hands::writeGraspFamilies(dir.path("families.csv"), families);
    const auto read = hands::readGraspFamilies(dir.path("families.csv"));
    EXPECT_EQ(read.familyOf, families.familyOf);
    EXPECT_EQ(read.names, families.names);
    std::string text = readText(dir.path("families.csv"));
    text += "tripod,circular\n";  // line 17: header, 15 types, then this
    writeText(dir.path("twice.csv"), text);
    const InputError e = errorOf([&] { hands::readGraspFamilies(dir.path("twice.csv")); });
    EXPECT_EQ(e.line(), 17);
    EXPECT_EQ(e.field(), "grasp_type");
    EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos);
    writeText(dir.path("unknown.csv"), "grasp_type,family\nhook,other\n");
    EXPECT_EQ(errorOf([&] { hands::readGraspFamilies(dir.path("unknown.csv")); }).line(), 2);
}

// A family's name is its basis file's: a path, a name starting with '.' or the pre-grasp
// basis's own name is refused naming the line and "family".
TEST(GraspFamilies, NamesAreFileNames)
{
    test::TempDir dir;
    const auto families = hands::defaultGraspFamilies();
    hands::writeGraspFamilies(dir.path("families.csv"), families);
    const std::string text = readText(dir.path("families.csv"));
    for (const std::string name : {"../../escaped", "a/b", ".hidden", "pre_grasp", "with space"}) {
        std::string bad = text;
        bad.replace(bad.find("circular"), 8, name);
        writeText(dir.path("bad.csv"), bad);
        const InputError e = errorOf([&] { hands::readGraspFamilies(dir.path("bad.csv")); });
        EXPECT_EQ(e.field(), "family") << name;
        EXPECT_GT(e.line(), 1) << name;
    }
}

// The best one-to-one matching of clusters to families is the brute force's on small cases, and
// fast for every type in its own family (15 families: 15! permutations took hours).
TEST(GraspSynergies, ClusterMatchingIsExactAndNotFactorial)
{
    std::mt19937 rng(3);
    for (int trial = 0; trial < 200; ++trial) {
        const int families = 1 + int(rng() % 5), clusters = 1 + int(rng() % families), n = 1 + int(rng() % 12);
        std::vector<int> cluster(static_cast<size_t>(n)), family(static_cast<size_t>(n));
        for (int i = 0; i < n; ++i) cluster[size_t(i)] = int(rng() % clusters), family[size_t(i)] = int(rng() % families);
        std::vector<int> perm(static_cast<size_t>(families));
        std::iota(perm.begin(), perm.end(), 0);
        int brute = 0;
        do {
            int match = 0;
            for (int i = 0; i < n; ++i) match += perm[size_t(cluster[size_t(i)])] == family[size_t(i)];
            brute = std::max(brute, match);
        } while (std::next_permutation(perm.begin(), perm.end()));
        EXPECT_EQ(hands::bestOneToOneMatch(cluster, family, clusters, families), brute) << trial;
    }
    std::vector<int> each(15);
    std::iota(each.begin(), each.end(), 0);
    std::vector<int> reversed(each.rbegin(), each.rend());
    EXPECT_EQ(hands::bestOneToOneMatch(each, reversed, 15, 15), 15);
    EXPECT_THROW(hands::bestOneToOneMatch(each, each, 15, 40), InputError);
}

TEST(GloveMapping, ReproducesFlexionsAndFingertipsWithoutJumps)
{
    const Pipeline& p = pipeline();
    const auto& m = p.mapping;
    EXPECT_EQ(m.mapped, m.samples);
    EXPECT_EQ(m.unreachable, 0);
    // continuous runs: one per demonstration, no joint faster than 25 rad/s
    EXPECT_EQ(m.splits, 0);
    EXPECT_EQ(synergy::tableRuns(m.joints).size(), 180u);
    EXPECT_LE(m.largestStep, 25.0 / 50.0 + 1e-9);
    // flexion joint-to-joint: the calibrated glove angle, clamped to the Allegro's limits
    const auto calibration = hands::defaultGloveCalibration();
    const auto robot = p.scene->robots()[0].model;
    const hands::AllegroHand allegro(*robot);
    const int pairs[11][2] = {{1, hands::IndexMcp}, {2, hands::IndexPip},   {3, hands::IndexDip}, {5, hands::MiddleMcp},
                              {6, hands::MiddlePip}, {7, hands::MiddleDip}, {9, hands::RingMcp},  {10, hands::RingPip},
                              {11, hands::RingDip},  {14, hands::ThumbMcp}, {15, hands::ThumbIp}};
    for (size_t i = 0; i < p.recording.samples.size(); i += 7) {
        const auto angles = hands::calibratedAngles(p.recording.samples[i].sensors, calibration);
        for (const auto& [joint, sensor] : pairs)
            EXPECT_NEAR(m.joints.samples(Eigen::Index(i), m.handColumns[size_t(joint)]),
                        std::clamp(angles[size_t(sensor)], allegro.lower()[joint], allegro.upper()[joint]), 1e-12);
    }
    // fingertip positions (stated in the README): within 3 mm on average for every digit, 6 mm
    // at worst for the middle finger; the index and ring twist where a human finger abducts, and
    // straight fingers cannot follow (2.5 cm at worst); the thumb's worst is a posture beyond its limits
    for (int d = 0; d < hands::kDigits; ++d) EXPECT_LT(m.tipErrorMean[size_t(d)], 0.003) << hands::digitName(d);
    EXPECT_LT(m.tipErrorMax[1], 0.006);
    EXPECT_LT(m.tipErrorMax[0], 0.025);
    EXPECT_LT(m.tipErrorMax[2], 0.025);
    EXPECT_LT(m.tipErrorMax[3], 0.05);
}

TEST(GraspPhases, FindAPlantedSplit)
{
    // constructed data: before t^ = 0.37 the samples open the hand, after it they close it
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 0.05);
    const int n = 4;
    Eigen::MatrixXd z(3000, 1 + 2 * n);
    for (Eigen::Index r = 0; r < z.rows(); ++r) {
        const double t = double(r) / double(z.rows() - 1);
        z(r, 0) = t;
        for (int j = 0; j < n; ++j) {
            z(r, 1 + j) = (t < 0.37 ? 0.3 * t : 0.3 * 0.37 + 0.1 * (t - 0.37) * (j + 1)) + noise(rng);
            z(r, 1 + n + j) = (t < 0.37 ? -1.0 : 1.0 + 0.2 * j) + noise(rng);
        }
    }
    const auto split = hands::splitPhases(z);
    EXPECT_NEAR(split.tau, 0.37, 0.011);
    EXPECT_EQ(split.taus.size(), 61u);
    for (double l : split.logLikenesses) EXPECT_GE(l, split.logLikeness);
}

TEST(GraspPhases, SplitsEveryTypeAfterTheLargestAperture)
{
    for (const auto& split : synergies().splits) {
        EXPECT_GE(split.tau, 0.55) << hands::graspTypes()[size_t(split.graspType)].name;
        EXPECT_LE(split.tau, 0.80 + 1e-9);
    }
    EXPECT_EQ(synergies().splits.size(), 15u);
}

TEST(GraspSynergies, PhasePcaAgreesWithAnIndependentComputation)
{
    const auto& s = synergies();
    const Eigen::MatrixXd pre = hands::phaseHandSamples(pipeline().mapping, s.splits, true);
    // the singular values of the centred samples, against the basis's sigmas
    const Eigen::MatrixXd centred = pre.rowwise() - pre.colwise().mean();
    Eigen::BDCSVD<Eigen::MatrixXd> svd(centred);
    const Eigen::VectorXd sigma = svd.singularValues() / std::sqrt(double(pre.rows() - 1));
    ASSERT_EQ(sigma.size(), s.preGrasp.sigma.size());
    for (Eigen::Index j = 0; j < sigma.size(); ++j) EXPECT_NEAR(sigma[j], s.preGrasp.sigma[j], 1e-9 * (1 + sigma[0]));
    EXPECT_EQ(s.preGrasp.samples, pre.rows());
    // the variance table is each basis's accumulated variance; 100% at k = 16
    EXPECT_EQ(s.accumulatedVariance.rows(), 16);
    EXPECT_EQ(s.accumulatedVariance.cols(), 5);
    for (Eigen::Index c = 0; c < 5; ++c) EXPECT_NEAR(s.accumulatedVariance(15, c), 1.0, 1e-12);
    EXPECT_NEAR(s.accumulatedVariance(0, 0), sigma[0] * sigma[0] / sigma.squaredNorm(), 1e-12);
    // the seed's shape: about six pre-grasp synergies, four or five per family
    EXPECT_GE(s.q[0], 5);
    EXPECT_LE(s.q[0], 7);
    for (size_t f = 1; f < s.q.size(); ++f) {
        EXPECT_GE(s.q[f], 3);
        EXPECT_LE(s.q[f], 6);
    }
}

TEST(GraspSynergies, ClusteringRecoversWellSeparatedFamilies)
{
    // bases of four groups far apart: average linkage on 1 - L finds the groups
    const auto families = hands::defaultGraspFamilies();
    std::vector<synergy::SynergyBasis> bases;
    std::vector<int> types;
    std::mt19937 rng(8);
    std::normal_distribution<double> noise(0.0, 0.05);
    for (size_t t = 0; t < hands::graspTypes().size(); ++t) {
        Eigen::MatrixXd samples(200, 3);
        for (Eigen::Index r = 0; r < samples.rows(); ++r)
            for (int c = 0; c < 3; ++c) samples(r, c) = 1.0 * families.familyOf[t] * (c + 1) + noise(rng);
        bases.push_back(synergy::computeSynergyBasis(samples, {"a", "b", "c"}, 0.05, 0.05, ""));
        types.push_back(int(t));
    }
    const auto clustering = hands::clusterGraspBases(bases, types, families);
    EXPECT_DOUBLE_EQ(clustering.agreement, 1.0);
    EXPECT_DOUBLE_EQ(clustering.randIndex, 1.0);
    // and a report on the demonstrations: every type in some cluster
    for (int c : synergies().clustering.cluster) EXPECT_GE(c, 0);
}

}  // namespace
