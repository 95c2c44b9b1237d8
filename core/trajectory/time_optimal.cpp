#include "core/trajectory/time_optimal.h"

#include "core/common/error.h"
#include "core/trajectory/blended_path.h"
#include "core/trajectory/phase_integration.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sinergia::trajectory {
namespace {

/// Interior waypoints turning by more than pi minus this [rad] are reversals: rest there.
constexpr double kReversalMargin = 0.1;
/// Blends tighter than this radius [rad] are not worth it: rest at the waypoint instead.
constexpr double kMinBlendRadius = 1e-4;

/// One rest-to-rest stretch of the path with its profile and the time of each step.
struct TimedPiece {
    BlendedPath path;
    std::vector<PhaseStep> steps;
    std::vector<double> times;  ///< [s] from the piece's start

    double duration() const { return times.back(); }

    /// s, ds/dt, d2s/dt2 at time t [s] from the piece's start (constant acceleration between steps).
    void at(double t, double& s, double& sd, double& sdd) const
    {
        auto it = std::upper_bound(times.begin(), times.end(), t);
        const size_t i = it == times.begin() ? 0 : std::min<size_t>(size_t(it - times.begin()) - 1, steps.size() - 2);
        const PhaseStep& a = steps[i];
        const PhaseStep& b = steps[i + 1];
        const double tau = std::clamp(t - times[i], 0.0, times[i + 1] - times[i]);
        sdd = (b.sd * b.sd - a.sd * a.sd) / (2.0 * (b.s - a.s));
        s = std::clamp(a.s + a.sd * tau + 0.5 * sdd * tau * tau, a.s, b.s);
        sd = std::max(0.0, a.sd + sdd * tau);
    }
};

TimedPiece timePiece(const std::vector<Eigen::VectorXd>& waypoints, const JointLimits& limits, const TimeOptimalOptions& options,
                     std::size_t& budget)
{
    TimedPiece piece{BlendedPath(waypoints, options.maxDeviation), {}, {}};
    const PhasePlane plane(piece.path, limits.velocity * options.velocityMargin, limits.acceleration * options.accelerationMargin);
    std::vector<PhaseStep> profile = integratePhasePlane(plane, options.integrationStep, budget);
    // time of each step from constant acceleration between steps
    for (const PhaseStep& step : profile) {
        if (piece.steps.empty()) {
            piece.steps.push_back(step);
            piece.times.push_back(0.0);
            continue;
        }
        const PhaseStep& last = piece.steps.back();
        const double ds = step.s - last.s, speed = step.sd + last.sd;
        if (!(ds > 0)) continue;
        if (!(speed > 0)) throw TimingFailure("the profile stops inside the path at s = " + std::to_string(last.s));
        piece.times.push_back(piece.times.back() + 2.0 * ds / speed);
        piece.steps.push_back(step);
    }
    if (piece.steps.size() < 2 || !std::isfinite(piece.times.back())) throw TimingFailure("the profile is degenerate");
    return piece;
}

void checkInput(const planning::JointPath& path, const JointLimits& limits, double period, double maxDeviation)
{
    if (path.waypoints.empty()) throw InputError("", 0, "waypoints", "the path has no waypoints");
    if (!(period > 0)) throw InputError("", 0, "--period", "must be positive");
    if (!(maxDeviation > 0)) throw InputError("", 0, "maxDeviation", "the blend deviation must be positive");
    const Eigen::Index n = path.waypoints.front().size();
    if (limits.velocity.size() != n || limits.acceleration.size() != n || limits.lower.size() != n || limits.upper.size() != n)
        throw InputError("", 0, "limits", "one limit per joint is needed");
    if ((limits.velocity.array() <= 0).any() || (limits.acceleration.array() <= 0).any())
        throw InputError("", 0, "limits", "velocity and acceleration limits must be positive");
}

/// Why a trajectory cannot be used (empty when it can): times not strictly increasing,
/// non-finite samples, or a limit exceeded by more than 1e-6 (relative).
std::string checkTrajectory(const Trajectory& t, const JointLimits& limits)
{
    for (size_t i = 1; i < t.times.size(); ++i)
        if (!(t.times[i] > t.times[i - 1])) return "times do not strictly increase";
    for (size_t i = 0; i < t.times.size(); ++i)
        if (!t.positions[i].allFinite() || !t.velocities[i].allFinite() || !t.accelerations[i].allFinite()) return "non-finite samples";
    const double velocity = velocityLimitRatio(t, limits), acceleration = accelerationLimitRatio(t, limits);
    if (velocity > 1.0 + 1e-6) return "velocity limit exceeded (ratio " + formatNumber(velocity) + ")";
    if (acceleration > 1.0 + 1e-6) return "acceleration limit exceeded (ratio " + formatNumber(acceleration) + ")";
    return "";
}

}  // namespace

Trajectory timeOptimal(const planning::JointPath& input, const JointLimits& limits, double period, double maxDeviation)
{
    TimeOptimalOptions options;
    options.maxDeviation = maxDeviation;
    return timeOptimal(input, limits, period, options);
}

Trajectory timeOptimal(const planning::JointPath& input, const JointLimits& limits, double period, const TimeOptimalOptions& options)
{
    checkInput(input, limits, period, options.maxDeviation);
    const planning::JointPath path = cleanPath(input, limits);
    const Eigen::Index n = path.waypoints.front().size();

    // split where the path reverses or a blend would be negligible: rest there
    std::vector<std::vector<Eigen::VectorXd>> stretches{{path.waypoints.front()}};
    for (size_t i = 1; i < path.waypoints.size(); ++i) {
        stretches.back().push_back(path.waypoints[i]);
        if (i + 1 == path.waypoints.size()) break;
        const Eigen::VectorXd &before = path.waypoints[i - 1], &middle = path.waypoints[i], &after = path.waypoints[i + 1];
        if (BlendedPath::turningAngle(before, middle, after) > M_PI - kReversalMargin ||
            BlendedPath::blendRadius(before, middle, after, options.maxDeviation) < kMinBlendRadius)
            stretches.push_back({middle});
    }
    std::vector<TimedPiece> pieces;
    std::size_t budget = options.maxIntegrationSteps;
    if (path.waypoints.size() > 1)
        for (const auto& stretch : stretches) pieces.push_back(timePiece(stretch, limits, options, budget));

    Trajectory out;
    out.jointNames = path.jointNames;
    out.method = "time-optimal (blend " + formatNumber(options.maxDeviation) + " rad" +
                 (stretches.size() > 1 ? ", rest at " + std::to_string(stretches.size() - 1) + " reversal(s)" : std::string()) + ")";
    double total = 0.0;
    for (const TimedPiece& piece : pieces) total += piece.duration();
    size_t current = 0;  // the samples come in time order: each finds its piece from the last one's
    double begin = 0.0;  // of the current piece
    sampleEvery(out, total, period, [&](double t, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& a) {
        for (; current < pieces.size(); ++current) {
            const TimedPiece& piece = pieces[current];
            if (t > begin + piece.duration()) {
                begin += piece.duration();
                continue;
            }
            double s, sd, sdd;
            piece.at(t - begin, s, sd, sdd);
            const Eigen::VectorXd tangent = piece.path.tangent(s);
            q = piece.path.position(s);
            v = tangent * sd;
            a = tangent * sdd + piece.path.curvature(s) * sd * sd;
            return;
        }
        q = path.waypoints.back();
        v = Eigen::VectorXd::Zero(n);
        a = Eigen::VectorXd::Zero(n);
    });
    // exactly on the waypoints
    out.positions.front() = path.waypoints.front();
    out.positions.back() = path.waypoints.back();
    return out;
}

Trajectory timeParameterise(const planning::JointPath& path, const JointLimits& limits, double period, double maxDeviation)
{
    TimeOptimalOptions options;
    options.maxDeviation = maxDeviation;
    return timeParameterise(path, limits, period, options);
}

Trajectory timeParameterise(const planning::JointPath& path, const JointLimits& limits, double period, const TimeOptimalOptions& options)
{
    // the default step first, then a four times finer one, then the trapezoids
    std::string reason;
    TimeOptimalOptions attempt = options;
    for (int round = 0; round < 2; ++round, attempt.integrationStep *= 0.25) {
        Trajectory optimal;
        try {
            optimal = timeOptimal(path, limits, period, attempt);
        } catch (const TimingFailure& e) {
            reason = e.what();
            continue;
        }
        reason = checkTrajectory(optimal, limits);
        if (reason.empty()) return optimal;
    }
    Trajectory fallback = timeWithTrapezoids(path, limits, period);
    fallback.method += " (fallback: " + reason + ")";
    return fallback;
}

}  // namespace sinergia::trajectory
