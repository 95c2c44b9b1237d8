#pragma once

// Internal to core/planning: OMPL glue shared by the planners of this module.

#include "core/collision/collision_context.h"
#include "core/planning/motion_planner.h"
#include "core/planning/planning_space.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>

namespace sinergia::planning::detail {

namespace ob = ompl::base;

/// Counters of one planning run, shared by its checker, validator and samplers.
struct RunCounters {
    std::atomic<std::uint64_t> states{0};
    std::atomic<std::uint64_t> motions{0};
    std::atomic<std::uint64_t> validMotions{0};
    std::atomic<std::uint64_t> samples{0};
    /// isValid() asked by the planner (not a motion check) and false: PlanMetrics::refusedEnds.
    std::atomic<std::uint64_t> refusedStates{0};
    /// Motions between two regions of the space (PlanningSpace::region): checked, found free,
    /// and the states they checked.
    std::atomic<std::uint64_t> regionMotions{0};
    std::atomic<std::uint64_t> regionValidMotions{0};
    std::atomic<std::uint64_t> regionStates{0};
    /// While a planner runs: true once the run must end (deadline or cancel). Motion checks
    /// ask it every few states, so that one long check cannot hold the run past its time limit;
    /// a motion whose check is cut short counts as not free.
    std::function<bool()> abort;
};

/// Joint limits plus collisions of the lifted configuration; one collision context per
/// thread that calls it.
class SceneValidityChecker : public ob::StateValidityChecker {
public:
    SceneValidityChecker(const ob::SpaceInformationPtr& si, const collision::CollisionWorld& world,
                         const PlanningSpace& space, RunCounters& counters);
    ~SceneValidityChecker() override;

    bool isValid(const ob::State* state) const override;
    /// Limits and collisions of a full configuration; counts one check.
    bool isValidConfiguration(const Eigen::VectorXd& q) const;

    /// Full configuration of a state.
    void lift(const ob::State* state, Eigen::VectorXd& q) const;
    const PlanningSpace& space() const { return m_space; }

    /// Called from isValid about every 100 ms with the run's live figures.
    void setProgress(PlanProgressCallback callback);
    /// Builds the calling thread's collision context for this world now, so that a run's
    /// clock does not time it (about 60 us on the mobile base: the body tree and FCL's
    /// broad phase), as OMPL's set-up is not timed either.
    void prepareThread() const { context(); }

private:
    collision::CollisionContext& context() const;

    const collision::CollisionWorld& m_world;
    const PlanningSpace& m_space;
    RunCounters& m_counters;
    PlanProgressCallback m_progress;
    std::chrono::steady_clock::time_point m_start;
    mutable std::chrono::steady_clock::time_point m_lastReport;
};

/// Checks a straight motion at the scene's joint-space resolution: a segment whose largest
/// joint change is d is checked at ceil(d / resolution) states, the end state included.
class JointMotionValidator : public ob::MotionValidator {
public:
    JointMotionValidator(const ob::SpaceInformationPtr& si, const SceneValidityChecker& checker,
                         double resolution, RunCounters& counters, MotionCheckOrder order = MotionCheckOrder::Halving);
    bool checkMotion(const ob::State* s1, const ob::State* s2) const override;
    bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& lastValid) const override;

private:
    long long stepsBetween(const Eigen::VectorXd& q1, const Eigen::VectorXd& q2) const;
    bool check(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>* lastValid) const;

    const SceneValidityChecker& m_checker;
    double m_resolution;
    RunCounters& m_counters;
    MotionCheckOrder m_order;
};

/// Uniform sampler with its own seed that counts what it draws (a planner's iterations).
class CountingSampler : public ob::RealVectorStateSampler {
public:
    CountingSampler(const ob::StateSpace* space, std::uint32_t seed, RunCounters& counters);
    void sampleUniform(ob::State* state) override;
    void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override;
    void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override;
    /// Off while a planner samples for its own set-up (VFRRT's mean field norm): those draws
    /// are no iterations of the search.
    void setCounting(bool on) { m_counting = on; }

protected:
    bool counting() const { return m_counting; }

private:
    RunCounters& m_counters;
    bool m_counting = true;
};

/// The planners' state space: OMPL's real vector space whose distance weighs each coordinate
/// (JointMetric::Ranges: by 1 / its range); no weights, OMPL's own Euclidean distance.
class WeightedStateSpace : public ob::RealVectorStateSpace {
public:
    WeightedStateSpace(int dimension, Eigen::VectorXd weights);
    double distance(const ob::State* a, const ob::State* b) const override;
    double getMaximumExtent() const override;
    /// The bounds' volume in the weighted metric (RRT*'s connection radius, informed sampling).
    double getMeasure() const override;
    /// Empty when unweighted.
    const Eigen::VectorXd& weights() const { return m_weights; }

private:
    Eigen::VectorXd m_weights;
};

/// The weights JointMetric gives a space of bounds [lower, upper]: empty for Radians.
Eigen::VectorXd metricWeights(JointMetric metric, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

/// A space that steers the planner (PlanningSpace::steers): every state a planner creates by
/// interpolation (an RRT's step towards a sample or the other tree) is projected by the space.
class SteeredStateSpace : public WeightedStateSpace {
public:
    SteeredStateSpace(const PlanningSpace& space, Eigen::VectorXd weights);
    void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override;

private:
    const PlanningSpace& m_space;
};

/// The sampler of a steering space: its samples are the space's (PlanningSpace::sample), drawn
/// with the sampler's own seeded generator and counted as CountingSampler counts.
class SteeredSampler : public CountingSampler {
public:
    SteeredSampler(const ob::StateSpace* stateSpace, const PlanningSpace& space, std::uint32_t seed, RunCounters& counters);
    void sampleUniform(ob::State* state) override;

private:
    const PlanningSpace& m_space;
    RunCounters& m_runCounters;
};

/// OMPL's process-wide seed generator is consulted whenever an RNG is built (planners,
/// simplifiers): hold this lock while seeding and building them so runs started from
/// several threads stay reproducible.
std::mutex& omplSeedMutex();
/// Re-seeds OMPL's generator; the caller holds omplSeedMutex().
void seedOmpl(std::uint32_t seed);

/// Copies z into a state / a state into z.
void toState(const Eigen::VectorXd& z, ob::State* state);
Eigen::VectorXd fromState(const ob::State* state, int dimension);

}  // namespace sinergia::planning::detail
