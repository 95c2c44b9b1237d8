#pragma once

#include "core/planning/joint_path.h"

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace sinergia::trajectory {

/// Per-joint limits for timing a path [rad/s, rad/s^2], already scaled.
struct JointLimits {
    Eigen::VectorXd lower, upper;       ///< positions [rad]
    Eigen::VectorXd velocity;           ///< > 0
    Eigen::VectorXd acceleration;       ///< > 0
};

/// A timed trajectory sampled at a fixed period, from rest to rest.
struct Trajectory {
    std::vector<std::string> jointNames;
    std::vector<double> times;                  ///< [s], strictly increasing, from 0
    std::vector<Eigen::VectorXd> positions;     ///< [rad]
    std::vector<Eigen::VectorXd> velocities;    ///< [rad/s]
    std::vector<Eigen::VectorXd> accelerations; ///< [rad/s^2]
    std::string method;                         ///< how it was timed
    double duration() const { return times.empty() ? 0.0 : times.back(); }
};

/// Removes waypoints closer than `tolerance` [rad, largest joint change] to the previous kept
/// one (the last waypoint is always kept) and clamps every value into the limits.
planning::JointPath cleanPath(const planning::JointPath& path, const JointLimits& limits, double tolerance = 1e-6);

/// Times a path with synchronised trapezoidal profiles: every segment goes from rest to rest,
/// all joints sharing one profile whose duration is the slowest joint's under its velocity and
/// acceleration limits; sampled every `period` [s] (the last sample lands on the end).
/// Robust for any path: duplicates, sharp turns and returns to the start. Times strictly
/// increase; the trajectory starts and ends at rest and keeps every limit.
/// @throws InputError for an empty path, a non-positive period or a non-positive limit.
Trajectory timeWithTrapezoids(const planning::JointPath& path, const JointLimits& limits, double period);

/// The state of a timed path at t [s]: its positions, velocities and accelerations.
using TimedState = std::function<void(double t, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& a)>;

/// Samples `state` over [0, total] every `period` [s] into `out`'s times, positions, velocities
/// and accelerations (the last sample lands on the end), at rest at both ends.
/// @throws InputError (`--period`) when that would be more than limits::kMaxTrajectorySamples samples.
void sampleEvery(Trajectory& out, double total, double period, const TimedState& state);

/// The largest |velocity| / limit and |acceleration| / limit over all samples (<= 1 + 1e-9 when limits hold).
double velocityLimitRatio(const Trajectory& trajectory, const JointLimits& limits);
double accelerationLimitRatio(const Trajectory& trajectory, const JointLimits& limits);

}  // namespace sinergia::trajectory
