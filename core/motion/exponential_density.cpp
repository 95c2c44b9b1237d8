#include "core/motion/exponential_density.h"

#include <algorithm>
#include <cmath>

namespace sinergia::motion {
namespace {

std::vector<double> quantileEdges(std::vector<double> v, int bins)
{
    std::vector<double> edges;
    if (v.empty() || bins < 2) return edges;
    std::sort(v.begin(), v.end());
    for (int b = 1; b < bins; ++b) edges.push_back(v[std::min(v.size() - 1, size_t(double(b) * double(v.size()) / bins))]);
    return edges;
}

size_t binOf(const std::vector<double>& edges, double x)
{
    return size_t(std::upper_bound(edges.begin(), edges.end(), x) - edges.begin());
}

}  // namespace

double ExponentialDensity::density(double x) const { return rate * std::exp(-rate * std::max(0.0, x)); }

ExponentialDensity fitExponential(const std::vector<double>& values, double floor)
{
    ExponentialDensity d;
    d.samples = values.size();
    if (values.empty()) return d;
    double sum = 0.0;
    for (double v : values) sum += std::max(0.0, v);
    const double n = double(values.size());
    d.rate = 1.0 / std::max(sum / n, floor);
    if (values.size() < 2) return d;
    // leave-one-out: the rate without x_i, and the log density of x_i under it
    double ll = 0.0;
    for (double v : values) {
        const double x = std::max(0.0, v);
        const double rate = 1.0 / std::max((sum - x) / (n - 1.0), floor);
        ll += std::log(rate) - rate * x;
        d.looRateSpread = std::max(d.looRateSpread, std::abs(rate / d.rate - 1.0));
    }
    d.looMeanLogLikelihood = ll / n;
    return d;
}

BinnedConditional::BinnedConditional(const std::vector<double>& parent, const std::vector<double>& child, int bins,
                                     int minSamples)
    : m_edges(quantileEdges(parent, bins))
{
    std::vector<std::vector<double>> groups(m_edges.size() + 1);
    for (size_t i = 0; i < parent.size(); ++i) groups[binOf(m_edges, parent[i])].push_back(child[i]);
    const ExponentialDensity all = fitExponential(child);
    for (const auto& g : groups) m_bins.push_back(int(g.size()) >= minSamples ? fitExponential(g) : all);
}

BinnedConditional BinnedConditional::fromParts(std::vector<double> edges, std::vector<ExponentialDensity> bins)
{
    BinnedConditional c;
    c.m_edges = std::move(edges);
    c.m_bins = std::move(bins);
    return c;
}

double BinnedConditional::density(double child, double parent) const
{
    return m_bins.empty() ? 1.0 : m_bins[binOf(m_edges, parent)].density(child);
}

BinnedConditional2::BinnedConditional2(const std::vector<double>& x, const std::vector<double>& y,
                                       const std::vector<double>& z, int bins, int minSamples)
    : m_bins(std::max(1, bins)), m_xEdges(quantileEdges(x, m_bins)), m_yEdges(quantileEdges(y, m_bins))
{
    const size_t nx = m_xEdges.size() + 1, ny = m_yEdges.size() + 1;
    std::vector<std::vector<double>> groups(nx * ny);
    for (size_t i = 0; i < z.size(); ++i) groups[binOf(m_xEdges, x[i]) * ny + binOf(m_yEdges, y[i])].push_back(z[i]);
    const ExponentialDensity all = fitExponential(z);
    for (const auto& g : groups) m_cells.push_back(int(g.size()) >= minSamples ? fitExponential(g) : all);
}

BinnedConditional2 BinnedConditional2::fromParts(int bins, std::vector<double> xEdges, std::vector<double> yEdges,
                                                 std::vector<ExponentialDensity> cells)
{
    BinnedConditional2 c;
    c.m_bins = bins;
    c.m_xEdges = std::move(xEdges);
    c.m_yEdges = std::move(yEdges);
    c.m_cells = std::move(cells);
    return c;
}

double BinnedConditional2::density(double z, double x, double y) const
{
    if (m_cells.empty()) return 1.0;
    const size_t ny = m_yEdges.size() + 1;
    return m_cells[binOf(m_xEdges, x) * ny + binOf(m_yEdges, y)].density(z);
}

}  // namespace sinergia::motion
