// Synergy bases, the box and subspace, likeness, task map and the planning-time fit.

#include "core/common/error.h"
#include "core/synergy/likeness.h"
#include "core/synergy/subspace.h"
#include "core/synergy/synergy_basis.h"
#include "core/synergy/task_map.h"
#include "core/synergy/time_fit.h"
#include "core/synergy/virtual_basis.h"

#include <Eigen/Eigenvalues>
#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace sinergia::synergy {
namespace {

Eigen::MatrixXd randomOrthogonal(int m, std::mt19937& rng)
{
    std::normal_distribution<double> normal;
    Eigen::MatrixXd a(m, m);
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) a(i, j) = normal(rng);
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
    return qr.householderQ();
}

/// Samples whose sample mean is `mean` and sample covariance exactly `covariance`.
Eigen::MatrixXd samplesWith(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance, int n, std::mt19937& rng)
{
    const int m = int(mean.size());
    std::normal_distribution<double> normal;
    Eigen::MatrixXd x(n, m);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) x(i, j) = normal(rng);
    x = x.rowwise() - x.colwise().mean();
    // whiten, then colour with the target covariance
    const Eigen::MatrixXd c = x.transpose() * x / double(n - 1);
    const Eigen::MatrixXd whiten = Eigen::LLT<Eigen::MatrixXd>(c).matrixL().solve(Eigen::MatrixXd::Identity(m, m));
    const Eigen::MatrixXd colour = Eigen::LLT<Eigen::MatrixXd>(covariance).matrixL();
    return ((colour * whiten * x.transpose()).transpose()).rowwise() + mean.transpose();
}

std::vector<std::string> names(int m)
{
    std::vector<std::string> n;
    for (int j = 0; j < m; ++j) n.push_back("j" + std::to_string(j));
    return n;
}

SynergyBasis basisOf(const Eigen::VectorXd& mean, const Eigen::VectorXd& sigma, const Eigen::MatrixXd& vectors)
{
    SynergyBasis b;
    b.jointNames = names(int(mean.size()));
    b.mean = mean;
    b.sigma = sigma;
    b.vectors = vectors;
    b.varianceFraction = sigma.cwiseAbs2() / sigma.squaredNorm();
    b.lambda = boxLambda(0.05, int(mean.size()));
    b.q = pmdCount(b.varianceFraction, 0.05);
    return b;
}

// PCA recovers the eigen-decomposition of a known covariance.
TEST(SynergyBasis, PcaEqualsEigenDecompositionOfKnownCovariance)
{
    std::mt19937 rng(3);
    const int m = 6;
    const Eigen::MatrixXd u = randomOrthogonal(m, rng);
    Eigen::VectorXd variances(m);
    variances << 4.0, 2.0, 1.0, 0.25, 0.04, 0.01;
    const Eigen::MatrixXd covariance = u * variances.asDiagonal() * u.transpose();
    const Eigen::VectorXd mean = Eigen::VectorXd::LinSpaced(m, -1.0, 1.0);
    const SynergyBasis basis = computeSynergyBasis(samplesWith(mean, covariance, 500, rng), names(m), 0.05, 0.05, "x");
    EXPECT_TRUE(basis.mean.isApprox(mean, 1e-9));
    for (int j = 0; j < m; ++j) {
        EXPECT_NEAR(basis.sigma[j] * basis.sigma[j], variances[j], 1e-9) << j;
        EXPECT_NEAR(std::abs(basis.vectors.col(j).dot(u.col(j))), 1.0, 1e-6) << j;
    }
    EXPECT_TRUE(basis.covariance().isApprox(covariance, 1e-9));
    EXPECT_NEAR(basis.varianceFraction.sum(), 1.0, 1e-12);
    EXPECT_TRUE((basis.sigma.head(m - 1).array() >= basis.sigma.tail(m - 1).array()).all());
}

// The sign convention is stable: the largest component of each u_j is positive.
TEST(SynergyBasis, SignConventionLargestComponentPositive)
{
    std::mt19937 rng(5);
    Eigen::MatrixXd x(200, 4);
    std::normal_distribution<double> normal;
    for (int i = 0; i < 200; ++i) x.row(i) << normal(rng), 2 * normal(rng), -3 * normal(rng), 0.5 * normal(rng);
    const SynergyBasis a = computeSynergyBasis(x, names(4), 0.05, 0.05, "");
    const SynergyBasis b = computeSynergyBasis(-x, names(4), 0.05, 0.05, "");
    for (int j = 0; j < 4; ++j) {
        Eigen::Index k = 0;
        a.vectors.col(j).cwiseAbs().maxCoeff(&k);
        EXPECT_GT(a.vectors(k, j), 0.0);
        EXPECT_TRUE(a.vectors.col(j).isApprox(b.vectors.col(j), 1e-9)) << "mirrored data, same directions";
    }
}

// lambda = sqrt(2) erf^-1((1 - alpha)^(1/m)): 2.8578 for m = 12, alpha = 0.05; q by beta.
TEST(SynergyBasis, LambdaAndQ)
{
    EXPECT_NEAR(boxLambda(0.05, 12), 2.8578, 5e-5);
    EXPECT_NEAR(boxLambda(0.05, 1), 1.95996, 1e-5);  // the 97.5% quantile of N(0, 1)
    Eigen::VectorXd fractions(4);
    fractions << 0.6, 0.3, 0.06, 0.04;
    EXPECT_EQ(pmdCount(fractions, 0.05), 3);
    EXPECT_EQ(pmdCount(fractions, 0.10), 2);
    EXPECT_EQ(pmdCount(fractions, 0.0), 4);
}

// Fewer than two samples is an error; a constant column gives a zero sigma, no NaN.
TEST(SynergyBasis, DegenerateData)
{
    EXPECT_THROW(computeSynergyBasis(Eigen::MatrixXd::Ones(1, 3), names(3), 0.05, 0.05, ""), InputError);
    Eigen::MatrixXd x(3, 2);
    x << 0, 1, 1, 1, 2, 1;
    const SynergyBasis b = computeSynergyBasis(x, names(2), 0.05, 0.05, "");
    EXPECT_NEAR(b.sigma[1], 0.0, 1e-12);
    EXPECT_TRUE(b.varianceFraction.allFinite());
    EXPECT_EQ(b.q, 1);
    const SynergyBasis constant = computeSynergyBasis(Eigen::MatrixXd::Ones(5, 3), names(3), 0.05, 0.05, "");
    EXPECT_TRUE(constant.varianceFraction.allFinite());
    EXPECT_TRUE(constant.sigma.isZero());
    const std::string file = test::scratchFile("constant.json");
    writeBasisJson(file, constant);
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(text.find("nan"), std::string::npos);
    EXPECT_EQ(readBasisJson(file).sigma.size(), 3);
}

// The basis round-trips through its JSON file.
TEST(SynergyBasis, JsonRoundTrip)
{
    std::mt19937 rng(9);
    const Eigen::MatrixXd u = randomOrthogonal(3, rng);
    SynergyBasis basis = basisOf(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(1.0, 0.5, 0.1), u);
    basis.name = "task";
    const std::string file = test::scratchFile("basis.json");
    writeBasisJson(file, basis);
    const SynergyBasis back = readBasisJson(file);
    EXPECT_EQ(back.name, "task");
    EXPECT_TRUE(back.vectors.isApprox(basis.vectors));
    EXPECT_TRUE(back.mean.isApprox(basis.mean));
    std::ofstream(test::scratchFile("bad.json")) << R"({"joint_names": ["a", "b"], "mean": [0, 0], "sigma": [1]})";
    try {
        readBasisJson(test::scratchFile("bad.json"));
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "sigma");
    }
}

// The projection onto B_q is the closest point of the box, and lift inverts it inside.
TEST(Subspace, ProjectionIsTheClosestPointOfTheBox)
{
    std::mt19937 rng(11);
    const int m = 5;
    const SynergyBasis basis = basisOf(Eigen::VectorXd::Constant(m, 0.2), (Eigen::VectorXd(m) << 1.0, 0.6, 0.3, 0.1, 0.05).finished(),
                                       randomOrthogonal(m, rng));
    const SubspaceBox box(basis, 2);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (int trial = 0; trial < 50; ++trial) {
        Eigen::VectorXd c(m);
        for (int j = 0; j < m; ++j) c[j] = 4.0 * unit(rng);
        const SubspaceProjection p = box.project(c);
        EXPECT_LE(p.z.cwiseAbs().maxCoeff(), box.lambda() + 1e-12);
        EXPECT_NEAR((c - p.point).norm(), p.distance, 1e-12);
        // no point of the box is closer
        for (int k = 0; k < 200; ++k) {
            Eigen::VectorXd z(2);
            z << box.lambda() * unit(rng), box.lambda() * unit(rng);
            EXPECT_GE((c - box.lift(z)).norm(), p.distance - 1e-12);
        }
    }
    Eigen::VectorXd z(2);
    z << 1.0, -2.0;
    const Eigen::VectorXd inside = box.lift(z);
    EXPECT_TRUE(box.project(inside).z.isApprox(z, 1e-12));
    EXPECT_NEAR(box.project(inside).distance, 0.0, 1e-12);
    EXPECT_TRUE(box.contains(inside));
    EXPECT_THROW(SubspaceBox(basis, m + 1), InputError);
}

// L(S, S) = 1; symmetric; in (0, 1]; unchanged when both bases turn and shift together.
TEST(Likeness, PropertiesOfTheIndex)
{
    std::mt19937 rng(13);
    const int m = 4;
    auto randomBasis = [&]() {
        std::uniform_real_distribution<double> unit(0.05, 1.0);
        Eigen::VectorXd sigma(m);
        for (int j = 0; j < m; ++j) sigma[j] = unit(rng);
        std::sort(sigma.data(), sigma.data() + m, std::greater<double>());
        Eigen::VectorXd mean(m);
        for (int j = 0; j < m; ++j) mean[j] = unit(rng) - 0.5;
        return basisOf(mean, sigma, randomOrthogonal(m, rng));
    };
    for (int trial = 0; trial < 30; ++trial) {
        const SynergyBasis a = randomBasis(), b = randomBasis();
        EXPECT_DOUBLE_EQ(likeness(a, a), 1.0);
        const double ab = likeness(a, b);
        EXPECT_NEAR(ab, likeness(b, a), 1e-12);
        EXPECT_GT(ab, 0.0);
        EXPECT_LE(ab, 1.0);
        // the same rigid motion of both
        const Eigen::MatrixXd r = randomOrthogonal(m, rng);
        const Eigen::VectorXd shift = Eigen::VectorXd::Constant(m, 0.1);
        SynergyBasis ra = a, rb = b;
        ra.mean = r * a.mean + shift;
        rb.mean = r * b.mean + shift;
        ra.vectors = r * a.vectors;
        rb.vectors = r * b.vectors;
        EXPECT_NEAR(likeness(ra, rb), ab, 1e-9 * std::max(1.0, ab));
    }
}

// In one dimension L has the closed form (sA + sB) / sqrt(2 (sA^2 + sB^2)) exp(-d^2 / (2 (sA^2 + sB^2))).
TEST(Likeness, ClosedFormInOneDimension)
{
    const double sa = 0.3, sb = 0.7, d = 0.4;
    const SynergyBasis a = basisOf(Eigen::VectorXd::Constant(1, 0.1), Eigen::VectorXd::Constant(1, sa), Eigen::MatrixXd::Ones(1, 1));
    const SynergyBasis b = basisOf(Eigen::VectorXd::Constant(1, 0.1 + d), Eigen::VectorXd::Constant(1, sb), Eigen::MatrixXd::Ones(1, 1));
    const double expected = (sa + sb) / std::sqrt(2 * (sa * sa + sb * sb)) * std::exp(-d * d / (2 * (sa * sa + sb * sb)));
    EXPECT_NEAR(likeness(a, b), expected, 1e-12);
    // the mean difference is wrapped to [-pi, pi)
    const SynergyBasis wrapped = basisOf(Eigen::VectorXd::Constant(1, 0.1 + d - 2 * M_PI), Eigen::VectorXd::Constant(1, sb),
                                         Eigen::MatrixXd::Ones(1, 1));
    EXPECT_NEAR(likeness(a, wrapped), expected, 1e-12);
}

// 12-D bases with near-zero variances give a finite, positive index (log domain, floor).
TEST(Likeness, FiniteForNearlyDegenerate12DBases)
{
    std::mt19937 rng(17);
    Eigen::VectorXd sigma(12);
    sigma << 1.0, 0.3, 1e-5, 1e-7, 1e-9, 1e-12, 0, 0, 0, 0, 0, 0;
    const SynergyBasis a = basisOf(Eigen::VectorXd::Zero(12), sigma, randomOrthogonal(12, rng));
    const SynergyBasis b = basisOf(Eigen::VectorXd::Constant(12, 0.01), sigma, randomOrthogonal(12, rng));
    const double l = likeness(a, b);
    EXPECT_TRUE(std::isfinite(l));
    EXPECT_GE(l, 0.0);
    EXPECT_LT(l, 1.0);
    EXPECT_TRUE(std::isfinite(logLikeness(a, b)));
    EXPECT_DOUBLE_EQ(likeness(a, a), 1.0);
    SynergyBasis other = a;
    other.jointNames[0] = "elsewhere";
    EXPECT_THROW(likeness(a, other), InputError);
}

// The task map's reported error is the error of its points; the 2-D view starts at the origin task.
TEST(TaskMap, ReportedErrorIsRecomputedFromThePoints)
{
    LikenessMatrix matrix;
    matrix.tasks = {"assembly", "pouring", "box", "free"};
    matrix.values.resize(4, 4);
    // seed 001, Table III
    matrix.values << 1, 0.1081, 0.0114, 0.6104, 0.1081, 1, 0.0035, 0.5699, 0.0114, 0.0035, 1, 0.6829, 0.6104, 0.5699,
        0.6829, 1;
    const TaskMap map = computeTaskMap(matrix, 3, "free");
    EXPECT_NEAR(map.maxRelativeError, maxRelativeError(map.points, matrix.distances()), 1e-12);
    EXPECT_LE(map.maxRelativeError, map.mdsMaxRelativeError + 1e-12);
    EXPECT_TRUE(map.points2d.row(3).isZero(1e-12)) << "free at the origin";
    EXPECT_EQ(map.planeDistances.size(), 4);
    // families: no pair of tasks is closer than 0.5 except each with free; average linkage
    // merges free with the nearest task only
    size_t total = 0;
    for (const auto& f : map.families) total += f.size();
    EXPECT_EQ(total, 4u);
    EXPECT_THROW(computeTaskMap(matrix, 3, "nowhere"), InputError);
}

// The plane fit recovers a known plane; t-hat is normalised per task.
TEST(TimeFit, RecoversAKnownPlane)
{
    std::vector<TimeRow> rows;
    const double k0 = 0.8, kl = -0.9, kq = 0.05;
    // per task two anchor rows make t-hat span [0, 1] exactly as the plane says
    const std::vector<std::tuple<std::string, std::string, double, int>> cases = {
        {"a", "a", 1.0, 2}, {"a", "b", 0.1, 2}, {"a", "f", 0.6, 7}, {"b", "b", 1.0, 2}, {"b", "a", 0.1, 2},
        {"b", "f", 0.57, 7}};
    for (const auto& [task, basis, l, q] : cases) rows.push_back({task, basis, l, q, 0.0, 0.0, true});
    // times: t = 10 + 5 * (plane value), so t-hat is the plane value rescaled per task
    for (auto& r : rows) r.time = 10.0 + 5.0 * (k0 + kl * r.likeness + kq * r.q);
    const TimeFit fit = fitPlanningTime(rows);
    for (const auto& r : fit.rows) {
        EXPECT_GE(r.normalisedTime, 0.0);
        EXPECT_LE(r.normalisedTime, 1.0);
    }
    EXPECT_LT(fit.kappaL, 0.0);
    EXPECT_GT(fit.rSquared, 0.9);
    EXPECT_THROW(fitPlanningTime({rows[0], rows[1]}), InputError);
}

// A table without a likeness column looks L up in the matrix; unknown names are errors.
TEST(TimeFit, ReadsTablesWithAndWithoutLikeness)
{
    const std::string file = test::scratchFile("times.csv");
    std::ofstream(file) << "task,basis,q,time\nassembly,none,12,82.9\nassembly,assembly,2,42.0\nassembly,free,7,66.5\n"
                           "assembly,pouring,2,62.1\n";
    LikenessMatrix matrix;
    matrix.tasks = {"assembly", "pouring", "free"};
    matrix.values.resize(3, 3);
    matrix.values << 1, 0.1, 0.6, 0.1, 1, 0.57, 0.6, 0.57, 1;
    const auto rows = readTimeTable(file, &matrix);
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_FALSE(rows[0].inFit) << "the full-space row has no likeness: it only normalises";
    EXPECT_DOUBLE_EQ(rows[2].likeness, 0.6);
    // t_Amax comes from the full-space row (82.9): the slowest PMD case is below 1
    const TimeFit fit = fitPlanningTime(rows);
    EXPECT_DOUBLE_EQ(fit.rows[0].normalisedTime, 1.0);
    EXPECT_LT(fit.rows[2].normalisedTime, 1.0);
    EXPECT_THROW(readTimeTable(file), InputError);
    std::ofstream(file, std::ios::app) << "assembly,box,3,73.4\n";
    EXPECT_THROW(readTimeTable(file, &matrix), InputError);
}

// Joint CSVs: the optional time column, and errors with file and line.
TEST(JointTable, ReadsAndRejectsWithLines)
{
    const std::string file = test::scratchFile("joints.csv");
    std::ofstream(file) << "time,a,b\n0,0.1,0.2\n0.02,0.3,0.4\n";
    const JointTable table = readJointCsv(file);
    EXPECT_EQ(table.jointNames, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(table.samples.rows(), 2);
    EXPECT_EQ(table.times.size(), 2u);
    auto lineOf = [&](const std::string& text) {
        std::ofstream(file) << text;
        try {
            readJointCsv(file);
        } catch (const InputError& e) {
            return e.line();
        }
        return -1;
    };
    EXPECT_EQ(lineOf("a,b\n1,2\n3\n"), 3) << "ragged";
    EXPECT_EQ(lineOf("a,b\n1,2\n3,nan\n"), 3) << "NaN";
    EXPECT_EQ(lineOf("time,run,a\n1,0,2\n0.5,0,2\n"), 3) << "time backwards within a run";
    EXPECT_EQ(lineOf("time,run,a\n1,0.5,2\n"), 2) << "a run that is not an integer";
    EXPECT_EQ(lineOf("a,b\n"), 1) << "no samples";
    EXPECT_EQ(lineOf(""), 0) << "empty file";
}

// The run identity survives the CSV; tables without run columns still load, and a time that
// restarts or jumps splits their runs; with run columns, the run column splits even a time
// that runs on.
TEST(JointTable, RunsSurviveTheCsvAndOldTablesStillSplit)
{
    JointTable table;
    table.jointNames = {"a", "b"};
    table.samples.resize(6, 2);
    for (int i = 0; i < 6; ++i) {
        table.samples.row(i) << 0.1 * i, -0.2 * i;
        table.times.push_back(0.02 * i);  // continuous across the two runs
        table.runs.push_back({1, 4, i < 4 ? 0 : 1});
    }
    const std::string file = test::scratchFile("runs.csv");
    writeJointCsv(file, table);
    const JointTable back = readJointCsv(file);
    ASSERT_EQ(back.runs.size(), 6u);
    EXPECT_EQ(back.runs[5].operatorId, 1);
    EXPECT_EQ(back.runs[5].execution, 4);
    EXPECT_EQ(back.runs[5].run, 1);
    EXPECT_TRUE(back.samples.isApprox(table.samples, 1e-12));
    const auto runs = tableRuns(back);
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[0].end, 4);
    EXPECT_NEAR(largestStepWithinRuns(back), 0.2, 1e-12);

    // an old table: time restarts (a new execution), then jumps (samples were left out)
    std::ofstream(file) << "time,a\n0,0\n0.02,0.1\n0.04,0.2\n0,5\n0.02,5.1\n0.2,5.2\n0.22,5.3\n";
    const JointTable old = readJointCsv(file);
    EXPECT_TRUE(old.runs.empty());
    const auto oldRuns = tableRuns(old);
    ASSERT_EQ(oldRuns.size(), 3u);
    EXPECT_EQ(oldRuns[1].begin, 3);
    EXPECT_EQ(oldRuns[2].begin, 5);
    EXPECT_NEAR(largestStepWithinRuns(old), 0.1, 1e-12);
    // neither time nor runs: one run
    std::ofstream(file) << "a\n0\n1\n";
    EXPECT_EQ(tableRuns(readJointCsv(file)).size(), 1u);
}

}  // namespace
}  // namespace sinergia::synergy

namespace sinergia::synergy {
namespace {

// The virtual basis does not depend on how waypoints are spaced; the ranking leaves out the named basis.
TEST(VirtualBasis, IndependentOfWaypointSpacingAndRanked)
{
    std::vector<Eigen::VectorXd> path = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0.5, 0), Eigen::Vector3d(1, 1, 0.5)};
    std::vector<Eigen::VectorXd> finer = {path[0], 0.5 * (path[0] + path[1]), path[1], path[2]};
    const std::vector<std::string> joints = {"a", "b", "c"};
    const SynergyBasis v = virtualBasis(path, joints, 0.001);
    const SynergyBasis w = virtualBasis(finer, joints, 0.001);
    EXPECT_NEAR(likeness(v, w), 1.0, 1e-3);
    EXPECT_THROW(virtualBasis({path[0]}, joints), InputError);

    SynergyBasis near = v, far = v, self = v;
    // moved along the path's main direction (the path is planar: across it the basis is flat)
    near.mean += 0.05 * v.vectors.col(0);
    far.mean += 1.0 * v.vectors.col(0);
    const auto ranked = rankByLikeness(v, {far, self, near}, {"far", "free", "near"}, "free");
    ASSERT_EQ(ranked.size(), 2u);
    EXPECT_EQ(ranked[0].name, "near");
    EXPECT_GT(ranked[0].likeness, ranked[1].likeness);
}

}  // namespace
}  // namespace sinergia::synergy
