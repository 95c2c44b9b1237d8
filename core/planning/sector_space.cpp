#include "core/planning/sector_space.h"

#include "core/common/error.h"
#include "core/common/named_values.h"
#include "core/scene/scene.h"

#include <algorithm>
#include <cmath>

namespace sinergia::planning {
namespace {

int indexOf(const scene::Scene& scene, const std::string& name, const std::string& field)
{
    const auto& names = scene.jointNames();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw InputError("", 0, field, "the scene has no joint '" + name + "'");
    return static_cast<int>(it - names.begin());
}

/// centre + spread N(0, 1) by Box-Muller from two uniforms, drawn again (up to 8 times) where it
/// falls outside [-lambda, lambda], then clamped to it (0.3 % of draws about the centre of a 95 %
/// box, lambda = 2.95, fall outside).
double truncatedNormal(const PlanningSpace::UniformSource& uniform, double centre, double spread, double lambda)
{
    double u = centre;
    for (int attempt = 0; attempt < 8; ++attempt) {
        u = centre + spread * std::sqrt(-2.0 * std::log(uniform(0.0, 1.0) + 1e-300)) * std::cos(2.0 * M_PI * uniform(0.0, 1.0));
        if (std::abs(u) <= lambda) return u;
    }
    return std::clamp(u, -lambda, lambda);
}

}  // namespace

const char* sectorDrawName(SectorDraw draw)
{
    switch (draw) {
    case SectorDraw::Uniform: return "uniform";
    case SectorDraw::Demonstrations: return "demonstrations";
    case SectorDraw::Gaussian: break;
    }
    return "gaussian";
}

SectorDraw effectiveSectorDraw(SectorDraw draw, const synergy::SectorPartition& partition)
{
    return draw == SectorDraw::Demonstrations && !partition.hasCoupledPoints() ? SectorDraw::Gaussian : draw;
}

void checkKernelWidth(double width, SectorDraw draw, const std::string& field)
{
    if (draw != SectorDraw::Demonstrations) throw InputError("", 0, field, "is the width of the demonstrations draw's kernel");
    if (!(width > 0.0 && width <= kMaxKernelWidth))
        throw InputError("", 0, field, "must be in (0, " + std::to_string(int(kMaxKernelWidth)) + "] (times Silverman's rule)");
}

SectorDraw sectorDrawFromName(const std::string& name, const std::string& field)
{
    return valueFromName(name, {SectorDraw::Gaussian, SectorDraw::Uniform, SectorDraw::Demonstrations}, sectorDrawName, field);
}

SectorSpace::SectorSpace(const scene::Scene& scene, const synergy::SectorPartition& partition, SectorDraw draw, double kernelWidth)
    : m_partition(partition), m_draw(effectiveSectorDraw(draw, partition)), m_lower(scene.lowerLimits()), m_upper(scene.upperLimits())
{
    if (!std::isfinite(kernelWidth) || kernelWidth <= 0.0) throw InputError("", 0, "kernel_width", "must be a positive number (a multiple of Silverman's width)");
    if (partition.baseJoints.size() != 3) throw InputError("", 0, "base_joints", "the partition does not name the base's x, y and yaw joints");
    if (partition.nodes.empty()) throw InputError("", 0, "nodes", "the partition has no sectors");
    for (int i = 0; i < 3; ++i) m_base[size_t(i)] = indexOf(scene, partition.baseJoints[size_t(i)], "base_joints");
    for (const auto& name : partition.jointNames) m_arms.push_back(indexOf(scene, name, "joint_names"));
    m_boxes.resize(partition.nodes.size());
    m_coupled.resize(partition.nodes.size());
    m_bandwidth.assign(partition.nodes.size(), 0.0);
    const bool baseAndArms = partition.hasBaseAndArmBases();
    m_coupledYaw = partition.pca() == synergy::SectorPca::BaseAndArms;
    for (int leaf : partition.leaves()) {
        const synergy::Sector& s = partition.nodes[size_t(leaf)];
        m_boxes[size_t(leaf)] = std::make_unique<synergy::SubspaceBox>(s.basis);
        if (!baseAndArms) continue;
        if (s.coupled.dimension() != int(m_arms.size()) + coupledBase())
            throw InputError("", 0, "coupled_basis", "a sector's base-and-arms basis is not of the base's position, its yaw like the others', and the arms");
        m_coupled[size_t(leaf)] = std::make_unique<synergy::SubspaceBox>(s.coupled);
        if (m_draw == SectorDraw::Demonstrations) {
            if (s.coupledPoints.cols() != m_coupled[size_t(leaf)]->dimension())
                throw InputError("", 0, "coupled_points", "a sector's demonstrated points are not of its base-and-arms basis's p");
            // Silverman's rule for a d-dimensional Gaussian kernel over n points of unit spread
            const double d = double(s.coupledPoints.cols()), n = double(s.coupledPoints.rows());
            m_bandwidth[size_t(leaf)] = kernelWidth * std::pow(4.0 / (d + 2.0), 1.0 / (d + 4.0)) * std::pow(n, -1.0 / (d + 4.0));
        }
        m_leaves.push_back(leaf);
        m_cumulativeSamples.push_back((m_cumulativeSamples.empty() ? 0.0 : m_cumulativeSamples.back()) + double(s.samples));
    }
}

double SectorSpace::drawAlong(const UniformSource& uniform, double lambda) const
{
    if (m_draw == SectorDraw::Uniform) return uniform(-lambda, lambda);
    return truncatedNormal(uniform, 0.0, 1.0, lambda);
}

void SectorSpace::drawCoupled(const UniformSource& uniform, int k, Eigen::VectorXd& u) const
{
    const synergy::SubspaceBox& coupled = *m_coupled[size_t(k)];
    u.resize(coupled.dimension());
    if (m_draw != SectorDraw::Demonstrations) {
        for (int j = 0; j < coupled.dimension(); ++j) u[j] = drawAlong(uniform, coupled.lambda());
        return;
    }
    // one demonstrated point, moved by the kernel
    const Eigen::MatrixXd& points = m_partition.nodes[size_t(k)].coupledPoints;
    const auto row = std::min<Eigen::Index>(Eigen::Index(uniform(0.0, double(points.rows()))), points.rows() - 1);
    for (int j = 0; j < coupled.dimension(); ++j) u[j] = truncatedNormal(uniform, points(row, j), m_bandwidth[size_t(k)], coupled.lambda());
}

Eigen::VectorXd SectorSpace::coupledVector(const Eigen::VectorXd& z) const
{
    const Eigen::Index first = coupledBase();
    Eigen::VectorXd v(Eigen::Index(m_arms.size()) + first);
    m_partition.frame.local(z[m_base[0]], z[m_base[1]], v[0], v[1]);
    if (m_coupledYaw) v[2] = m_partition.frame.relativeYaw(z[m_base[0]], z[m_base[1]], z[m_base[2]]);
    for (size_t i = 0; i < m_arms.size(); ++i) v[first + Eigen::Index(i)] = z[m_arms[i]];
    return v;
}

bool SectorSpace::armsWithinLimits(const Eigen::VectorXd& v, Eigen::Index first) const
{
    for (size_t i = 0; i < m_arms.size(); ++i)
        if (v[first + Eigen::Index(i)] < m_lower[m_arms[i]] || v[first + Eigen::Index(i)] > m_upper[m_arms[i]]) return false;
    return true;
}

void SectorSpace::setArms(const Eigen::VectorXd& arms, Eigen::VectorXd& z) const
{
    for (size_t i = 0; i < m_arms.size(); ++i) z[m_arms[i]] = std::clamp(arms[Eigen::Index(i)], m_lower[m_arms[i]], m_upper[m_arms[i]]);
}

int SectorSpace::sector(const Eigen::VectorXd& q) const
{
    double rho = 0, phi = 0;
    m_partition.frame.polar(q[m_base[0]], q[m_base[1]], rho, phi);
    return m_partition.locate(rho, phi);
}

void SectorSpace::project(Eigen::VectorXd& z) const
{
    const int k = sector(z);
    // within the joint limits (where the box reaches beyond them)
    if (const auto& coupled = m_coupled[size_t(k)]) {
        setArms(coupled->project(coupledVector(z)).point.tail(Eigen::Index(m_arms.size())), z);
        return;
    }
    Eigen::VectorXd arms(Eigen::Index(m_arms.size()));
    for (size_t i = 0; i < m_arms.size(); ++i) arms[Eigen::Index(i)] = z[m_arms[i]];
    setArms(m_boxes[size_t(k)]->project(arms).point, z);
}

Eigen::VectorXd SectorSpace::projected(const Eigen::VectorXd& q) const
{
    Eigen::VectorXd z = q;
    project(z);
    return z;
}

void SectorSpace::sample(const UniformSource& uniform, Eigen::VectorXd& z) const
{
    z.resize(dimension());
    for (int i = 0; i < dimension(); ++i) z[i] = uniform(m_lower[i], m_upper[i]);
    if (!m_leaves.empty() && m_cumulativeSamples.back() > 0.0) {
        // base position and arms together where the demonstrations were: the sector drawn with
        // its share of their samples, then a point of its base-and-arms box (redrawn a few times
        // until the base is in the sector and within its limits and the arms within theirs)
        const double pick = uniform(0.0, m_cumulativeSamples.back());
        const size_t i = size_t(std::upper_bound(m_cumulativeSamples.begin(), m_cumulativeSamples.end(), pick) - m_cumulativeSamples.begin());
        const int k = m_leaves[std::min(i, m_leaves.size() - 1)];
        const synergy::SubspaceBox& coupled = *m_coupled[size_t(k)];
        Eigen::VectorXd u;
        for (int attempt = 0; attempt < 16; ++attempt) {
            drawCoupled(uniform, k, u);
            const Eigen::VectorXd v = coupled.lift(u);
            double x = 0, y = 0, rho = 0, phi = 0;
            m_partition.frame.global(v[0], v[1], x, y);
            m_partition.frame.polar(x, y, rho, phi);
            const double yaw = m_coupledYaw ? m_partition.frame.worldYaw(x, y, v[2]) : z[m_base[2]];
            const bool inside = m_partition.locate(rho, phi) == k && x >= m_lower[m_base[0]] && x <= m_upper[m_base[0]] &&
                                y >= m_lower[m_base[1]] && y <= m_upper[m_base[1]] && yaw >= m_lower[m_base[2]] &&
                                yaw <= m_upper[m_base[2]] && armsWithinLimits(v, coupledBase());
            if (!inside) continue;
            z[m_base[0]] = x;
            z[m_base[1]] = y;
            z[m_base[2]] = yaw;
            setArms(v.tail(Eigen::Index(m_arms.size())), z);
            return;
        }
        // none of the draws fitted: the base uniform over the root sector, the arms projected
    }
    // the base: uniform over the root sector's area, within the base's limits (bounded retries)
    const synergy::SectorRules& r = m_partition.rules;
    for (int attempt = 0; attempt < 64; ++attempt) {
        const double rho = std::sqrt(uniform(r.rhoMin * r.rhoMin, r.rhoMax * r.rhoMax));
        const double phi = uniform(r.phiMin, r.phiMax);
        double x = 0, y = 0;
        m_partition.frame.point(rho, phi, x, y);
        const bool inside = x >= m_lower[m_base[0]] && x <= m_upper[m_base[0]] && y >= m_lower[m_base[1]] && y <= m_upper[m_base[1]];
        if (inside || attempt == 63) {
            z[m_base[0]] = std::clamp(x, m_lower[m_base[0]], m_upper[m_base[0]]);
            z[m_base[1]] = std::clamp(y, m_lower[m_base[1]], m_upper[m_base[1]]);
            break;
        }
    }
    const int k = sector(z);
    if (m_coupled[size_t(k)]) {
        project(z);
        return;
    }
    // the arms: uniform in the box of the base's sector, redrawn (a few times) where the box
    // reaches beyond the joint limits, else clamped to them
    const synergy::SubspaceBox& box = *m_boxes[size_t(k)];
    Eigen::VectorXd u(box.dimension());
    Eigen::VectorXd arms;
    for (int attempt = 0; attempt < 16; ++attempt) {
        for (int j = 0; j < box.dimension(); ++j) u[j] = drawAlong(uniform, box.lambda());
        arms = box.lift(u);
        if (armsWithinLimits(arms, 0)) break;
    }
    setArms(arms, z);
}

}  // namespace sinergia::planning
