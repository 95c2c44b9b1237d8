#include "core/synergy/human_likeness.h"

#include "core/common/error.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

namespace sinergia::synergy {

PreparedSynergy prepareSynergy(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance, double varianceFloor)
{
    PreparedSynergy p;
    p.mean = mean;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(0.5 * (covariance + covariance.transpose()));
    const Eigen::VectorXd variances = solver.eigenvalues().cwiseMax(varianceFloor);
    const Eigen::MatrixXd& u = solver.eigenvectors();
    p.covariance = u * variances.asDiagonal() * u.transpose();
    p.inverse = u * variances.cwiseInverse().asDiagonal() * u.transpose();
    p.maxVariance = variances.maxCoeff();
    // rho = 2 P(mu . x < 0) = 2 Phi_N(-mu^T mu / sqrt(mu^T Sigma mu)); 1 at mu = 0
    const double mm = mean.squaredNorm();
    if (mm > 1e-24) p.rho = std::erfc(mm / std::sqrt(2.0 * mean.dot(p.covariance * mean)));
    return p;
}

Misalignment misalignment(const PreparedSynergy& s, const Eigen::VectorXd& v)
{
    Misalignment out;
    out.rho = s.rho;
    const double speed = v.norm();
    if (!(speed > 0)) return out;
    const Eigen::VectorXd direction = v / speed;
    // Phi_mu through the Mahalanobis-closest point w of the line t * direction
    if (s.mean.squaredNorm() > 1e-24) {
        const Eigen::VectorXd inverseDirection = s.inverse * direction;
        const double t = inverseDirection.dot(s.mean) / direction.dot(inverseDirection);
        const Eigen::VectorXd offset = t * direction - s.mean;
        const double along = direction.dot(s.mean);
        const double sign = along > 0 ? 1.0 : (along < 0 ? -1.0 : 0.0);
        out.phiMu = sign * std::exp(-0.5 * offset.dot(s.inverse * offset));
    }
    // Phi_Sigma: 1 along the first PMD, -1 where there is no variance
    out.phiSigma = 2.0 * direction.dot(s.covariance * direction) / s.maxVariance - 1.0;
    const double c = std::clamp((1.0 - out.rho) * out.phiMu + out.rho * out.phiSigma, -1.0, 1.0);
    out.eta = std::acos(c) / M_PI;
    return out;
}

Misalignment misalignment(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance, const Eigen::VectorXd& v,
                          double varianceFloor)
{
    return misalignment(prepareSynergy(mean, covariance, varianceFloor), v);
}

namespace {

/// The eta of path segments against a partition, each cell's synergy prepared on first use.
class SegmentScorer {
public:
    explicit SegmentScorer(const VelocityPartition& partition) : m_partition(partition), m_prepared(partition.nodes.size()) {}

    /// The segment a -> b: its length and its eta, length-weighted over the cells it crosses.
    SegmentHumanLikeness score(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
    {
        const Eigen::VectorXd d = b - a;
        const auto& root = m_partition.nodes.front();
        SegmentHumanLikeness segment;
        segment.length = d.norm();
        if (!(segment.length > 0)) return segment;
        // walk through the cells along the segment: pieces end at split planes
        double t = 0.0, etaLength = 0.0;
        while (t < 1.0 - 1e-12) {
            const Eigen::VectorXd probe = a + std::min(1.0, t + 1e-9) * d;
            const int leaf = m_partition.locate(probe);
            const auto& cell = m_partition.nodes[size_t(leaf)];
            double exit = 1.0;
            for (Eigen::Index k = 0; k < d.size(); ++k) {
                if (std::abs(d[k]) < 1e-15) continue;
                // only faces that are split planes bound a cell (the root's faces do not)
                const double face = d[k] > 0 ? cell.upper[k] : cell.lower[k];
                const double outer = d[k] > 0 ? root.upper[k] : root.lower[k];
                if (face == outer) continue;
                const double at = (face - a[k]) / d[k];
                if (at > t + 1e-12) exit = std::min(exit, at);
            }
            const double piece = (exit - t) * segment.length;
            if (!m_prepared[size_t(leaf)])
                m_prepared[size_t(leaf)] = std::make_unique<PreparedSynergy>(prepareSynergy(cell.mean, cell.covariance));
            etaLength += misalignment(*m_prepared[size_t(leaf)], d).eta * piece;
            t = exit;
        }
        segment.eta = etaLength / segment.length;
        return segment;
    }

private:
    const VelocityPartition& m_partition;
    std::vector<std::unique_ptr<PreparedSynergy>> m_prepared;
};

void checkJoints(const VelocityPartition& partition, const std::vector<std::string>& jointNames)
{
    // Kautham's synergy trees name no joints (readKauthamSynergyTree: dof0, dof1, ...): by position
    if (!partitionMatches(partition, jointNames))
        throw InputError("", 0, "joint_names", "the path's joints are not the partition's (another robot or another order)");
}

/// Adds one segment to a running index; zero-length steps carry no weight.
void accumulate(HumanLikeness& out, double& weighted, SegmentHumanLikeness segment, int index)
{
    segment.segment = index;
    if (!(segment.length > 0)) ++out.zeroLengthSteps;
    weighted += segment.eta * segment.length;
    out.length += segment.length;
    out.segments.push_back(segment);
}

}  // namespace

HumanLikeness humanLikeness(const VelocityPartition& partition, const std::vector<Eigen::VectorXd>& waypoints,
                            const std::vector<std::string>& jointNames)
{
    checkJoints(partition, jointNames);
    if (waypoints.size() < 2) throw InputError("", 0, "waypoints", "a human-likeness index needs at least 2 waypoints");
    HumanLikeness out;
    SegmentScorer scorer(partition);
    double weighted = 0.0;
    for (size_t s = 0; s + 1 < waypoints.size(); ++s) accumulate(out, weighted, scorer.score(waypoints[s], waypoints[s + 1]), int(s));
    if (!(out.length > 0)) throw InputError("", 0, "waypoints", "the path has zero length");
    out.index = 1.0 - weighted / out.length;
    return out;
}

HumanLikeness tableHumanLikeness(const VelocityPartition& partition, const JointTable& table)
{
    checkJoints(partition, table.jointNames);
    HumanLikeness out;
    SegmentScorer scorer(partition);
    double weighted = 0.0;
    for (const RowRange& run : tableRuns(table))
        for (Eigen::Index i = run.begin; i + 1 < run.end; ++i)
            accumulate(out, weighted, scorer.score(table.samples.row(i).transpose(), table.samples.row(i + 1).transpose()), int(i));
    if (!(out.length > 0)) throw InputError("", 0, "samples", "no run of the table moves: no human-likeness index");
    out.index = 1.0 - weighted / out.length;
    return out;
}

JointTable randomWalkLike(const JointTable& table, std::uint32_t seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    JointTable walk = table;
    for (const RowRange& run : tableRuns(table))
        for (Eigen::Index i = run.begin + 1; i < run.end; ++i) {
            const double length = (table.samples.row(i) - table.samples.row(i - 1)).norm();
            Eigen::RowVectorXd direction(table.samples.cols());
            for (Eigen::Index k = 0; k < direction.size(); ++k) direction[k] = normal(rng);
            walk.samples.row(i) = walk.samples.row(i - 1) + length * direction.normalized();
        }
    return walk;
}

RandomWalkBaseline randomWalkBaseline(const VelocityPartition& partition, const JointTable& table, int walks, std::uint32_t seed)
{
    if (walks < 1) throw InputError("", 0, "walks", "at least one random walk is needed");
    std::vector<double> values;
    for (int i = 0; i < walks; ++i) values.push_back(tableHumanLikeness(partition, randomWalkLike(table, seed + std::uint32_t(i))).index);
    RandomWalkBaseline out;
    out.walks = walks;
    for (double v : values) out.mean += v / double(walks);
    double variance = 0.0;
    for (double v : values) variance += (v - out.mean) * (v - out.mean);
    out.sd = walks > 1 ? std::sqrt(variance / double(walks - 1)) : 0.0;
    return out;
}

}  // namespace sinergia::synergy
