#include "core/trajectory/phase_plane.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sinergia::trajectory {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// A tangent component below this counts as zero.
constexpr double kTinyTangent = 1e-12;
/// Half-width of the numerical derivative of the acceleration limit curve [rad].
constexpr double kSlopeStep = 1e-6;

}  // namespace

PhasePlane::PhasePlane(const BlendedPath& path, Eigen::VectorXd velocity, Eigen::VectorXd acceleration)
    : m_path(path), m_velocity(std::move(velocity)), m_acceleration(std::move(acceleration))
{
}

double PhasePlane::pathAcceleration(double s, double sd, bool maximum) const
{
    // each joint: |t_j sdd + c_j sd^2| <= a_j bounds sdd from both sides
    const Eigen::VectorXd t = m_path.tangent(s), c = m_path.curvature(s);
    const double sign = maximum ? 1.0 : -1.0;
    double bound = kInfinity;
    for (Eigen::Index j = 0; j < t.size(); ++j)
        if (std::abs(t[j]) > kTinyTangent) bound = std::min(bound, m_acceleration[j] / std::abs(t[j]) - sign * c[j] * sd * sd / t[j]);
    return sign * bound;
}

double PhasePlane::accelerationLimit(double s) const
{
    // the bounds of every pair of joints must overlap; a joint without tangent bounds sd alone
    const Eigen::VectorXd t = m_path.tangent(s), c = m_path.curvature(s);
    double limit = kInfinity;
    for (Eigen::Index i = 0; i < t.size(); ++i) {
        if (std::abs(t[i]) <= kTinyTangent) {
            if (c[i] != 0.0) limit = std::min(limit, std::sqrt(m_acceleration[i] / std::abs(c[i])));
            continue;
        }
        for (Eigen::Index j = i + 1; j < t.size(); ++j) {
            if (std::abs(t[j]) <= kTinyTangent) continue;
            const double spread = std::abs(c[i] / t[i] - c[j] / t[j]);
            if (spread > 0)
                limit = std::min(limit, std::sqrt((m_acceleration[i] / std::abs(t[i]) + m_acceleration[j] / std::abs(t[j])) / spread));
        }
    }
    return limit;
}

double PhasePlane::accelerationLimitSlope(double s) const
{
    const double ahead = accelerationLimit(s + kSlopeStep), behind = accelerationLimit(s - kSlopeStep);
    if (std::isinf(ahead) && std::isinf(behind)) return 0.0;
    return (ahead - behind) / (2.0 * kSlopeStep);
}

double PhasePlane::velocityLimit(double s) const
{
    return (m_velocity.array() / m_path.tangent(s).array().abs().max(kTinyTangent)).minCoeff();
}

double PhasePlane::velocityLimitSlope(double s) const
{
    // d/ds (v_j / |t_j|) for the limiting joint
    const Eigen::VectorXd t = m_path.tangent(s), c = m_path.curvature(s);
    Eigen::Index j;
    (m_velocity.array() / t.array().abs().max(kTinyTangent)).minCoeff(&j);
    const double tj = std::abs(t[j]) > kTinyTangent ? t[j] : kTinyTangent;
    return -m_velocity[j] * c[j] / (tj * std::abs(tj));
}

double PhasePlane::limit(double s) const { return std::min(accelerationLimit(s), velocityLimit(s)); }

}  // namespace sinergia::trajectory
