#pragma once

#include "core/trajectory/blended_path.h"

#include <Eigen/Core>

namespace sinergia::trajectory {

/// The phase plane (s, sd = ds/dt) of one blended path under per-joint velocity and
/// acceleration limits (Kunz & Stilman 2012): the bounds on the path acceleration
/// sdd = d2s/dt2 that keep every joint's acceleration q'(s) sdd + q''(s) sd^2, and the two
/// limit curves sd <= f(s), from the accelerations and from the velocities q'(s) sd.
/// Keeps a reference to the path, which must outlive it.
class PhasePlane {
public:
    /// @param velocity, acceleration per joint [rad/s, rad/s^2], positive
    PhasePlane(const BlendedPath& path, Eigen::VectorXd velocity, Eigen::VectorXd acceleration);

    const BlendedPath& path() const { return m_path; }

    /// The largest (`maximum`) or smallest path acceleration at (s, sd) [rad/s^2 of path].
    double pathAcceleration(double s, double sd, bool maximum) const;
    /// The phase-plane slope d(sd)/ds of that extreme acceleration.
    double phaseSlope(double s, double sd, bool maximum) const { return pathAcceleration(s, sd, maximum) / sd; }

    /// The largest sd at which some path acceleration keeps every joint's acceleration
    /// (infinite on straight segments), and its slope d/ds (numerical).
    double accelerationLimit(double s) const;
    double accelerationLimitSlope(double s) const;
    /// The largest sd at which every joint keeps its velocity, and its slope d/ds.
    double velocityLimit(double s) const;
    double velocityLimitSlope(double s) const;
    /// The lower of the two limit curves.
    double limit(double s) const;

private:
    const BlendedPath& m_path;
    Eigen::VectorXd m_velocity, m_acceleration;
};

}  // namespace sinergia::trajectory
