#include "core/hands/grasp_phases.h"

#include "core/common/error.h"
#include "core/synergy/likeness.h"
#include "core/synergy/synergy_basis.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace sinergia::hands {

PhaseSplit splitPhases(const Eigen::MatrixXd& z, const PhaseSplitOptions& options)
{
    const Eigen::Index n = z.rows(), m = z.cols();
    // standardise every coordinate over the rows
    Eigen::MatrixXd s = z;
    for (Eigen::Index c = 0; c < m; ++c) {
        const double mean = s.col(c).mean();
        const double sd = std::sqrt((s.col(c).array() - mean).square().sum() / double(std::max<Eigen::Index>(1, n - 1)));
        s.col(c) = (s.col(c).array() - mean) / (sd > 1e-12 ? sd : 1.0);
    }
    // L is unchanged by a uniform scale: a quarter of the standard deviation keeps the phases'
    // mean differences far inside the [-pi, pi) the likeness wraps angles into
    constexpr double kScale = 0.25;
    s *= kScale;
    std::vector<std::string> names;
    for (Eigen::Index c = 0; c < m; ++c) names.push_back("z" + std::to_string(c));
    synergy::LikenessOptions likeness;
    likeness.varianceFloor = options.regularisation * kScale * kScale;
    PhaseSplit best;
    best.samples = n;
    bool found = false;
    for (double tau = options.tauMin; tau <= options.tauMax + 1e-9; tau += options.tauStep) {
        std::vector<Eigen::Index> pre, post;
        for (Eigen::Index r = 0; r < n; ++r) (z(r, 0) < tau ? pre : post).push_back(r);
        if (Eigen::Index(pre.size()) < m + 1 || Eigen::Index(post.size()) < m + 1) continue;
        auto rowsOf = [&](const std::vector<Eigen::Index>& rows) {
            Eigen::MatrixXd out(Eigen::Index(rows.size()), m);
            for (size_t i = 0; i < rows.size(); ++i) out.row(Eigen::Index(i)) = s.row(rows[i]);
            return out;
        };
        const auto a = synergy::computeSynergyBasis(rowsOf(pre), names, 0.05, 0.05, "");
        const auto b = synergy::computeSynergyBasis(rowsOf(post), names, 0.05, 0.05, "");
        // no angle wraps here: the coordinates are standardised
        const double value = synergy::logLikeness(a, b, likeness);
        best.taus.push_back(tau);
        best.logLikenesses.push_back(value);
        if (!found || value < best.logLikeness) {
            best.tau = tau;
            best.logLikeness = value;
            found = true;
        }
    }
    if (!found) throw InputError("", 0, "phases", "too few samples to split (" + std::to_string(n) + " of dimension " + std::to_string(m) + ")");
    return best;
}

Eigen::MatrixXd phaseSamples(const GraspMapping& mapping, int graspType, bool withVelocities, std::vector<Eigen::Index>* rowsOut)
{
    const auto& table = mapping.joints;
    std::vector<Eigen::Index> rows;
    for (Eigen::Index r = 0; r < table.samples.rows(); ++r)
        if (mapping.graspType[size_t(r)] == graspType) rows.push_back(r);
    const int n = int(mapping.handColumns.size());
    Eigen::MatrixXd z(Eigen::Index(rows.size()), 1 + (withVelocities ? 2 : 1) * n);
    for (size_t i = 0; i < rows.size(); ++i) {
        const Eigen::Index r = rows[i];
        z(Eigen::Index(i), 0) = mapping.phaseTime[size_t(r)];
        for (int j = 0; j < n; ++j) z(Eigen::Index(i), 1 + j) = table.samples(r, mapping.handColumns[size_t(j)]);
        if (!withVelocities) continue;
        // central differences within the run
        const bool hasPrev = r > 0 && table.runs[size_t(r - 1)] == table.runs[size_t(r)];
        const bool hasNext = r + 1 < table.samples.rows() && table.runs[size_t(r + 1)] == table.runs[size_t(r)];
        const Eigen::Index a = hasPrev ? r - 1 : r, b = hasNext ? r + 1 : r;
        const double dt = table.times[size_t(b)] - table.times[size_t(a)];
        for (int j = 0; j < n; ++j) {
            const int c = mapping.handColumns[size_t(j)];
            z(Eigen::Index(i), 1 + n + j) = dt > 0 ? (table.samples(b, c) - table.samples(a, c)) / dt : 0.0;
        }
    }
    if (rowsOut) *rowsOut = rows;
    return z;
}

std::vector<PhaseSplit> splitGraspPhases(const GraspMapping& mapping, const PhaseSplitOptions& options)
{
    std::set<int> types(mapping.graspType.begin(), mapping.graspType.end());
    std::vector<PhaseSplit> splits;
    for (int type : types) {
        PhaseSplit split = splitPhases(phaseSamples(mapping, type, options.withVelocities), options);
        split.graspType = type;
        splits.push_back(std::move(split));
    }
    return splits;
}

}  // namespace sinergia::hands
