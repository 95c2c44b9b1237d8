// Time-optimal timing along blended paths, checked against the limits, the waypoint polyline
// and the trapezoidal timing.

#include "core/common/error.h"
#include "core/trajectory/blended_path.h"
#include "core/trajectory/time_optimal.h"
#include "tests/support/trajectory_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sinergia::trajectory {
namespace {

/// The tolerance on limit ratios that timeParameterise accepts (documented in time_optimal.h).
constexpr double kLimitTolerance = 1e-6;

JointLimits limits(int n) { return test::jointLimits(n); }

planning::JointPath path(const std::vector<std::vector<double>>& rows, const std::string& robot = "arm")
{
    return test::jointPath(rows, robot);
}

/// Euclidean distance from q to the waypoint polyline.
double distanceToPolyline(const Eigen::VectorXd& q, const planning::JointPath& p)
{
    double best = (q - p.waypoints.front()).norm();
    for (size_t i = 0; i + 1 < p.waypoints.size(); ++i) {
        const Eigen::VectorXd a = p.waypoints[i], d = p.waypoints[i + 1] - a;
        const double along = d.squaredNorm() > 0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
        best = std::min(best, (q - a - along * d).norm());
    }
    return best;
}

/// Every sample within limits, times strictly increasing, at rest at both ends, on the path's
/// ends, within maxDeviation of the polyline, velocities consistent with positions.
void expectWellTimed(const Trajectory& t, const planning::JointPath& p, const JointLimits& l, double period, double maxDeviation)
{
    ASSERT_GE(t.times.size(), 2u);
    EXPECT_DOUBLE_EQ(t.times.front(), 0.0);
    for (size_t i = 1; i < t.times.size(); ++i) {
        EXPECT_GT(t.times[i], t.times[i - 1]) << i;
        EXPECT_LE(t.times[i] - t.times[i - 1], period + 1e-12);
    }
    EXPECT_LE(velocityLimitRatio(t, l), 1.0 + kLimitTolerance);
    EXPECT_LE(accelerationLimitRatio(t, l), 1.0 + kLimitTolerance);
    EXPECT_TRUE(t.velocities.front().isZero() && t.velocities.back().isZero());
    EXPECT_TRUE(t.accelerations.front().isZero() && t.accelerations.back().isZero());
    EXPECT_LT((t.positions.front() - p.waypoints.front()).norm(), 1e-12);
    EXPECT_LT((t.positions.back() - p.waypoints.back()).norm(), 1e-12);
    double worst = 0.0;
    for (const auto& q : t.positions) worst = std::max(worst, distanceToPolyline(q, p));
    EXPECT_LE(worst, maxDeviation + 1e-9);
    for (size_t i = 1; i + 1 < t.times.size(); ++i) {
        const Eigen::VectorXd numeric = (t.positions[i + 1] - t.positions[i - 1]) / (t.times[i + 1] - t.times[i - 1]);
        EXPECT_LT((numeric - t.velocities[i]).cwiseAbs().maxCoeff(), 0.05) << i;
    }
}

// The blended path is continuous with a unit tangent that is its derivative, and keeps
// within the deviation of each waypoint it rounds.
TEST(BlendedPath, ContinuousTangentWithinDeviation)
{
    const planning::JointPath p = path({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.2, 1.3, 0.4}});
    const double delta = 0.1;
    const BlendedPath blended(p.waypoints, delta);
    EXPECT_LT((blended.position(0) - p.waypoints.front()).norm(), 1e-12);
    EXPECT_LT((blended.position(blended.length()) - p.waypoints.back()).norm(), 1e-12);
    EXPECT_LT(blended.length(), p.lengthL1());
    const double h = 1e-6;
    for (double s = h; s < blended.length() - h; s += 0.01) {
        EXPECT_NEAR(blended.tangent(s).norm(), 1.0, 1e-9);
        const Eigen::VectorXd numeric = (blended.position(s + h) - blended.position(s - h)) / (2 * h);
        EXPECT_LT((numeric - blended.tangent(s)).norm(), 1e-5) << s;
        // away from the arcs' ends the curvature is the tangent's derivative
        bool nearBoundary = false;
        for (const auto& sp : blended.switchingPoints()) nearBoundary |= sp.discontinuity && std::abs(sp.s - s) < 2 * h;
        if (nearBoundary) continue;
        const Eigen::VectorXd numericCurvature = (blended.tangent(s + h) - blended.tangent(s - h)) / (2 * h);
        EXPECT_LT((numericCurvature - blended.curvature(s)).norm(), 1e-3) << s;
    }
    // the corners are rounded: the path passes near, not through, the interior waypoints
    for (size_t i = 1; i + 1 < p.waypoints.size(); ++i) {
        double nearest = 1e9;
        for (double s = 0; s < blended.length(); s += 1e-4) nearest = std::min(nearest, (blended.position(s) - p.waypoints[i]).norm());
        EXPECT_GT(nearest, 1e-3);
        EXPECT_LE(nearest, delta + 1e-6);
    }
    int discontinuities = 0;
    for (const auto& sp : blended.switchingPoints()) discontinuities += sp.discontinuity ? 1 : 0;
    EXPECT_EQ(discontinuities, 4);  // both ends of both arcs
}

// A straight segment, a right angle, a return near the start, collinear waypoints,
// duplicates and a single waypoint all time well.
TEST(TimeOptimal, LimitsMonotonicTimesRestAtEndsOnThePath)
{
    const JointLimits l = limits(3);
    const std::vector<planning::JointPath> paths = {
        path({{0, 0, 0}, {1.5, -0.5, 0.2}}),
        path({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}),                  // a right angle
        path({{0, 0, 0}, {1, 1, 1}, {1e-3, 0, 0}}),               // back near the start (180 degrees): rest
        path({{0, 0, 0}, {1, 1, 1}, {0.05, 0.1, 0}}),             // 177.5 degrees: rest
        path({{0, 0, 0}, {1, 1, 1}, {0.25, 0.05, 0.4}}),          // 169.4 degrees: a tight blend
        path({{0, 0, 0}, {0.5, 0.25, 0}, {1, 0.5, 0}, {2, 1, 0}}),  // collinear
        path({{0, 0, 0}, {0, 0, 0}, {0.5, 0, 0}, {0.5, 0, 0}, {0.5, 1e-9, 0}, {0.5, 0.5, 0.5}}),  // duplicates
        path({{0, 0, 0}, {0.3, 0, 0}, {0.3, 0.3, 0}, {0, 0.3, 0}, {0, 0, 0.1}, {0.2, 0.1, 0.3}}),  // many short turns
    };
    for (const double delta : {0.05, 0.2}) {
        for (const auto& p : paths) {
            SCOPED_TRACE(::testing::Message() << p.waypoints.size() << " waypoints, blend " << delta);
            for (const double period : {0.008, 0.002}) {
                const Trajectory t = timeOptimal(p, l, period, delta);
                EXPECT_EQ(t.method.rfind("time-optimal", 0), 0u) << t.method;
                expectWellTimed(t, p, l, period, delta);
            }
        }
    }
    const Trajectory single = timeOptimal(path({{0.1, 0.2, 0.3}}), l, 0.008);
    ASSERT_EQ(single.times.size(), 1u);
    EXPECT_TRUE(single.velocities.front().isZero());
    EXPECT_EQ(timeOptimal(paths[2], l, 0.008).method, "time-optimal (blend 0.05 rad, rest at 1 reversal(s))");
    EXPECT_EQ(timeOptimal(paths[3], l, 0.008).method, "time-optimal (blend 0.05 rad, rest at 1 reversal(s))");
    EXPECT_EQ(timeOptimal(paths[4], l, 0.008).method, "time-optimal (blend 0.05 rad)");
}

// Two arms, twelve joints, a planner-like path with turns in every direction.
TEST(TimeOptimal, TwelveJointsTwoArms)
{
    const JointLimits l = limits(12);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> step(-0.6, 0.6);
    planning::JointPath p;
    for (int j = 0; j < 12; ++j) p.jointNames.push_back((j < 6 ? "left/j" : "right/j") + std::to_string(j % 6));
    Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
    p.waypoints.push_back(q);
    for (int k = 0; k < 8; ++k) {
        for (int j = 0; j < 12; ++j) q[j] = std::clamp(q[j] + step(rng), -2.5, 2.5);
        p.waypoints.push_back(q);
    }
    const Trajectory t = timeOptimal(p, l, 0.008);
    expectWellTimed(t, p, l, 0.008, 0.05);
    EXPECT_EQ(t.jointNames, p.jointNames);
    EXPECT_LT(t.duration(), 0.95 * timeWithTrapezoids(p, l, 0.008).duration());
    // a wider blend keeps more speed through the turns
    const Trajectory wide = timeOptimal(p, l, 0.008, 0.3);
    expectWellTimed(wide, p, l, 0.008, 0.3);
    EXPECT_LT(wide.duration(), 0.8 * timeWithTrapezoids(p, l, 0.008).duration());
}

// On one straight segment both timings are the same bang-coast-bang profile; the optimal one
// plans at 99.9% of the velocity and 99% of the acceleration limits, so it is at most 1/0.99 slower.
TEST(TimeOptimal, StraightSegmentAgreesWithTrapezoid)
{
    const JointLimits l = limits(3);
    for (const auto& p : {path({{0, 0, 0}, {1.5, -0.5, 0.2}}), path({{0, 0, 0}, {0.05, 0.02, 0}})}) {
        const double trapezoid = timeWithTrapezoids(p, l, 0.001).duration();
        const double optimal = timeOptimal(p, l, 0.001).duration();
        EXPECT_GE(optimal, trapezoid - 1e-3);
        EXPECT_LE(optimal, trapezoid / 0.99 + 2e-3);
    }
}

// Through several waypoints the optimal timing does not stop at each: markedly shorter.
TEST(TimeOptimal, MuchFasterThanTrapezoidsThroughWaypoints)
{
    const JointLimits l = limits(3);
    const planning::JointPath p = path({{0, 0, 0}, {1, 0.2, 0}, {1.8, 1, 0.3}, {2.2, 2, 0.2}, {2.0, 2.8, 1.0}});
    const Trajectory optimal = timeOptimal(p, l, 0.008);
    const Trajectory trapezoid = timeWithTrapezoids(p, l, 0.008);
    EXPECT_LT(optimal.duration(), 0.75 * trapezoid.duration()) << optimal.duration() << " vs " << trapezoid.duration();
    // and a wider blend is no slower
    EXPECT_LE(timeOptimal(p, l, 0.008, 0.2).duration(), optimal.duration() + 1e-3);
}

TEST(TimeOptimal, RefusesBadInput)
{
    const JointLimits l = limits(3);
    const planning::JointPath p = path({{0, 0, 0}, {1, 0, 0}});
    EXPECT_THROW(timeOptimal(planning::JointPath{}, l, 0.008), InputError);
    EXPECT_THROW(timeOptimal(p, l, 0.0), InputError);
    EXPECT_THROW(timeOptimal(p, l, 0.008, 0.0), InputError);
    JointLimits bad = l;
    bad.acceleration[2] = -1.0;
    EXPECT_THROW(timeOptimal(p, bad, 0.008), InputError);
    EXPECT_THROW(timeParameterise(p, bad, 0.008), InputError);
}

// timeParameterise uses the optimal timing when it holds, and says so.
TEST(TimeParameterise, PrefersTheOptimalTiming)
{
    const JointLimits l = limits(3);
    const planning::JointPath p = path({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
    const Trajectory t = timeParameterise(p, l, 0.008);
    EXPECT_EQ(t.method, "time-optimal (blend 0.05 rad)");
    expectWellTimed(t, p, l, 0.008, 0.05);
}

// Random paths in 2 to 12 joints with random limits and blends (some reversing, some
// collinear): timeParameterise keeps the optimal timing for all of them, within the limits,
// and never slower than the trapezoids beyond the 1% planning margin.
TEST(TimeParameterise, RandomPathsStayOptimalAndWithinLimits)
{
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> limit(0.3, 3.0), step(-1.0, 1.0), scale(0.01, 1.0);
    int optimal = 0;
    const int count = 120;
    for (int k = 0; k < count; ++k) {
        const int n = std::vector<int>{2, 3, 6, 12}[k % 4];
        JointLimits l = limits(n);
        for (int j = 0; j < n; ++j) {
            l.velocity[j] = limit(rng);
            l.acceleration[j] = limit(rng);
        }
        planning::JointPath p;
        for (int j = 0; j < n; ++j) p.jointNames.push_back("j" + std::to_string(j));
        Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
        p.waypoints.push_back(q);
        const double size = scale(rng);
        for (int w = 0; w < 2 + k % 7; ++w) {
            if (k % 11 == 0 && w == 1) q = p.waypoints.front() + Eigen::VectorXd::Constant(n, 1e-4);  // back to the start
            else for (int j = 0; j < n; ++j) q[j] = std::clamp(q[j] + size * step(rng), -3.0, 3.0);
            p.waypoints.push_back(q);
        }
        const double delta = std::vector<double>{0.01, 0.05, 0.2, 0.5}[(k / 4) % 4];
        SCOPED_TRACE(::testing::Message() << "path " << k << ", " << n << " joints, blend " << delta);
        const Trajectory t = timeParameterise(p, l, 0.008, delta);
        expectWellTimed(t, p, l, 0.008, delta);
        if (t.method.rfind("time-optimal", 0) == 0) ++optimal;
        else ADD_FAILURE() << t.method;
        EXPECT_LE(t.duration(), timeWithTrapezoids(p, l, 0.008).duration() / 0.99 + 0.01);
    }
    EXPECT_EQ(optimal, count);
}

// When the integration fails (here: its step budget is far too small), the trapezoids time
// the path and the method records the fallback and its reason.
TEST(TimeParameterise, FallsBackToTrapezoidsWhenTheIntegrationFails)
{
    const JointLimits l = limits(3);
    const planning::JointPath p = path({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
    TimeOptimalOptions options;
    options.maxIntegrationSteps = 10;
    EXPECT_THROW(timeOptimal(p, l, 0.008, options), TimingFailure);
    const Trajectory t = timeParameterise(p, l, 0.008, options);
    EXPECT_EQ(t.method.rfind("synchronised trapezoidal profiles", 0), 0u) << t.method;
    EXPECT_NE(t.method.find("(fallback: the phase-plane integration ran out of steps)"), std::string::npos) << t.method;
    EXPECT_DOUBLE_EQ(t.duration(), timeWithTrapezoids(p, l, 0.008).duration());
    // the trapezoids pass through the corner itself
    expectWellTimed(t, p, l, 0.008, 1e-12);
}

}  // namespace
}  // namespace sinergia::trajectory
