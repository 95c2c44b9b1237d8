#pragma once

#include <cstddef>
#include <vector>

namespace sinergia::motion {

/// An exponential density P(x) = lambda exp(-lambda x), x >= 0 (seed 002 S3.1), fitted by maximum
/// likelihood, lambda = 1 / mean, and checked by leave-one-out cross-validation.
struct ExponentialDensity {
    double rate = 1.0;                  ///< lambda [1 / unit of x]
    std::size_t samples = 0;
    double looMeanLogLikelihood = 0.0;  ///< mean over i of log P(x_i) under the fit without x_i
    double looRateSpread = 0.0;         ///< largest |lambda_-i / lambda - 1| over the left-out fits

    double density(double x) const;
};

/// The maximum-likelihood fit of `values` (negatives count as 0). `floor` keeps the mean above
/// zero, so that a constant-zero sample gives a finite rate. Fewer than one value: rate 1.
ExponentialDensity fitExponential(const std::vector<double>& values, double floor = 1e-6);

/// P(y | x): an exponential density of y in each of `bins` quantile bins of the parent x
/// (SEED_SPECS S6.5). A bin with fewer than `minSamples` pairs takes the density of all pairs.
class BinnedConditional {
public:
    BinnedConditional() = default;
    BinnedConditional(const std::vector<double>& parent, const std::vector<double>& child, int bins, int minSamples = 5);
    /// A fitted conditional as a model file holds it: `bins.size() == edges.size() + 1` (or both empty).
    static BinnedConditional fromParts(std::vector<double> edges, std::vector<ExponentialDensity> bins);
    double density(double child, double parent) const;
    const std::vector<double>& edges() const { return m_edges; }
    const std::vector<ExponentialDensity>& bins() const { return m_bins; }

private:
    std::vector<double> m_edges;  ///< bins - 1 cut points of the parent, ascending
    std::vector<ExponentialDensity> m_bins;
};

/// P(z | x, y): an exponential density of z in each cell of quantile bins of x and of y.
class BinnedConditional2 {
public:
    BinnedConditional2() = default;
    BinnedConditional2(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z, int bins,
                       int minSamples = 5);
    /// A fitted conditional as a model file holds it:
    /// `cells.size() == (xEdges.size() + 1) * (yEdges.size() + 1)` (or no cells).
    static BinnedConditional2 fromParts(int bins, std::vector<double> xEdges, std::vector<double> yEdges,
                                        std::vector<ExponentialDensity> cells);
    double density(double z, double x, double y) const;
    int binCount() const { return m_bins; }
    const std::vector<double>& xEdges() const { return m_xEdges; }
    const std::vector<double>& yEdges() const { return m_yEdges; }
    const std::vector<ExponentialDensity>& cells() const { return m_cells; }

private:
    int m_bins = 1;
    std::vector<double> m_xEdges, m_yEdges;
    std::vector<ExponentialDensity> m_cells;  ///< x-bin major
};

}  // namespace sinergia::motion
