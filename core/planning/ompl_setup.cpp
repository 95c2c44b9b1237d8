#include "core/planning/ompl_setup.h"

#include "core/common/input_limits.h"
#include "core/planning/ompl_log.h"
#include "core/scene/scene.h"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

namespace sinergia::planning {
namespace {

class OmplOutput : public ompl::msg::OutputHandler {
public:
    void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override
    {
        if (text.find("Random number generation already started") != std::string::npos) return;
        LogLevel ours = level == ompl::msg::LOG_ERROR ? LogLevel::Error
                        : level == ompl::msg::LOG_WARN ? LogLevel::Warning
                        : level == ompl::msg::LOG_INFO ? LogLevel::Info
                                                       : LogLevel::Debug;
        if (ours < m_minimum) return;
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_sink) m_sink(ours, text);
        else std::cerr << "ompl: " << text << "\n";
    }
    void set(std::function<void(LogLevel, const std::string&)> sink, LogLevel minimum)
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_sink = std::move(sink);
        m_minimum = minimum;
    }

private:
    std::mutex m_mutex;
    std::function<void(LogLevel, const std::string&)> m_sink;
    LogLevel m_minimum = LogLevel::Warning;
};

OmplOutput& omplOutput()
{
    static OmplOutput* output = [] {
        auto* handler = new OmplOutput;  // lives as long as OMPL may log: the whole process
        ompl::msg::useOutputHandler(handler);
        ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
        return handler;
    }();
    return *output;
}

}  // namespace

void setOmplLogSink(std::function<void(LogLevel, const std::string&)> sink, LogLevel minimum)
{
    omplOutput().set(std::move(sink), minimum);
}

namespace detail {

std::mutex& omplSeedMutex()
{
    static std::mutex mutex;
    return mutex;
}

void seedOmpl(std::uint32_t seed)
{
    omplOutput();  // route OMPL's messages before it speaks
    ompl::RNG::setSeed(seed == 0 ? 1 : seed);
}

void toState(const Eigen::VectorXd& z, ob::State* state)
{
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (Eigen::Index i = 0; i < z.size(); ++i) values[i] = z[i];
}

Eigen::VectorXd fromState(const ob::State* state, int dimension)
{
    const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    return Eigen::Map<const Eigen::VectorXd>(values, dimension);
}

SceneValidityChecker::SceneValidityChecker(const ob::SpaceInformationPtr& si, const collision::CollisionWorld& world,
                                           const PlanningSpace& space, RunCounters& counters)
    : ob::StateValidityChecker(si), m_world(world), m_space(space), m_counters(counters),
      m_start(std::chrono::steady_clock::now()), m_lastReport(m_start)
{
}

SceneValidityChecker::~SceneValidityChecker() = default;

void SceneValidityChecker::setProgress(PlanProgressCallback callback)
{
    m_progress = std::move(callback);
    m_start = m_lastReport = std::chrono::steady_clock::now();
}

collision::CollisionContext& SceneValidityChecker::context() const
{
    // one context per thread and collision world, shared by the planners that thread runs
    thread_local std::uint64_t owner = 0;
    thread_local std::unique_ptr<collision::CollisionContext> context;
    if (owner != m_world.id()) {
        context = std::make_unique<collision::CollisionContext>(m_world);
        owner = m_world.id();
    }
    return *context;
}

void SceneValidityChecker::lift(const ob::State* state, Eigen::VectorXd& q) const
{
    m_space.lift(fromState(state, m_space.dimension()), q);
}

bool SceneValidityChecker::isValidConfiguration(const Eigen::VectorXd& q) const
{
    const std::uint64_t count = m_counters.states.fetch_add(1, std::memory_order_relaxed) + 1;
    if (m_progress && (count & 127) == 0) {
        auto now = std::chrono::steady_clock::now();
        if (now - m_lastReport >= std::chrono::milliseconds(100)) {
            m_lastReport = now;
            m_progress({std::chrono::duration<double>(now - m_start).count(),
                        m_counters.samples.load(std::memory_order_relaxed), count,
                        m_counters.validMotions.load(std::memory_order_relaxed)});
        }
    }
    if (!m_world.scene().withinLimits(q)) return false;
    return !context().inCollision(q);
}

bool SceneValidityChecker::isValid(const ob::State* state) const
{
    thread_local Eigen::VectorXd q;
    lift(state, q);
    // the motion validator checks its states through isValidConfiguration: here a planner asks
    if (isValidConfiguration(q)) return true;
    m_counters.refusedStates.fetch_add(1, std::memory_order_relaxed);
    return false;
}

JointMotionValidator::JointMotionValidator(const ob::SpaceInformationPtr& si, const SceneValidityChecker& checker,
                                           double resolution, RunCounters& counters, MotionCheckOrder order)
    : ob::MotionValidator(si), m_checker(checker), m_resolution(resolution), m_counters(counters), m_order(order)
{
}

long long JointMotionValidator::stepsBetween(const Eigen::VectorXd& q1, const Eigen::VectorXd& q2) const
{
    return motionSteps((q2 - q1).cwiseAbs().maxCoeff(), m_resolution);
}

bool JointMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const
{
    return check(s1, s2, nullptr);
}

bool JointMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                       std::pair<ob::State*, double>& lastValid) const
{
    return check(s1, s2, &lastValid);
}

bool JointMotionValidator::check(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>* lastValid) const
{
    Eigen::VectorXd q1, q2;
    m_checker.lift(s1, q1);
    m_checker.lift(s2, q2);
    const PlanningSpace& space = m_checker.space();
    // a space that steers makes a step it takes back a motion of no length (SteeredStateSpace):
    // no progress, not a segment, but an extension that failed (PlanMetrics::refusedEnds)
    if (space.steers() && q1 == q2) {
        m_counters.refusedStates.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    m_counters.motions.fetch_add(1, std::memory_order_relaxed);
    const long long steps = stepsBetween(q1, q2);
    // regions are those of a space that steers (PlanningSpace::region)
    const bool regionChange = space.steers() && space.region(fromState(s1, space.dimension())) != space.region(fromState(s2, space.dimension()));
    std::uint64_t checked = 0;
    auto countRegionChange = [&](bool valid) {
        if (!regionChange) return;
        m_counters.regionMotions.fetch_add(1, std::memory_order_relaxed);
        if (valid) m_counters.regionValidMotions.fetch_add(1, std::memory_order_relaxed);
        m_counters.regionStates.fetch_add(checked, std::memory_order_relaxed);
    };
    // the states in order before `i` are free (1 when the order is not along the motion)
    auto invalidAfter = [&](long long i) {
        if (lastValid) {
            if (lastValid->first) si_->getStateSpace()->interpolate(s1, s2, double(i - 1) / double(steps), lastValid->first);
            lastValid->second = double(i - 1) / double(steps);
        }
        ++invalid_;
        countRegionChange(false);
        return false;
    };
    // too long to check at the resolution: not free (never "free" unchecked)
    if (steps > limits::kMaxMotionSteps) return invalidAfter(1);
    // s1 is valid (it is in the tree). The abort is asked at the first state and every 16th:
    // planners also loop over many short motions without asking their termination condition
    // (RRTConnect's connect step).
    auto blocked = [&](long long i, long long n) {
        if ((n == 0 || (n & 15) == 15) && m_counters.abort && m_counters.abort()) return true;
        ++checked;
        return !m_checker.isValidConfiguration(q1 + (double(i) / double(steps)) * (q2 - q1));
    };
    if (lastValid || m_order == MotionCheckOrder::InOrder) {
        // the states after s1 in order (the last free state asked for, or that order chosen)
        for (long long i = 1; i <= steps; ++i)
            if (blocked(i, i - 1)) return invalidAfter(i);
    } else {
        // the end first, then coarse to fine without a queue: every 2^k-th state for k from the
        // largest down (each state once, at its odd multiple of 2^k; OMPL's DiscreteMotionValidator
        // checks interval midpoints in the same spirit, the same order when steps is a power of
        // two). The same states as in order, so the same answer, but a blocked motion is found sooner.
        if (blocked(steps, 0)) return invalidAfter(1);
        long long stride = 1;
        while (stride * 2 < steps) stride *= 2;
        long long n = 1;
        for (; stride >= 1; stride /= 2)
            for (long long i = stride; i < steps; i += 2 * stride)
                if (blocked(i, n++)) return invalidAfter(1);
    }
    ++valid_;
    m_counters.validMotions.fetch_add(1, std::memory_order_relaxed);
    countRegionChange(true);
    return true;
}

CountingSampler::CountingSampler(const ob::StateSpace* space, std::uint32_t seed, RunCounters& counters)
    : ob::RealVectorStateSampler(space), m_counters(counters)
{
    rng_.setLocalSeed(seed == 0 ? 1 : seed);
}

void CountingSampler::sampleUniform(ob::State* state)
{
    if (m_counting) m_counters.samples.fetch_add(1, std::memory_order_relaxed);
    ob::RealVectorStateSampler::sampleUniform(state);
}

void CountingSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance)
{
    if (m_counting) m_counters.samples.fetch_add(1, std::memory_order_relaxed);
    ob::RealVectorStateSampler::sampleUniformNear(state, near, distance);
}

void CountingSampler::sampleGaussian(ob::State* state, const ob::State* mean, double stdDev)
{
    if (m_counting) m_counters.samples.fetch_add(1, std::memory_order_relaxed);
    ob::RealVectorStateSampler::sampleGaussian(state, mean, stdDev);
}

WeightedStateSpace::WeightedStateSpace(int dimension, Eigen::VectorXd weights)
    : ob::RealVectorStateSpace(unsigned(dimension)), m_weights(std::move(weights))
{
    if (m_weights.size() != 0 && m_weights.size() != dimension)
        throw std::logic_error("WeightedStateSpace: " + std::to_string(m_weights.size()) + " weights for " + std::to_string(dimension) +
                               " coordinates");
}

double WeightedStateSpace::getMeasure() const
{
    double measure = ob::RealVectorStateSpace::getMeasure();
    for (Eigen::Index i = 0; i < m_weights.size(); ++i) measure *= m_weights[i];
    return measure;
}

double WeightedStateSpace::distance(const ob::State* a, const ob::State* b) const
{
    if (m_weights.size() == 0) return ob::RealVectorStateSpace::distance(a, b);
    const double* x = a->as<StateType>()->values;
    const double* y = b->as<StateType>()->values;
    double sum = 0.0;
    for (Eigen::Index i = 0; i < m_weights.size(); ++i) {
        const double d = m_weights[i] * (x[i] - y[i]);
        sum += d * d;
    }
    return std::sqrt(sum);
}

double WeightedStateSpace::getMaximumExtent() const
{
    if (m_weights.size() == 0) return ob::RealVectorStateSpace::getMaximumExtent();
    double sum = 0.0;
    for (Eigen::Index i = 0; i < m_weights.size(); ++i) {
        const double d = m_weights[i] * (bounds_.high[size_t(i)] - bounds_.low[size_t(i)]);
        sum += d * d;
    }
    return std::sqrt(sum);
}

Eigen::VectorXd metricWeights(JointMetric metric, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper)
{
    if (metric == JointMetric::Radians) return {};
    Eigen::VectorXd w(lower.size());
    for (Eigen::Index i = 0; i < w.size(); ++i) {
        const double range = upper[i] - lower[i];
        w[i] = range > 1e-12 ? 1.0 / range : 1.0;
    }
    return w;
}

SteeredStateSpace::SteeredStateSpace(const PlanningSpace& space, Eigen::VectorXd weights)
    : WeightedStateSpace(space.dimension(), std::move(weights)), m_space(space)
{
}

void SteeredStateSpace::interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const
{
    WeightedStateSpace::interpolate(from, to, t, state);
    // the ends themselves are kept: they are states of the trees (or samples) already
    if (t <= 0.0 || t >= 1.0) return;
    Eigen::VectorXd z = fromState(state, m_space.dimension());
    m_space.project(z);
    toState(z, state);
    // A step that the projection takes back (no nearer `to` by 1% of the step asked) stays at
    // `from`, and JointMotionValidator refuses that motion: RRTConnect's connect step extends
    // from the state nearest its target for as long as its motions are free, so a step that made
    // no progress would be taken again and again, each time a new tree state, until the run's
    // time limit.
    const double before = distance(from, to);
    if (distance(state, to) > before - 0.01 * t * before) copyState(state, from);
}

SteeredSampler::SteeredSampler(const ob::StateSpace* stateSpace, const PlanningSpace& space, std::uint32_t seed,
                               RunCounters& counters)
    : CountingSampler(stateSpace, seed, counters), m_space(space), m_runCounters(counters)
{
}

void SteeredSampler::sampleUniform(ob::State* state)
{
    if (counting()) m_runCounters.samples.fetch_add(1, std::memory_order_relaxed);
    Eigen::VectorXd z;
    m_space.sample([this](double low, double high) { return rng_.uniformReal(low, high); }, z);
    toState(z, state);
}

}  // namespace detail
}  // namespace sinergia::planning
