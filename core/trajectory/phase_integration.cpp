#include "core/trajectory/phase_integration.h"

#include "core/trajectory/time_optimal.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace sinergia::trajectory {
namespace {

/// Path-position resolution of the switching-point searches and bisections [rad].
constexpr double kEps = 1e-6;
/// Step of the search for velocity-limit switching points [rad of path].
constexpr double kVelocitySearchStep = 1e-3;
/// Relative slack when checking a step's acceleration against the bounds at its end.
constexpr double kAccelerationTolerance = 1e-9;

/// A switching point on a limit curve with the path accelerations to leave it backward
/// (`before`) and forward (`after`).
struct Switch {
    double s = 0.0, sd = 0.0, before = 0.0, after = 0.0;
};

/// Kunz & Stilman's integration, see integratePhasePlane; m_profile grows forward and is cut
/// back where a backward curve meets it.
class PhaseIntegrator {
public:
    PhaseIntegrator(const PhasePlane& plane, double step, std::size_t& budget) : m_plane(plane), m_dt(step), m_budget(budget) {}

    std::vector<PhaseStep> run()
    {
        const double length = m_plane.path().length();
        m_profile = {{0.0, 0.0}};
        double acceleration = m_plane.pathAcceleration(0.0, 0.0, true);
        while (!integrateForward(acceleration)) {
            Switch next;
            if (!nextSwitch(m_profile.back().s, next)) break;
            integrateBackward(next.s, next.sd, next.before);
            acceleration = next.after;
        }
        integrateBackward(length, 0.0, m_plane.pathAcceleration(length, 0.0, false));
        return m_profile;
    }

private:
    void spend()
    {
        if (m_budget == 0) throw TimingFailure("the phase-plane integration ran out of steps");
        --m_budget;
    }

    /// The nearest curvature jump strictly after (forward) or before s, or NaN.
    double discontinuityAfter(double s) const
    {
        for (const BlendedPath::SwitchingPoint* p = m_plane.path().nextSwitchingPoint(s); p; p = m_plane.path().nextSwitchingPoint(p->s))
            if (p->discontinuity) return p->s;
        return std::nan("");
    }
    double discontinuityBefore(double s) const
    {
        const auto& points = m_plane.path().switchingPoints();
        for (auto it = points.rbegin(); it != points.rend(); ++it)
            if (it->discontinuity && it->s < s) return it->s;
        return std::nan("");
    }

    /// The acceleration for a forward step from (s0, sd0), at most `acceleration`, that the
    /// joints also allow at the step's end: near a joint whose tangent component passes zero
    /// the bounds change steeply with the speed (a stiff equation), and an explicit step
    /// would overshoot them. Bisects for the largest such acceleration; unchanged when the
    /// explicit step already keeps them.
    double forwardStepAcceleration(double s0, double sd0, double acceleration, double jump) const
    {
        auto feasibleAtEnd = [&](double a) {
            const double sd1 = sd0 + m_dt * a;
            double s1 = s0 + m_dt * 0.5 * (sd0 + sd1);
            if (!std::isnan(jump)) s1 = std::min(s1, jump - kEps);
            if (sd1 < 0 || s1 <= s0 || s1 >= m_plane.path().length()) return true;
            return a <= m_plane.pathAcceleration(s1, sd1, true) + kAccelerationTolerance * std::abs(a);
        };
        if (feasibleAtEnd(acceleration)) return acceleration;
        double lo = std::min(acceleration, m_plane.pathAcceleration(s0, sd0, false)), hi = acceleration;
        if (!feasibleAtEnd(lo)) return lo;  // over the limit curve either way: the caller sees it
        for (int k = 0; k < 50; ++k) {
            const double mid = 0.5 * (lo + hi);
            (feasibleAtEnd(mid) ? lo : hi) = mid;
        }
        return lo;
    }

    /// The same for a backward step: the least deceleration, at least `acceleration`, that the
    /// joints also allow at the step's (earlier) end.
    double backwardStepAcceleration(double s, double sd, double acceleration, double jump) const
    {
        auto feasibleAtEnd = [&](double a) {
            const double sdPrev = sd - m_dt * a;
            double sPrev = s - m_dt * 0.5 * (sd + sdPrev);
            if (!std::isnan(jump)) sPrev = std::max(sPrev, jump + kEps);
            if (sdPrev < 0 || sPrev >= s || sPrev <= 0) return true;
            return a >= m_plane.pathAcceleration(sPrev, sdPrev, false) - kAccelerationTolerance * std::abs(a);
        };
        if (feasibleAtEnd(acceleration)) return acceleration;
        double lo = acceleration, hi = std::max(acceleration, m_plane.pathAcceleration(s, sd, true));
        if (!feasibleAtEnd(hi)) return hi;
        for (int k = 0; k < 50; ++k) {
            const double mid = 0.5 * (lo + hi);
            (feasibleAtEnd(mid) ? hi : lo) = mid;
        }
        return hi;
    }

    /// Whether the velocity limit curve can be followed at s (braking is strong enough).
    bool velocityLimitFollowable(double s) const
    {
        return m_plane.phaseSlope(s, m_plane.velocityLimit(s), false) <= m_plane.velocityLimitSlope(s);
    }

    /// Integrates forward from the profile's end; true when past the path's end, false when
    /// stopped at a limit curve that cannot be followed.
    bool integrateForward(double acceleration)
    {
        const double length = m_plane.path().length();
        double s = m_profile.back().s, sd = m_profile.back().sd;
        while (true) {
            spend();
            const double s0 = s, sd0 = sd, jump = discontinuityAfter(s);
            acceleration = forwardStepAcceleration(s0, sd0, acceleration, jump);
            sd += m_dt * acceleration;
            s += m_dt * 0.5 * (sd0 + sd);
            if (s <= s0) throw TimingFailure("the forward integration stalled at s = " + std::to_string(s0));
            // land on a curvature jump so that the next step uses the new segment's limits
            if (!std::isnan(jump) && s > jump) {
                sd = sd0 + (jump - s0) * (sd - sd0) / (s - s0);
                s = jump;
            }
            if (s > length) {
                m_profile.push_back({s, sd});
                return true;
            }
            if (sd < 0) throw TimingFailure("the forward integration reached zero speed at s = " + std::to_string(s));
            // follow the velocity limit where braking allows
            if (sd > m_plane.velocityLimit(s) && velocityLimitFollowable(s0)) sd = m_plane.velocityLimit(s);
            if (sd <= m_plane.limit(s)) {
                m_profile.push_back({s, sd});
                acceleration = m_plane.pathAcceleration(s, sd, true);
                continue;
            }
            // over a limit curve: bisect for where the step crossed it
            double lo = s0, loSd = sd0, hi = s, hiSd = sd;
            while (hi - lo > kEps) {
                const double mid = 0.5 * (lo + hi);
                double midSd = 0.5 * (loSd + hiSd);
                if (midSd > m_plane.velocityLimit(mid) && velocityLimitFollowable(lo)) midSd = m_plane.velocityLimit(mid);
                if (midSd > m_plane.limit(mid)) {
                    hi = mid;
                    hiSd = midSd;
                } else {
                    lo = mid;
                    loSd = midSd;
                }
            }
            if (lo > m_profile.back().s) m_profile.push_back({lo, loSd});
            if (m_plane.accelerationLimit(hi) < m_plane.velocityLimit(hi)) {
                if (!std::isnan(jump) && hi > jump) return false;
                if (m_plane.phaseSlope(lo, loSd, true) > m_plane.accelerationLimitSlope(lo)) return false;
            } else if (m_plane.phaseSlope(lo, loSd, false) > m_plane.velocityLimitSlope(lo)) {
                return false;
            }
            // only grazing the curve: carry on along it
            s = hi;
            sd = std::min(hiSd, m_plane.limit(hi));
            m_profile.push_back({s, sd});
            acceleration = m_plane.pathAcceleration(s, sd, true);
        }
    }

    /// The next switching point on the acceleration limit curve after s: a curvature jump the
    /// profile can pass on the curve, or a kink at the bottom of a valley of the curve.
    bool nextAccelerationSwitch(double from, Switch& out) const
    {
        const double length = m_plane.path().length();
        for (const BlendedPath::SwitchingPoint* p = m_plane.path().nextSwitchingPoint(from); p; p = m_plane.path().nextSwitchingPoint(p->s)) {
            const double s = p->s;
            if (s > length - kEps) return false;
            if (p->discontinuity) {
                const double before = m_plane.accelerationLimit(s - kEps), after = m_plane.accelerationLimit(s + kEps);
                const double sd = std::min(before, after);
                const bool enterable = before > after || m_plane.phaseSlope(s - kEps, sd, false) > m_plane.accelerationLimitSlope(s - 2 * kEps);
                const bool leavable = before < after || m_plane.phaseSlope(s + kEps, sd, true) < m_plane.accelerationLimitSlope(s + 2 * kEps);
                if (enterable && leavable) {
                    out = {s, sd, m_plane.pathAcceleration(s - kEps, sd, false), m_plane.pathAcceleration(s + kEps, sd, true)};
                    return true;
                }
            } else if (m_plane.accelerationLimitSlope(s - kEps) < 0 && m_plane.accelerationLimitSlope(s + kEps) > 0) {
                // a kink at the bottom of a valley of the curve
                out = {s, m_plane.accelerationLimit(s), 0.0, 0.0};
                return true;
            }
        }
        return false;
    }

    /// The next point after s where the velocity limit curve becomes followable again.
    bool nextVelocitySwitch(double from, Switch& out)
    {
        const double length = m_plane.path().length();
        double s = from;
        bool blocked = false;
        while (s < length) {
            spend();
            const bool followable = velocityLimitFollowable(s);
            if (!followable) blocked = true;
            else if (blocked) break;
            s += kVelocitySearchStep;
        }
        if (s >= length) return false;
        double lo = s - kVelocitySearchStep, hi = s;
        while (hi - lo > kEps) {
            const double mid = 0.5 * (lo + hi);
            (velocityLimitFollowable(mid) ? hi : lo) = mid;
        }
        out = {hi, m_plane.velocityLimit(hi), m_plane.pathAcceleration(lo, m_plane.velocityLimit(lo), false),
               m_plane.pathAcceleration(hi, m_plane.velocityLimit(hi), true)};
        return true;
    }

    /// The earlier of the next acceleration and velocity switching points, skipping those
    /// above the other limit curve; false when there is none before the end.
    bool nextSwitch(double from, Switch& out)
    {
        Switch acceleration{from, 0.0, 0.0, 0.0};
        bool accelerationFound;
        do {
            accelerationFound = nextAccelerationSwitch(acceleration.s, acceleration);
        } while (accelerationFound && acceleration.sd > m_plane.velocityLimit(acceleration.s));
        Switch velocity{from, 0.0, 0.0, 0.0};
        bool velocityFound;
        do {
            const double previous = velocity.s;
            velocityFound = nextVelocitySwitch(previous, velocity);
            if (velocityFound && velocity.s <= previous) velocity.s = previous + kVelocitySearchStep;
        } while (velocityFound && (!accelerationFound || velocity.s <= acceleration.s) &&
                 (velocity.sd > m_plane.accelerationLimit(velocity.s - kEps) || velocity.sd > m_plane.accelerationLimit(velocity.s + kEps)));
        if (!accelerationFound && !velocityFound) return false;
        out = accelerationFound && (!velocityFound || acceleration.s <= velocity.s) ? acceleration : velocity;
        return true;
    }

    /// The profile's speed at s (linear between steps), s within the profile.
    double profileAt(double s) const
    {
        auto it = std::upper_bound(m_profile.begin(), m_profile.end(), s, [](double v, const PhaseStep& p) { return v < p.s; });
        if (it == m_profile.begin()) return m_profile.front().sd;
        if (it == m_profile.end()) return m_profile.back().sd;
        const PhaseStep& a = *std::prev(it);
        const PhaseStep& b = *it;
        return a.sd + (b.sd - a.sd) * (s - a.s) / (b.s - a.s);
    }

    /// Integrates backward from (s, sd) at maximum deceleration until the profile is met,
    /// then replaces the profile beyond the meeting point with this curve.
    void integrateBackward(double s, double sd, double acceleration)
    {
        std::vector<PhaseStep> curve{{s, sd}};  // decreasing s
        while (true) {
            spend();
            const double jump = discontinuityBefore(s);
            acceleration = backwardStepAcceleration(s, sd, acceleration, jump);
            double sdPrev = sd - m_dt * acceleration;
            double sPrev = s - m_dt * 0.5 * (sd + sdPrev);
            if (!(sPrev < s)) throw TimingFailure("the backward integration stalled at s = " + std::to_string(s));
            bool landed = false;
            if (!std::isnan(jump) && sPrev < jump) {
                sdPrev = sd + (jump - s) * (sdPrev - sd) / (sPrev - s);
                sPrev = jump;
                landed = true;
            }
            if (sdPrev < 0) throw TimingFailure("the backward integration reached zero speed at s = " + std::to_string(sPrev));
            const double end = m_profile.back().s;
            if (sPrev <= end) {
                auto chord = [&](double x) { return sdPrev + (sd - sdPrev) * (x - sPrev) / (s - sPrev); };
                double lo = std::max(sPrev, 0.0), hi = std::min(s, end);
                if (chord(lo) >= profileAt(lo)) {
                    if (chord(hi) >= profileAt(hi)) {
                        // above the profile's end: only a rounding gap is acceptable
                        if (chord(hi) - profileAt(hi) > 1e-6 * std::max(1.0, chord(hi)))
                            throw TimingFailure("the backward integration from s = " + std::to_string(curve.front().s) +
                                                " did not meet the forward profile");
                        lo = hi;
                    }
                    while (hi - lo > 1e-12) {
                        const double mid = 0.5 * (lo + hi);
                        (chord(mid) >= profileAt(mid) ? lo : hi) = mid;
                    }
                    splice(lo, profileAt(lo), curve);
                    return;
                }
            }
            curve.push_back({sPrev, sdPrev});
            s = sPrev;
            sd = sdPrev;
            // on a curvature jump, the next step runs on the segment before it
            acceleration = m_plane.pathAcceleration(landed ? s - kEps : s, sd, false);
        }
    }

    void splice(double s, double sd, const std::vector<PhaseStep>& curve)
    {
        while (!m_profile.empty() && m_profile.back().s > s) m_profile.pop_back();
        if (m_profile.empty() || m_profile.back().s < s) m_profile.push_back({s, sd});
        for (auto it = curve.rbegin(); it != curve.rend(); ++it)
            if (it->s > m_profile.back().s) m_profile.push_back(*it);
    }

    const PhasePlane& m_plane;
    double m_dt;
    std::size_t& m_budget;
    std::vector<PhaseStep> m_profile;
};

}  // namespace

std::vector<PhaseStep> integratePhasePlane(const PhasePlane& plane, double timeStep, std::size_t& budget)
{
    return PhaseIntegrator(plane, timeStep, budget).run();
}

}  // namespace sinergia::trajectory
