#include "core/trajectory/trajectory.h"

#include "core/common/error.h"
#include "core/common/input_limits.h"

#include <algorithm>
#include <cmath>

namespace sinergia::trajectory {
namespace {

/// A rest-to-rest trapezoid (or triangle) covering distance 1 in time T with peak speed v and
/// acceleration a (in units of the distance), sampled at t.
struct UnitProfile {
    double accelerationTime = 0.0, duration = 0.0, speed = 0.0, acceleration = 0.0;

    /// The fastest profile for a joint moving `distance` under (vmax, amax).
    static double minimumDuration(double distance, double vmax, double amax)
    {
        if (distance <= 0) return 0.0;
        if (distance <= vmax * vmax / amax) return 2.0 * std::sqrt(distance / amax);  // triangle
        return distance / vmax + vmax / amax;
    }

    /// The profile covering 1 in `duration` with acceleration fraction derived from the
    /// limiting joint's shape: accelerate for ta, cruise, decelerate for ta.
    static UnitProfile make(double duration, double accelerationTime)
    {
        UnitProfile p;
        p.duration = duration;
        p.accelerationTime = std::min(accelerationTime, 0.5 * duration);
        p.speed = 1.0 / (duration - p.accelerationTime);
        p.acceleration = p.speed / p.accelerationTime;
        return p;
    }

    void at(double t, double& s, double& ds, double& dds) const
    {
        const double ta = accelerationTime;
        if (t <= 0) {
            s = ds = dds = 0.0;
        } else if (t < ta) {
            s = 0.5 * acceleration * t * t;
            ds = acceleration * t;
            dds = acceleration;
        } else if (t <= duration - ta) {
            s = 0.5 * acceleration * ta * ta + speed * (t - ta);
            ds = speed;
            dds = 0.0;
        } else if (t < duration) {
            const double r = duration - t;
            s = 1.0 - 0.5 * acceleration * r * r;
            ds = acceleration * r;
            dds = -acceleration;
        } else {
            s = 1.0;
            ds = dds = 0.0;
        }
    }
};

void checkLimits(const JointLimits& limits, Eigen::Index n)
{
    if (limits.velocity.size() != n || limits.acceleration.size() != n || limits.lower.size() != n || limits.upper.size() != n)
        throw InputError("", 0, "limits", "one limit per joint is needed");
    if ((limits.velocity.array() <= 0).any() || (limits.acceleration.array() <= 0).any())
        throw InputError("", 0, "limits", "velocity and acceleration limits must be positive");
}

}  // namespace

planning::JointPath cleanPath(const planning::JointPath& path, const JointLimits& limits, double tolerance)
{
    planning::JointPath out;
    out.jointNames = path.jointNames;
    for (size_t i = 0; i < path.waypoints.size(); ++i) {
        const Eigen::VectorXd q = path.waypoints[i].cwiseMax(limits.lower).cwiseMin(limits.upper);
        const bool last = i + 1 == path.waypoints.size();
        if (!out.waypoints.empty() && (q - out.waypoints.back()).cwiseAbs().maxCoeff() <= tolerance) {
            if (last) out.waypoints.back() = q;  // keep the exact end
            continue;
        }
        out.waypoints.push_back(q);
    }
    return out;
}

Trajectory timeWithTrapezoids(const planning::JointPath& input, const JointLimits& limits, double period)
{
    if (input.waypoints.empty()) throw InputError("", 0, "waypoints", "the path has no waypoints");
    if (!(period > 0)) throw InputError("", 0, "--period", "must be positive");
    const Eigen::Index n = input.waypoints.front().size();
    checkLimits(limits, n);
    const planning::JointPath path = cleanPath(input, limits);

    // each segment's duration and shape from its slowest joint
    struct Segment {
        Eigen::VectorXd from, delta;
        UnitProfile profile;
        double begin = 0.0;
    };
    std::vector<Segment> segments;
    double clock = 0.0;
    for (size_t s = 0; s + 1 < path.waypoints.size(); ++s) {
        Segment seg;
        seg.from = path.waypoints[s];
        seg.delta = path.waypoints[s + 1] - path.waypoints[s];
        double duration = 0.0, accelerationTime = 0.0;
        for (Eigen::Index j = 0; j < n; ++j) {
            const double d = std::abs(seg.delta[j]);
            const double t = UnitProfile::minimumDuration(d, limits.velocity[j], limits.acceleration[j]);
            if (t > duration) {
                duration = t;
                const double vmax = limits.velocity[j], amax = limits.acceleration[j];
                accelerationTime = d <= vmax * vmax / amax ? 0.5 * t : vmax / amax;
            }
        }
        // a common profile: each joint scaled by its own distance; with the limiting joint's
        // shape, no joint exceeds its limits (the others move less in the same time)
        seg.profile = UnitProfile::make(duration, accelerationTime);
        // re-check every joint against the shared shape, stretching if one would exceed
        double stretch = 1.0;
        for (Eigen::Index j = 0; j < n; ++j) {
            const double d = std::abs(seg.delta[j]);
            if (d <= 0) continue;
            stretch = std::max({stretch, d * seg.profile.speed / limits.velocity[j],
                                std::sqrt(d * seg.profile.acceleration / limits.acceleration[j])});
        }
        if (stretch > 1.0) seg.profile = UnitProfile::make(duration * stretch, accelerationTime * stretch);
        seg.begin = clock;
        clock += seg.profile.duration;
        segments.push_back(seg);
    }

    Trajectory out;
    out.jointNames = path.jointNames;
    out.method = "synchronised trapezoidal profiles, rest at every waypoint";
    const Eigen::VectorXd& end = path.waypoints.back();
    size_t current = 0;  // the samples come in time order: each finds its segment from the last one's
    sampleEvery(out, clock, period, [&](double t, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& a) {
        for (; current < segments.size(); ++current) {
            const Segment& seg = segments[current];
            if (t > seg.begin + seg.profile.duration) continue;
            double s, ds, dds;
            seg.profile.at(t - seg.begin, s, ds, dds);
            q = seg.from + s * seg.delta;
            v = ds * seg.delta;
            a = dds * seg.delta;
            return;
        }
        q = end;
        v = Eigen::VectorXd::Zero(n);
        a = Eigen::VectorXd::Zero(n);
    });
    return out;
}

void sampleEvery(Trajectory& out, double total, double period, const TimedState& state)
{
    const double joints = double(std::max<size_t>(1, out.jointNames.size()));
    if (!((total / period + 2.0) * joints <= double(limits::kMaxTrajectoryValues)))
        throw InputError("", 0, "--period",
                         "the trajectory would have " + formatNumber(std::ceil(total / period) + 1) + " samples of " +
                             std::to_string(out.jointNames.size()) + " joints, more than the limit of " +
                             std::to_string(limits::kMaxTrajectoryValues) + " values (" + formatNumber(total) +
                             " s): give a longer --period, or larger --vel-scale/--acc-scale");
    auto sample = [&](double t) {
        Eigen::VectorXd q, v, a;
        state(t, q, v, a);
        out.times.push_back(t);
        out.positions.push_back(std::move(q));
        out.velocities.push_back(std::move(v));
        out.accelerations.push_back(std::move(a));
    };
    long long steps = total > 0 ? static_cast<long long>(std::ceil(total / period - 1e-9)) : 0;
    // no last step shorter than a trajectory's shortest period (1e-4 s): the last regular sample
    // gives way to the end, whose step is then up to a period longer
    if (steps > 1 && total - double(steps - 1) * period < limits::kMinTrajectoryPeriod) --steps;
    out.times.reserve(size_t(steps) + 1);
    out.positions.reserve(size_t(steps) + 1);
    out.velocities.reserve(size_t(steps) + 1);
    out.accelerations.reserve(size_t(steps) + 1);
    for (long long k = 0; k < steps; ++k) sample(double(k) * period);
    // a motion shorter than the shortest period still ends a period after it starts
    sample(total > 0 ? std::max({total, steps > 0 ? out.times.back() + 1e-9 : 0.0, limits::kMinTrajectoryPeriod}) : 0.0);
    // at rest at both ends
    out.velocities.front().setZero();
    out.accelerations.front().setZero();
    out.velocities.back().setZero();
    out.accelerations.back().setZero();
}

double velocityLimitRatio(const Trajectory& t, const JointLimits& limits)
{
    double worst = 0.0;
    for (const auto& v : t.velocities) worst = std::max(worst, (v.cwiseAbs().array() / limits.velocity.array()).maxCoeff());
    return worst;
}

double accelerationLimitRatio(const Trajectory& t, const JointLimits& limits)
{
    double worst = 0.0;
    for (const auto& a : t.accelerations) worst = std::max(worst, (a.cwiseAbs().array() / limits.acceleration.array()).maxCoeff());
    return worst;
}

}  // namespace sinergia::trajectory
