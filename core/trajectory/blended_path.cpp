#include "core/trajectory/blended_path.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace sinergia::trajectory {
namespace {

/// Below this turning angle [rad] a waypoint is straight on and gets no arc.
constexpr double kStraightOn = 1e-9;
/// Segments shorter than this [rad] are dropped (an arc took all of them).
constexpr double kNegligibleLength = 1e-12;

/// The arc at one corner: how far it reaches along each segment and its geometry.
struct Corner {
    double reach = 0.0;  ///< distance from the waypoint to each tangent point [rad]
    double radius = 0.0, angle = 0.0;
    Eigen::VectorXd start, x, y;
};

/// The angle between unit vectors, accurate near 0 and pi.
double angleBetween(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
    return 2.0 * std::atan2((a - b).norm(), (a + b).norm());
}

Corner cornerAt(const Eigen::VectorXd& before, const Eigen::VectorXd& middle, const Eigen::VectorXd& after, double maxDeviation)
{
    Corner c;
    const Eigen::VectorXd in = middle - before, out = after - middle;
    const Eigen::VectorXd d1 = in.normalized(), d2 = out.normalized();
    c.angle = angleBetween(d1, d2);
    if (c.angle < kStraightOn) return c;
    // as Kunz & Stilman: the tangent points lie `reach` from the waypoint, the
    // arc's midpoint maxDeviation from it; neither arc takes more than half a segment
    // (1 - cos(h) written as 2 sin^2(h/2), exact for small angles)
    const double half = 0.5 * c.angle;
    c.reach = std::min({0.5 * in.norm(), 0.5 * out.norm(), maxDeviation * std::sin(half) / (2.0 * std::pow(std::sin(0.5 * half), 2))});
    c.radius = c.reach / std::tan(half);
    // the arc starts at `start` heading along d1 and bends towards d2 (x points away from its centre)
    c.start = middle - c.reach * d1;
    c.x = -(d2 - d2.dot(d1) * d1).normalized();
    c.y = d1;
    return c;
}

}  // namespace

double BlendedPath::turningAngle(const Eigen::VectorXd& before, const Eigen::VectorXd& middle, const Eigen::VectorXd& after)
{
    return angleBetween((middle - before).normalized(), (after - middle).normalized());
}

double BlendedPath::blendRadius(const Eigen::VectorXd& before, const Eigen::VectorXd& middle, const Eigen::VectorXd& after,
                                double maxDeviation)
{
    const Corner c = cornerAt(before, middle, after, maxDeviation);
    return c.reach > 0 ? c.radius : std::numeric_limits<double>::infinity();
}

BlendedPath::BlendedPath(const std::vector<Eigen::VectorXd>& waypoints, double maxDeviation)
{
    assert(waypoints.size() >= 2);
    std::vector<Corner> corners(waypoints.size());
    for (size_t i = 1; i + 1 < waypoints.size(); ++i) corners[i] = cornerAt(waypoints[i - 1], waypoints[i], waypoints[i + 1], maxDeviation);

    // straight segments between the arcs' tangent points, each arc after its corner's segment
    Eigen::VectorXd cursor = waypoints.front();
    auto add = [this](Segment segment) {
        segment.begin = m_length;
        m_length += segment.length;
        m_segments.push_back(std::move(segment));
    };
    for (size_t i = 1; i < waypoints.size(); ++i) {
        const Eigen::VectorXd direction = (waypoints[i] - waypoints[i - 1]).normalized();
        const Eigen::VectorXd end = waypoints[i] - corners[i].reach * direction;
        const double length = (end - cursor).norm();
        if (length > kNegligibleLength) add(Segment{0.0, length, 0.0, cursor, direction, Eigen::VectorXd()});
        cursor = end;
        const Corner& c = corners[i];
        if (c.reach <= 0) continue;
        add(Segment{0.0, c.radius * c.angle, c.radius, c.start, c.x, c.y});
        cursor = waypoints[i] + c.reach * (waypoints[i + 1] - waypoints[i]).normalized();
    }

    // switching points: arc boundaries, and inside arcs where a joint's tangent crosses zero
    for (size_t k = 0; k < m_segments.size(); ++k) {
        const Segment& seg = m_segments[k];
        if (k > 0 && (seg.radius > 0 || m_segments[k - 1].radius > 0)) m_switchingPoints.push_back({seg.begin, true});
        if (seg.radius <= 0) continue;
        for (Eigen::Index j = 0; j < seg.x.size(); ++j) {
            // tangent_j(phi) = -x_j sin(phi) + y_j cos(phi) = 0
            if (seg.x[j] == 0.0 && seg.y[j] == 0.0) continue;
            double phi = seg.x[j] == 0.0 ? 0.5 * M_PI : std::atan(seg.y[j] / seg.x[j]);
            if (phi < 0) phi += M_PI;
            const double local = phi * seg.radius;
            if (local > 0 && local < seg.length) m_switchingPoints.push_back({seg.begin + local, false});
        }
    }
    std::sort(m_switchingPoints.begin(), m_switchingPoints.end(),
              [](const SwitchingPoint& a, const SwitchingPoint& b) { return a.s < b.s; });
}

const BlendedPath::Segment& BlendedPath::segmentAt(double s, double& local) const
{
    s = std::clamp(s, 0.0, m_length);
    auto it = std::upper_bound(m_segments.begin(), m_segments.end(), s, [](double v, const Segment& seg) { return v < seg.begin; });
    const Segment& seg = it == m_segments.begin() ? m_segments.front() : *std::prev(it);
    local = std::clamp(s - seg.begin, 0.0, seg.length);
    return seg;
}

Eigen::VectorXd BlendedPath::position(double s) const
{
    double local;
    const Segment& seg = segmentAt(s, local);
    if (seg.radius <= 0) return seg.origin + local * seg.x;
    // from the arc's start: r (cos(phi) - 1) = -2 r sin^2(phi/2), no cancellation for wide arcs
    const double phi = local / seg.radius;
    return seg.origin - (2.0 * seg.radius * std::pow(std::sin(0.5 * phi), 2)) * seg.x + (seg.radius * std::sin(phi)) * seg.y;
}

Eigen::VectorXd BlendedPath::tangent(double s) const
{
    double local;
    const Segment& seg = segmentAt(s, local);
    if (seg.radius <= 0) return seg.x;
    const double phi = local / seg.radius;
    return -std::sin(phi) * seg.x + std::cos(phi) * seg.y;
}

Eigen::VectorXd BlendedPath::curvature(double s) const
{
    double local;
    const Segment& seg = segmentAt(s, local);
    if (seg.radius <= 0) return Eigen::VectorXd::Zero(seg.x.size());
    const double phi = local / seg.radius;
    return -(std::cos(phi) * seg.x + std::sin(phi) * seg.y) / seg.radius;
}

const BlendedPath::SwitchingPoint* BlendedPath::nextSwitchingPoint(double s) const
{
    auto it = std::upper_bound(m_switchingPoints.begin(), m_switchingPoints.end(), s,
                               [](double v, const SwitchingPoint& p) { return v < p.s; });
    return it == m_switchingPoints.end() ? nullptr : &*it;
}

}  // namespace sinergia::trajectory
