#include "core/synergy/virtual_basis.h"

#include "core/common/error.h"

#include <algorithm>
#include <cmath>

namespace sinergia::synergy {

SynergyBasis virtualBasis(const std::vector<Eigen::VectorXd>& waypoints, const std::vector<std::string>& jointNames,
                          double step, double alpha, double beta)
{
    if (waypoints.size() < 2) throw InputError("", 0, "waypoints", "a virtual basis needs a path of at least 2 waypoints");
    if (!(step > 0)) throw InputError("", 0, "step", "must be positive");
    std::vector<Eigen::VectorXd> samples{waypoints.front()};
    for (size_t s = 0; s + 1 < waypoints.size(); ++s) {
        const Eigen::VectorXd delta = waypoints[s + 1] - waypoints[s];
        const int steps = std::max(1, int(std::ceil(delta.cwiseAbs().maxCoeff() / step - 1e-9)));
        for (int i = 1; i <= steps; ++i) samples.push_back(waypoints[s] + (double(i) / steps) * delta);
    }
    Eigen::MatrixXd matrix(Eigen::Index(samples.size()), Eigen::Index(jointNames.size()));
    for (size_t r = 0; r < samples.size(); ++r) matrix.row(Eigen::Index(r)) = samples[r].transpose();
    SynergyBasis basis = computeSynergyBasis(matrix, jointNames, alpha, beta, "");
    basis.name = "virtual";
    return basis;
}

std::vector<RankedBasis> rankByLikeness(const SynergyBasis& basis, const std::vector<SynergyBasis>& library,
                                        const std::vector<std::string>& names, const std::string& exclude,
                                        const LikenessOptions& options)
{
    std::vector<RankedBasis> ranked;
    for (size_t i = 0; i < library.size(); ++i)
        if (names[i] != exclude) {
            const double logL = logLikeness(basis, library[i], options);
            ranked.push_back({names[i], std::exp(logL), logL});
        }
    // by ln L: bases unlike the virtual one all have L = 0 in double precision
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const RankedBasis& a, const RankedBasis& b) { return a.logLikeness > b.logLikeness; });
    return ranked;
}

}  // namespace sinergia::synergy
