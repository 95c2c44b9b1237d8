#pragma once

#include "core/trajectory/phase_plane.h"

#include <cstddef>
#include <vector>

namespace sinergia::trajectory {

/// A point of a phase-plane profile: path position s [rad] and speed sd [rad/s].
struct PhaseStep {
    double s = 0.0, sd = 0.0;
};

/// The time-optimal profile sd(s) from rest at 0 to rest at the path's end (Kunz & Stilman
/// 2012): integrated forward at the largest path acceleration until a limit curve, backward
/// at the largest deceleration from the next switching point (a curvature jump, a kink or a
/// point where the velocity limit becomes followable again) until the forward profile is met,
/// on from that switching point, and finally backward from the end. Explicit steps of
/// `timeStep` [s], each checked against the acceleration bounds at both of its ends.
/// Returns steps with strictly increasing s, the last at (length, 0); between two steps the
/// path acceleration is constant. `budget` counts down the steps spent.
/// @throws TimingFailure when the integration stalls, reaches zero speed inside the path,
///         misses the forward profile, or runs out of budget.
std::vector<PhaseStep> integratePhasePlane(const PhasePlane& plane, double timeStep, std::size_t& budget);

}  // namespace sinergia::trajectory
