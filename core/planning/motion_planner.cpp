#include "core/planning/motion_planner.h"

#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/memory.h"
#include "core/planning/ompl_setup.h"
#include "core/planning/planner_registry.h"
#include "core/scene/scene.h"

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include <chrono>
#include <cmath>
#include <sstream>

namespace sinergia::planning {

const char* planStatusName(PlanStatus status)
{
    switch (status) {
    case PlanStatus::Exact: return "exact";
    case PlanStatus::Approximate: return "approximate";
    case PlanStatus::Timeout: return "timeout";
    case PlanStatus::Cancelled: return "cancelled";
    case PlanStatus::InvalidStart: return "invalid_start";
    case PlanStatus::InvalidGoal: return "invalid_goal";
    }
    return "unknown";
}

JointSpace::JointSpace(const scene::Scene& scene) : m_lower(scene.lowerLimits()), m_upper(scene.upperLimits()) {}

namespace {
namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

/// Why a configuration cannot start or end a path, or empty when it can.
std::string whyInvalid(const collision::CollisionWorld& world, const PlanningSpace& space, const Eigen::VectorXd& z)
{
    const auto& scene = world.scene();
    if (z.size() != space.dimension())
        return "has " + std::to_string(z.size()) + " values, the space has " + std::to_string(space.dimension());
    for (int i = 0; i < space.dimension(); ++i)
        if (z[i] < space.lowerBounds()[i] - 1e-9 || z[i] > space.upperBounds()[i] + 1e-9)
            return "coordinate " + std::to_string(i) + " is outside the space bounds";
    Eigen::VectorXd q;
    space.lift(z, q);
    for (int i = 0; i < scene.dofCount(); ++i)
        if (q[i] < scene.lowerLimits()[i] - 1e-9 || q[i] > scene.upperLimits()[i] + 1e-9)
            return "joint " + scene.jointNames()[i] + " is outside its limits";
    collision::CollisionContext context(world);
    collision::CollisionReport report = context.check(q);
    if (report.inCollision) {
        std::string pairs;
        for (const auto& [a, b] : report.pairs) pairs += (pairs.empty() ? "" : ", ") + a + " - " + b;
        return "in collision: " + pairs;
    }
    return {};
}

std::string formatParam(double value, ParamType type)
{
    if (type != ParamType::Real) return std::to_string(static_cast<long long>(std::llround(value)));
    std::ostringstream text;
    text.precision(17);
    text << value;
    return text.str();
}

}  // namespace

PlanResult planMotion(const collision::CollisionWorld& world, const PlanningSpace& space,
                      const PlannerRegistry& registry, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                      const PlanRequest& request, const StopToken& stop, const PlanProgressCallback& progress)
{
    const PlannerInfo* info = registry.find(request.planner);
    const std::map<std::string, double> params = registry.resolveParams(request.planner, request.params);
    if (!(request.timeLimit > 0.0)) throw InputError("", 0, "time-limit", "must be positive");

    PlanResult result;
    result.motionResolution = world.scene().motionResolution();
    if (std::string why = whyInvalid(world, space, start); !why.empty()) {
        result.status = PlanStatus::InvalidStart;
        result.message = "start " + why;
        return result;
    }
    if (std::string why = whyInvalid(world, space, goal); !why.empty()) {
        result.status = PlanStatus::InvalidGoal;
        result.message = "goal " + why;
        return result;
    }

    // the OMPL problem; built under the seed lock so that every RNG inside is reproducible
    detail::RunCounters counters;
    const int dim = space.dimension();
    auto stateSpace = std::make_shared<ob::RealVectorStateSpace>(dim);
    ob::RealVectorBounds bounds(dim);
    for (int i = 0; i < dim; ++i) {
        bounds.setLow(i, space.lowerBounds()[i]);
        bounds.setHigh(i, space.upperBounds()[i]);
    }
    stateSpace->setBounds(bounds);
    std::uint32_t samplerCount = 0;
    const std::uint32_t seed = request.seed;
    stateSpace->setStateSamplerAllocator([seed, &samplerCount, &counters](const ob::StateSpace* s) {
        return std::make_shared<detail::CountingSampler>(s, seed * 7919u + 104729u * ++samplerCount, counters);
    });
    auto si = std::make_shared<ob::SpaceInformation>(stateSpace);
    auto checker = std::make_shared<detail::SceneValidityChecker>(si, world, space, counters);
    si->setStateValidityChecker(checker);
    si->setMotionValidator(std::make_shared<detail::JointMotionValidator>(si, *checker, result.motionResolution, counters));

    ob::ScopedState<> startState(stateSpace), goalState(stateSpace);
    detail::toState(start, startState.get());
    detail::toState(goal, goalState.get());
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(startState, goalState);

    std::shared_ptr<ob::Planner> planner;
    std::unique_ptr<og::PathSimplifier> simplifier;
    {
        std::lock_guard<std::mutex> lock(detail::omplSeedMutex());
        detail::seedOmpl(seed);
        si->setup();
        planner = info->factory(si);
        for (const auto& decl : info->params) {
            if (request.params.count(decl.name) == 0) continue;  // OMPL's own default
            if (!planner->params().setParam(decl.name, formatParam(params.at(decl.name), decl.type)))
                throw InputError("", 0, "param " + decl.name, "rejected by " + request.planner);
        }
        planner->setProblemDefinition(pdef);
        planner->setup();
        if (request.simplify) simplifier = std::make_unique<og::PathSimplifier>(si);
    }
    planner->params().getParams(result.usedParams);

    // plan
    if (progress) checker->setProgress(progress);
    const StopToken limited = stop.withTimeLimit(request.timeLimit);
    ob::PlannerTerminationCondition ptc([&limited] { return limited.stopRequested(); });
    resetPeakResidentMemory();
    const auto begin = Clock::now();
    const ob::PlannerStatus status = planner->solve(ptc);
    result.metrics.timeSeconds = std::chrono::duration<double>(Clock::now() - begin).count();
    checker->setProgress({});

    ob::PlannerData data(si);
    planner->getPlannerData(data);
    result.metrics.treeNodes = data.numVertices();
    result.metrics.iterations = counters.samples.load();
    result.metrics.collisionChecks = counters.states.load();
    result.metrics.motionChecks = counters.motions.load();
    result.metrics.validSegments =
        counters.motions.load() == 0 ? 100.0 : 100.0 * double(counters.validMotions.load()) / double(counters.motions.load());

    const bool cancelled = stop.reason() == StopReason::Cancelled;
    if (status == ob::PlannerStatus::EXACT_SOLUTION) result.status = PlanStatus::Exact;
    else if (cancelled) result.status = PlanStatus::Cancelled;
    else if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION) result.status = PlanStatus::Approximate;
    else if (status == ob::PlannerStatus::INVALID_START) result.status = PlanStatus::InvalidStart;
    else if (status == ob::PlannerStatus::INVALID_GOAL) result.status = PlanStatus::InvalidGoal;
    else result.status = PlanStatus::Timeout;

    if (result.status == PlanStatus::Exact || result.status == PlanStatus::Approximate) {
        auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
        result.metrics.lengthBeforeSimplifyRad = 0.0;
        if (simplifier && result.status == PlanStatus::Exact) {
            JointPath before;
            for (const ob::State* s : path->getStates()) {
                Eigen::VectorXd q;
                checker->lift(s, q);
                before.waypoints.push_back(q);
            }
            result.metrics.lengthBeforeSimplifyRad = before.lengthL1();
            const std::uint64_t checksBefore = counters.states.load();
            const auto simplifyBegin = Clock::now();
            const StopToken simplifyStop = stop.withTimeLimit(request.simplifyTimeLimit);
            ob::PlannerTerminationCondition simplifyPtc([&simplifyStop] { return simplifyStop.stopRequested(); });
            simplifier->simplify(*path, simplifyPtc);
            result.metrics.simplifySeconds = std::chrono::duration<double>(Clock::now() - simplifyBegin).count();
            result.metrics.simplifyChecks = counters.states.load() - checksBefore;
        }
        result.path.jointNames = world.scene().jointNames();
        for (const ob::State* s : path->getStates()) {
            Eigen::VectorXd q;
            checker->lift(s, q);
            result.path.waypoints.push_back(q);
        }
        result.metrics.lengthRad = result.path.lengthL1();
        if (result.metrics.lengthBeforeSimplifyRad == 0.0) result.metrics.lengthBeforeSimplifyRad = result.metrics.lengthRad;
    }
    result.metrics.peakMemoryMb = peakResidentMegabytes();
    return result;
}

}  // namespace sinergia::planning
