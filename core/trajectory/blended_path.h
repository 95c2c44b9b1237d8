#pragma once

#include <Eigen/Core>
#include <vector>

namespace sinergia::trajectory {

/// A waypoint polyline in joint space made differentiable: straight segments joined at each
/// interior waypoint by a circular arc tangent to both segments, no farther than
/// `maxDeviation` [rad, Euclidean in joint space] from the waypoint (Kunz & Stilman 2012).
/// Parameterised by arc length s in [0, length()]; the tangent is a unit vector.
/// Arcs never overlap: each uses at most half of either neighbouring segment. A waypoint where
/// the path runs straight on (collinear) gets no arc.
class BlendedPath {
public:
    /// A point where the phase-plane limit curves may need a switch: a boundary between a
    /// straight segment and an arc (the curvature jumps: `discontinuity`), or a point inside
    /// an arc where one joint's tangent component crosses zero (the curve has a kink).
    struct SwitchingPoint {
        double s = 0.0;
        bool discontinuity = false;
    };

    /// @param waypoints at least two, consecutive ones distinct, no reversal at an interior
    ///                  waypoint (the caller stops there instead; see timeOptimal)
    BlendedPath(const std::vector<Eigen::VectorXd>& waypoints, double maxDeviation);

    double length() const { return m_length; }
    /// q(s) [rad]
    Eigen::VectorXd position(double s) const;
    /// dq/ds, unit length
    Eigen::VectorXd tangent(double s) const;
    /// d2q/ds2 [1/rad]; zero on straight segments
    Eigen::VectorXd curvature(double s) const;
    /// All switching points in increasing s, excluding 0 and length().
    const std::vector<SwitchingPoint>& switchingPoints() const { return m_switchingPoints; }
    /// The first switching point strictly after s, or nullptr.
    const SwitchingPoint* nextSwitchingPoint(double s) const;

    /// The turning angle [rad] at waypoint `middle` between segments from `before` and to
    /// `after` (0: straight on, pi: full reversal).
    static double turningAngle(const Eigen::VectorXd& before, const Eigen::VectorXd& middle, const Eigen::VectorXd& after);
    /// The radius [rad] of the arc that would blend that corner (infinite when straight on).
    static double blendRadius(const Eigen::VectorXd& before, const Eigen::VectorXd& middle, const Eigen::VectorXd& after,
                              double maxDeviation);

private:
    /// A straight segment (radius 0: q = origin + local * x) or an arc of `radius` starting at
    /// `origin` along y, x pointing away from its centre
    /// (q = origin + radius * (x (cos(local/radius) - 1) + y sin(local/radius))).
    struct Segment {
        double begin = 0.0, length = 0.0, radius = 0.0;
        Eigen::VectorXd origin, x, y;
    };
    const Segment& segmentAt(double s, double& local) const;

    std::vector<Segment> m_segments;
    std::vector<SwitchingPoint> m_switchingPoints;
    double m_length = 0.0;
};

}  // namespace sinergia::trajectory
