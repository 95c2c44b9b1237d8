#pragma once

#include "core/planning/joint_path.h"
#include "core/trajectory/trajectory.h"

#include <cstddef>
#include <stdexcept>
#include <string>

namespace sinergia::trajectory {

/// The time-optimal parameterisation could not be computed (the phase-plane integration
/// failed or ran out of its step budget). Not bad input: timeParameterise falls back.
class TimingFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// How timeOptimal blends and integrates.
struct TimeOptimalOptions {
    /// Largest distance of the blended path from a waypoint [rad, Euclidean in joint space].
    double maxDeviation = 0.05;
    /// Time step of the phase-plane integration [s] (independent of the sampling period).
    double integrationStep = 1e-3;
    /// The limits the integration plans with, as fractions of the given ones: room for the
    /// discretisation, so that sampled velocities and accelerations stay within the limits
    /// (sampled velocities come within 1e-4 of the planned limit, accelerations within 1%).
    double velocityMargin = 0.999;
    double accelerationMargin = 0.99;
    /// Guard on forward plus backward integration steps; exceeding it is a TimingFailure.
    std::size_t maxIntegrationSteps = 5'000'000;
};

/// Times a path as fast as the joints' velocity and acceleration limits allow while following
/// it (Kunz & Stilman, "Time-Optimal Trajectory Generation for Path Following with Bounded
/// Acceleration and Velocity", RSS 2012): the cleaned waypoints are joined by circular blends
/// (see BlendedPath), the phase plane (s, ds/dt) is integrated forward at maximum acceleration
/// and backward at maximum deceleration from switching points and from the end, and the
/// result is sampled every `period` [s] (the last sample lands on the end): positions,
/// velocities q'(s) ds/dt and accelerations q'(s) d2s/dt2 + q''(s) (ds/dt)^2.
/// Starts and ends at rest. Where the path reverses (turning angle above about 174 degrees) or
/// a blend would be tinier than 1e-4 rad, it comes to rest at the waypoint instead of blending.
/// Velocities and accelerations keep the limits (planned at 99.9% and 99% of them).
/// @throws InputError for an empty path, a non-positive period, a non-positive limit or a
///         non-positive maxDeviation.
/// @throws TimingFailure when the integration fails.
Trajectory timeOptimal(const planning::JointPath& path, const JointLimits& limits, double period, double maxDeviation = 0.05);
Trajectory timeOptimal(const planning::JointPath& path, const JointLimits& limits, double period, const TimeOptimalOptions& options);

/// timeOptimal, checked: when it fails, or its samples exceed a limit by more than 1e-6
/// (relative), or its times do not strictly increase, it is tried once more with a four times
/// finer integration step, and if that fails too the path is timed by timeWithTrapezoids. `method` says which was used and, on a fallback, why:
/// "time-optimal (blend 0.05 rad)" or "synchronised trapezoidal profiles, rest at every
/// waypoint (fallback: <reason>)".
/// @throws InputError as timeOptimal.
Trajectory timeParameterise(const planning::JointPath& path, const JointLimits& limits, double period, double maxDeviation = 0.05);
Trajectory timeParameterise(const planning::JointPath& path, const JointLimits& limits, double period,
                            const TimeOptimalOptions& options);

}  // namespace sinergia::trajectory
