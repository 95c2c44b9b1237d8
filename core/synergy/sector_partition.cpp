#include "core/synergy/sector_partition.h"

#include "core/common/error.h"
#include "core/common/named_values.h"
#include "core/synergy/likeness.h"
#include "core/synergy/subspace.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

namespace sinergia::synergy {
namespace {

double wrapAngle(double a)
{
    // to (-pi, pi]
    double w = std::fmod(a + M_PI, 2.0 * M_PI);
    if (w <= 0) w += 2.0 * M_PI;
    return w - M_PI;
}

double aspect(double rho0, double rho1, double phi0, double phi1)
{
    return 0.5 * (rho0 + rho1) * (phi1 - phi0) / (rho1 - rho0);
}

/// Sums of one group of samples, centred on the parent's mean: count, sum, sum of outer products.
struct Moments {
    long long n = 0;
    Eigen::VectorXd sum;
    Eigen::MatrixXd outer;
    explicit Moments(Eigen::Index m = 0) : sum(Eigen::VectorXd::Zero(m)), outer(Eigen::MatrixXd::Zero(m, m)) {}
    void add(const Moments& o)
    {
        n += o.n;
        sum += o.sum;
        outer += o.outer;
    }
};

/// The basis of a group from its moments about `centre`; `regulariser` added to the covariance.
SynergyBasis basisOf(const Moments& m, const Eigen::VectorXd& centre, double regulariser, const std::vector<std::string>& names,
                     const SectorRules& rules)
{
    const Eigen::VectorXd offset = m.sum / double(m.n);
    Eigen::MatrixXd covariance = (m.outer - double(m.n) * offset * offset.transpose()) / double(std::max<long long>(1, m.n - 1));
    covariance = 0.5 * (covariance + covariance.transpose());
    covariance.diagonal().array() += regulariser;
    return basisFromMoments(centre + offset, covariance, m.n, names, rules.alpha, rules.beta, "");
}

class Builder {
public:
    Builder(const Eigen::VectorXd& rho, const Eigen::VectorXd& phi, const Eigen::MatrixXd& arms, const std::vector<std::string>& names,
            const SectorRules& rules, SectorPartition& out)
        : m_rho(rho), m_phi(phi), m_arms(arms), m_names(names), m_rules(rules), m_out(out)
    {
    }

    /// Builds the node for `rows` inside the given bounds; returns its index.
    int build(std::vector<int> rows, double rho0, double rho1, double phi0, double phi1, int parent, int depth)
    {
        const int index = static_cast<int>(m_out.nodes.size());
        m_out.nodes.emplace_back();
        {
            Sector& s = m_out.nodes.back();
            s.rho0 = rho0, s.rho1 = rho1, s.phi0 = phi0, s.phi1 = phi1;
            s.parent = parent;
            s.samples = static_cast<long long>(rows.size());
        }
        const Eigen::Index m = m_arms.cols();
        Eigen::VectorXd centre = Eigen::VectorXd::Zero(m);
        for (int r : rows) centre += m_arms.row(r).transpose();
        centre /= double(std::max<size_t>(1, rows.size()));
        Moments all(m);
        const double bounds[2][2] = {{rho0, rho1}, {phi0, phi1}};
        // per axis, the samples binned between the cuts, and their moments
        const int bins = m_rules.cuts + 1;
        std::vector<std::vector<Moments>> binned(2, std::vector<Moments>(size_t(bins), Moments(m)));
        std::vector<std::vector<int>> binOf(2, std::vector<int>(rows.size()));
        for (int axis = 0; axis < 2; ++axis) {
            const double lo = bounds[axis][0], hi = bounds[axis][1];
            std::vector<std::vector<int>> members(static_cast<size_t>(bins), std::vector<int>());
            for (size_t i = 0; i < rows.size(); ++i) {
                const double v = axis == 0 ? m_rho[rows[i]] : m_phi[rows[i]];
                int b = static_cast<int>(std::floor((v - lo) / (hi - lo) * bins));
                b = std::clamp(b, 0, bins - 1);
                // a value on a cut belongs above it, whatever the rounding of the division
                if (b > 0 && v < cutValue(lo, hi, b)) --b;
                if (b + 1 < bins && v >= cutValue(lo, hi, b + 1)) ++b;
                binOf[size_t(axis)][i] = b;
                members[size_t(b)].push_back(rows[i]);
            }
            for (int b = 0; b < bins; ++b) {
                Moments& mo = binned[size_t(axis)][size_t(b)];
                const auto& mem = members[size_t(b)];
                if (mem.empty()) continue;
                Eigen::MatrixXd x(Eigen::Index(mem.size()), m);
                for (size_t k = 0; k < mem.size(); ++k) x.row(Eigen::Index(k)) = m_arms.row(mem[k]) - centre.transpose();
                mo.n = static_cast<long long>(mem.size());
                mo.sum = x.colwise().sum().transpose();
                mo.outer.noalias() = x.transpose() * x;
            }
            if (axis == 0)
                for (const auto& mo : binned[0]) all.add(mo);
        }
        m_out.nodes[size_t(index)].basis = basisOf(all, centre, 0.0, m_names, m_rules);
        if (depth >= m_rules.maxDepth || int(rows.size()) < 2 * m_rules.minSamples) return index;
        const SynergyBasis parentBasis = basisOf(all, centre, m_rules.regulariser, m_names, m_rules);
        LikenessOptions options;
        options.varianceFloor = 0.0;  // the regulariser is in the covariances

        // the best valid cut over both axes
        double bestLogF = std::numeric_limits<double>::infinity();
        int bestAxis = -1, bestCut = -1;
        for (int axis = 0; axis < 2; ++axis) {
            const double lo = bounds[axis][0], hi = bounds[axis][1];
            Moments below(m);
            for (int j = 1; j < bins; ++j) {
                below.add(binned[size_t(axis)][size_t(j - 1)]);
                Moments above(m);
                above.n = all.n - below.n;
                above.sum = all.sum - below.sum;
                above.outer = all.outer - below.outer;
                if (below.n < m_rules.minSamples || above.n < m_rules.minSamples) continue;
                const double c = cutValue(lo, hi, j);
                double r[2][4] = {{rho0, rho1, phi0, phi1}, {rho0, rho1, phi0, phi1}};
                r[0][axis == 0 ? 1 : 3] = c;
                r[1][axis == 0 ? 0 : 2] = c;
                bool valid = true;
                for (const auto& b : r) {
                    const double ar = aspect(b[0], b[1], b[2], b[3]);
                    valid = valid && ar >= m_rules.aspectMin - 1e-12 && ar <= m_rules.aspectMax + 1e-12;
                }
                if (!valid) continue;
                const SynergyBasis lower = basisOf(below, centre, m_rules.regulariser, m_names, m_rules);
                const SynergyBasis upper = basisOf(above, centre, m_rules.regulariser, m_names, m_rules);
                const double logF = m_rules.siblingLikeness
                                        ? logLikeness(lower, upper, options)
                                        : std::max(logLikeness(parentBasis, lower, options), logLikeness(parentBasis, upper, options));
                if (logF < bestLogF) {
                    bestLogF = logF;
                    bestAxis = axis;
                    bestCut = j;
                }
            }
        }
        if (bestAxis < 0) return index;
        if (m_rules.likenessStop > 0.0 && bestLogF > std::log(m_rules.likenessStop)) return index;
        if (int(m_out.leaves().size()) + 1 > m_rules.maxSectors) return index;

        const double lo = bounds[bestAxis][0], hi = bounds[bestAxis][1];
        const double c = cutValue(lo, hi, bestCut);
        std::vector<int> lowerRows, upperRows;
        for (size_t i = 0; i < rows.size(); ++i) (binOf[size_t(bestAxis)][i] < bestCut ? lowerRows : upperRows).push_back(rows[i]);
        rows.clear();
        rows.shrink_to_fit();
        {
            Sector& s = m_out.nodes[size_t(index)];
            s.axis = bestAxis;
            s.cut = c;
            s.f = std::exp(bestLogF);
            s.logF = bestLogF;
        }
        const int lower = bestAxis == 0 ? build(std::move(lowerRows), rho0, c, phi0, phi1, index, depth + 1)
                                        : build(std::move(lowerRows), rho0, rho1, phi0, c, index, depth + 1);
        const int upper = bestAxis == 0 ? build(std::move(upperRows), c, rho1, phi0, phi1, index, depth + 1)
                                        : build(std::move(upperRows), rho0, rho1, c, phi1, index, depth + 1);
        m_out.nodes[size_t(index)].lower = lower;
        m_out.nodes[size_t(index)].upper = upper;
        return index;
    }

private:
    double cutValue(double lo, double hi, int j) const { return lo + (hi - lo) * double(j) / double(m_rules.cuts + 1); }

    const Eigen::VectorXd& m_rho;
    const Eigen::VectorXd& m_phi;
    const Eigen::MatrixXd& m_arms;
    const std::vector<std::string>& m_names;
    const SectorRules& m_rules;
    SectorPartition& m_out;
};

}  // namespace

void PolarFrame::polar(double x, double y, double& rho, double& phi) const
{
    const double dx = x - centreX, dy = y - centreY;
    rho = std::hypot(dx, dy);
    phi = wrapAngle(std::atan2(dy, dx) - azimuth);
}

void PolarFrame::point(double rho, double phi, double& x, double& y) const
{
    x = centreX + rho * std::cos(azimuth + phi);
    y = centreY + rho * std::sin(azimuth + phi);
}

void PolarFrame::local(double x, double y, double& u, double& v) const
{
    const double dx = x - centreX, dy = y - centreY, c = std::cos(azimuth), s = std::sin(azimuth);
    u = c * dx + s * dy;
    v = -s * dx + c * dy;
}

void PolarFrame::global(double u, double v, double& x, double& y) const
{
    const double c = std::cos(azimuth), s = std::sin(azimuth);
    x = centreX + c * u - s * v;
    y = centreY + s * u + c * v;
}

const char* sectorPcaName(SectorPca pca)
{
    switch (pca) {
    case SectorPca::Arms: return "arms";
    case SectorPca::PositionAndArms: return "position+arms";
    case SectorPca::BaseAndArms: return "base+arms";
    }
    return "base+arms";
}

SectorPca sectorPcaFromName(const std::string& name, const std::string& field)
{
    return valueFromName(name, {SectorPca::BaseAndArms, SectorPca::PositionAndArms, SectorPca::Arms}, sectorPcaName, field);
}

double PolarFrame::relativeYaw(double x, double y, double yaw) const
{
    return wrapAngle(yaw - std::atan2(centreY - y, centreX - x));
}

double PolarFrame::worldYaw(double x, double y, double relative) const
{
    return wrapAngle(relative + std::atan2(centreY - y, centreX - x));
}

void SectorRules::check() const
{
    auto fail = [](const std::string& field, const std::string& why) { throw InputError("", 0, field, why); };
    if (!(rhoMin >= 0.0 && rhoMax > rhoMin && rhoMax <= 1000.0)) fail("rho", "needs 0 <= rho_min < rho_max <= 1000 m");
    if (!(phiMin >= -M_PI - 1e-12 && phiMax > phiMin && phiMax <= M_PI + 1e-12)) fail("phi", "needs -pi <= phi_min < phi_max <= pi");
    if (minSamples < 2 || minSamples > 100000000) fail("min-samples", "must be in [2, 1e8]");
    if (!(aspectMin > 0.0 && aspectMax >= aspectMin && aspectMax <= 1000.0)) fail("aspect", "needs 0 < min <= max <= 1000");
    if (cuts < 1 || cuts > 99) fail("cuts", "must be in [1, 99]");
    if (!(regulariser >= 0.0 && regulariser <= 1.0)) fail("regulariser", "must be in [0, 1] rad^2");
    if (!(likenessStop >= 0.0 && likenessStop <= 1.0)) fail("likeness-stop", "must be in [0, 1] (0: off)");
    if (!(alpha > 0.0 && alpha < 1.0) || !(beta >= 0.0 && beta < 1.0)) fail("alpha", "alpha in (0, 1), beta in [0, 1)");
    if (maxDepth < 0 || maxDepth > 64) fail("max-depth", "must be in [0, 64]");
    if (maxSectors < 1 || maxSectors > 100000) fail("max-sectors", "must be in [1, 100000]");
}

bool SectorRules::inRoot(double rho, double phi) const
{
    return std::isfinite(rho) && std::isfinite(phi) && rho >= rhoMin && rho <= rhoMax && phi >= phiMin && phi <= phiMax;
}

double Sector::aspectRatio() const { return aspect(rho0, rho1, phi0, phi1); }

std::vector<int> SectorPartition::leaves() const
{
    std::vector<int> out;
    for (size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].axis < 0) out.push_back(static_cast<int>(i));
    return out;
}

int SectorPartition::locate(double rho, double phi) const
{
    if (nodes.empty()) return -1;
    int n = 0;
    while (nodes[size_t(n)].axis >= 0) {
        const Sector& s = nodes[size_t(n)];
        n = (s.axis == 0 ? rho : phi) < s.cut ? s.lower : s.upper;
    }
    return n;
}

bool SectorPartition::hasCoupledPoints() const
{
    const std::vector<int> leafList = leaves();
    return hasBaseAndArmBases() &&
           std::all_of(leafList.begin(), leafList.end(), [&](int leaf) { return nodes[size_t(leaf)].coupledPoints.rows() > 0; });
}

bool SectorPartition::hasBaseAndArmBases() const
{
    const std::vector<int> leafList = leaves();
    return !leafList.empty() && std::all_of(leafList.begin(), leafList.end(), [&](int leaf) { return nodes[size_t(leaf)].coupled.dimension() > 0; });
}

SectorPca SectorPartition::pca() const
{
    if (!hasBaseAndArmBases()) return SectorPca::Arms;
    const auto& names = nodes[size_t(leaves().front())].coupled.jointNames;
    return names.size() > 2 && names[2] == kFrameYaw ? SectorPca::BaseAndArms : SectorPca::PositionAndArms;
}

std::vector<SectorNeighbours> SectorPartition::neighbours() const
{
    std::vector<SectorNeighbours> out;
    const std::vector<int> leafList = leaves();
    auto touch = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(a)); };
    auto overlap = [](double a0, double a1, double b0, double b1) { return std::min(a1, b1) - std::max(a0, b0) > 1e-12; };
    LikenessOptions options;
    options.varianceFloor = 0.0;
    for (size_t i = 0; i < leafList.size(); ++i)
        for (size_t j = i + 1; j < leafList.size(); ++j) {
            const Sector& a = nodes[size_t(leafList[i])];
            const Sector& b = nodes[size_t(leafList[j])];
            const bool shareRho = (touch(a.rho1, b.rho0) || touch(b.rho1, a.rho0)) && overlap(a.phi0, a.phi1, b.phi0, b.phi1);
            const bool sharePhi = (touch(a.phi1, b.phi0) || touch(b.phi1, a.phi0)) && overlap(a.rho0, a.rho1, b.rho0, b.rho1);
            if (!shareRho && !sharePhi) continue;
            SynergyBasis ra = a.basis, rb = b.basis;
            for (SynergyBasis* s : {&ra, &rb}) s->sigma = (s->sigma.cwiseAbs2().array() + rules.regulariser).sqrt().matrix();
            out.push_back({leafList[i], leafList[j], likeness(ra, rb, options)});
        }
    return out;
}

SectorPartition buildSectorPartition(const Eigen::VectorXd& rho, const Eigen::VectorXd& phi, const Eigen::MatrixXd& arms,
                                     const std::vector<std::string>& names, const SectorRules& rules, const PolarFrame& frame)
{
    rules.check();
    if (rho.size() != phi.size() || rho.size() != arms.rows())
        throw InputError("", 0, "samples", "rho, phi and the arm joints have different sample counts");
    if (Eigen::Index(names.size()) != arms.cols()) throw InputError("", 0, "joint_names", "one name per arm joint is needed");
    const auto begin = std::chrono::steady_clock::now();
    SectorPartition out;
    out.jointNames = names;
    out.rules = rules;
    out.frame = frame;
    std::vector<int> rows;
    for (Eigen::Index i = 0; i < rho.size(); ++i) {
        if (rules.inRoot(rho[i], phi[i])) rows.push_back(static_cast<int>(i));
    }
    out.samples = static_cast<long long>(rows.size());
    out.outside = static_cast<long long>(rho.size()) - out.samples;
    if (out.samples < rules.minSamples)
        throw InputError("", 0, "samples", std::to_string(out.samples) + " samples in the root sector, fewer than the minimum " +
                                               std::to_string(rules.minSamples));
    Builder builder(rho, phi, arms, names, rules, out);
    builder.build(std::move(rows), rules.rhoMin, rules.rhoMax, rules.phiMin, rules.phiMax, -1, 0);
    out.buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return out;
}

void addBaseAndArmBases(SectorPartition& partition, const Eigen::VectorXd& rho, const Eigen::VectorXd& phi, const Eigen::MatrixXd& arms,
                        const Eigen::VectorXd& yaw)
{
    if (rho.size() != phi.size() || rho.size() != arms.rows() || (yaw.size() > 0 && yaw.size() != rho.size()))
        throw InputError("", 0, "samples", "rho, phi, the yaw and the arm joints have different sample counts");
    if (Eigen::Index(partition.jointNames.size()) != arms.cols()) throw InputError("", 0, "joint_names", "one name per arm joint is needed");
    const SectorRules& rules = partition.rules;
    std::vector<std::vector<Eigen::Index>> members(partition.nodes.size());
    for (Eigen::Index i = 0; i < rho.size(); ++i) {
        if (rules.inRoot(rho[i], phi[i])) members[size_t(partition.locate(rho[i], phi[i]))].push_back(i);
    }
    const bool withYaw = yaw.size() > 0;
    std::vector<std::string> names = {kFrameX, kFrameY};
    if (withYaw) names.push_back(kFrameYaw);
    names.insert(names.end(), partition.jointNames.begin(), partition.jointNames.end());
    for (int leaf : partition.leaves()) {
        const std::vector<Eigen::Index>& m = members[size_t(leaf)];
        Eigen::MatrixXd samples(Eigen::Index(m.size()), Eigen::Index(names.size()));
        for (size_t r = 0; r < m.size(); ++r) {
            const Eigen::Index i = m[r];
            samples(Eigen::Index(r), 0) = rho[i] * std::cos(phi[i]);
            samples(Eigen::Index(r), 1) = rho[i] * std::sin(phi[i]);
            if (withYaw) {
                double x = 0, y = 0;
                partition.frame.point(rho[i], phi[i], x, y);
                samples(Eigen::Index(r), 2) = partition.frame.relativeYaw(x, y, yaw[i]);
            }
            samples.row(Eigen::Index(r)).tail(arms.cols()) = arms.row(i);
        }
        Sector& sector = partition.nodes[size_t(leaf)];
        sector.coupled = computeSynergyBasis(samples, names, rules.alpha, rules.beta, "");
        // an even subsample of the samples, as coordinates of the box
        const SubspaceBox box(sector.coupled);
        const Eigen::Index count = std::min<Eigen::Index>(samples.rows(), kCoupledPoints);
        sector.coupledPoints.resize(count, box.dimension());
        for (Eigen::Index r = 0; r < count; ++r)
            sector.coupledPoints.row(r) = box.project(samples.row(r * samples.rows() / count).transpose()).z.transpose();
    }
}

}  // namespace sinergia::synergy
