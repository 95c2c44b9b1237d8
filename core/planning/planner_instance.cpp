#include "core/planning/planner_instance.h"

#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/memory.h"
#include "core/planning/ompl_setup.h"
#include "core/planning/planner_registry.h"
#include "core/planning/synergy_field.h"
#include "core/planning/synergy_rrt_connect.h"
#include "core/scene/scene.h"

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/VFUpstreamCriterionOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <unordered_set>

namespace sinergia::planning {
namespace {
namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

std::string formatParam(double value, ParamType type)
{
    if (type != ParamType::Real) return std::to_string(static_cast<long long>(std::llround(value)));
    std::ostringstream text;
    text.precision(17);
    text << value;
    return text.str();
}

/// Planner data that only counts the vertices: the tree-node count is all a result needs, and
/// OMPL's graph (vertices in a map, edges with weights) costs more than planning itself once a
/// fast planner has grown 100 000 nodes, which would hold a run far past its time limit.
/// Planners add most vertices through addEdge (virtual); the few added directly are merged in
/// count().
class VertexCount : public ob::PlannerData {
public:
    using ob::PlannerData::PlannerData;
    bool addEdge(unsigned int, unsigned int, const ob::PlannerDataEdge&, ob::Cost) override { return true; }
    bool addEdge(const ob::PlannerDataVertex& v1, const ob::PlannerDataVertex& v2, const ob::PlannerDataEdge&,
                 ob::Cost) override
    {
        m_states.insert(v1.getState());
        m_states.insert(v2.getState());
        return true;
    }
    std::uint64_t count()
    {
        for (unsigned int i = 0; i < numVertices(); ++i) m_states.insert(getVertex(i).getState());
        return m_states.size();
    }

private:
    std::unordered_set<const ob::State*> m_states;
};

}  // namespace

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

struct PlannerInstance::Impl {
    const collision::CollisionWorld& world;
    const PlanningSpace& space;
    PlanRequest request;
    detail::RunCounters counters;
    std::uint32_t samplerCount = 0;
    std::shared_ptr<ob::RealVectorStateSpace> stateSpace;
    std::shared_ptr<ob::SpaceInformation> si;
    std::shared_ptr<detail::SceneValidityChecker> checker;
    std::shared_ptr<ob::ProblemDefinition> pdef;
    std::shared_ptr<ob::Planner> planner;
    std::shared_ptr<const SynergyField> field;  ///< FOS planners' vector field (PlannerInfo::field), else null
    std::unique_ptr<og::PathSimplifier> simplifier;
    std::map<std::string, std::string> usedParams;
    double seconds = 0.0;
    bool exact = false;
    std::function<bool()> abort;

    Impl(const collision::CollisionWorld& w, const PlanningSpace& s, const PlanRequest& r) : world(w), space(s), request(r) {}
};

PlannerInstance::PlannerInstance(const collision::CollisionWorld& world, const PlanningSpace& space,
                                 const ResolvedPlanner& planner, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                 const PlanRequest& request)
    : PlannerInstance(world, space, planner, start, std::vector<Eigen::VectorXd>{goal}, request)
{
}

PlannerInstance::PlannerInstance(const collision::CollisionWorld& world, const PlanningSpace& space,
                                 const ResolvedPlanner& planner, const Eigen::VectorXd& start,
                                 const std::vector<Eigen::VectorXd>& goals, const PlanRequest& request)
    : m_impl(std::make_unique<Impl>(world, space, request))
{
    const PlannerInfo* info = planner.info;
    const std::map<std::string, double>& params = planner.params;
    Impl& d = *m_impl;
    const int dim = space.dimension();
    PlannerContext context;
    context.params = &params;
    if (info->field != PlannerInfo::Field::None) {
        // the field of a velocity partition over the space's coordinates (SynergyField)
        if (!request.synergyField)
            throw InputError("", 0, "planner", request.planner + " follows the velocity synergies of a partition: give one (plan "
                             "--partition, the scene's velocity_partition, or a Kautham problem's SynergyTree)");
        d.field = std::make_shared<const SynergyField>(*request.synergyField, space, world.scene().jointNames());
        context.field = [field = d.field, dim](const ob::State* state) { return (*field)(detail::fromState(state, dim)); };
    }
    Eigen::VectorXd weights = detail::metricWeights(request.metric, space.lowerBounds(), space.upperBounds());
    d.stateSpace = space.steers() ? std::make_shared<detail::SteeredStateSpace>(space, std::move(weights))
                                  : std::make_shared<detail::WeightedStateSpace>(dim, std::move(weights));
    ob::RealVectorBounds bounds(dim);
    for (int i = 0; i < dim; ++i) {
        bounds.setLow(i, space.lowerBounds()[i]);
        bounds.setHigh(i, space.upperBounds()[i]);
    }
    d.stateSpace->setBounds(bounds);
    const std::uint32_t seed = request.seed;
    Impl* self = &d;
    d.stateSpace->setStateSamplerAllocator([seed, self](const ob::StateSpace* s) -> ob::StateSamplerPtr {
        const std::uint32_t own = seed * 7919u + 104729u * ++self->samplerCount;
        if (self->space.steers()) return std::make_shared<detail::SteeredSampler>(s, self->space, own, self->counters);
        return std::make_shared<detail::CountingSampler>(s, own, self->counters);
    });
    d.si = std::make_shared<ob::SpaceInformation>(d.stateSpace);
    d.checker = std::make_shared<detail::SceneValidityChecker>(d.si, world, space, d.counters);
    d.si->setStateValidityChecker(d.checker);
    d.si->setMotionValidator(std::make_shared<detail::JointMotionValidator>(d.si, *d.checker,
                                                                             world.scene().motionResolution(), d.counters,
                                                                             request.motionOrder));
    ob::ScopedState<> startState(d.stateSpace);
    detail::toState(start, startState.get());
    d.pdef = std::make_shared<ob::ProblemDefinition>(d.si);
    if (goals.size() == 1) {
        ob::ScopedState<> goalState(d.stateSpace);
        detail::toState(goals.front(), goalState.get());
        d.pdef->setStartAndGoalStates(startState, goalState);
    } else {
        d.pdef->addStartState(startState);
        auto region = std::make_shared<ob::GoalStates>(d.si);
        for (const auto& goal : goals) {
            ob::ScopedState<> goalState(d.stateSpace);
            detail::toState(goal, goalState.get());
            region->addState(goalState);
        }
        d.pdef->setGoal(region);
    }

    // built under the seed lock so that every RNG inside is reproducible
    std::unique_lock<std::mutex> lock(detail::omplSeedMutex());
    detail::seedOmpl(seed);
    d.si->setup();
    d.planner = info->factory(d.si, context);
    if (info->field == PlannerInfo::Field::Objective)
        d.pdef->setOptimizationObjective(std::make_shared<ob::VFUpstreamCriterionOptimizationObjective>(d.si, context.field));
    for (const auto& decl : info->params) {
        if (request.params.count(decl.name) == 0 || decl.atConstruction) continue;  // OMPL's own default, or the factory's
        if (!d.planner->params().setParam(decl.name, formatParam(params.at(decl.name), decl.type)))
            throw InputError("", 0, "param " + decl.name, "rejected by " + request.planner);
    }
    if (auto* guided = dynamic_cast<SynergyRRTConnect*>(d.planner.get())) guided->setGuidance(request.guidance);
    d.planner->setProblemDefinition(d.pdef);
    d.planner->setup();
    if (request.simplify) d.simplifier = std::make_unique<og::PathSimplifier>(d.si);
    d.planner->params().getParams(d.usedParams);
    for (const auto& decl : info->params)
        if (decl.atConstruction) d.usedParams[decl.name] = formatParam(params.at(decl.name), decl.type);
    // what set-up sampled and checked is not the run's
    d.counters.samples = 0;
    d.counters.states = 0;
    d.counters.motions = 0;
    d.counters.validMotions = 0;
    d.counters.refusedStates = 0;
    d.counters.regionMotions = 0;
    d.counters.regionValidMotions = 0;
    d.counters.regionStates = 0;
    lock.unlock();
    d.checker->prepareThread();  // not under the seed lock: it draws nothing
}

PlannerInstance::~PlannerInstance() = default;

void PlannerInstance::prepareThread() const { m_impl->checker->prepareThread(); }

void PlannerInstance::setProgress(PlanProgressCallback progress)
{
    m_impl->checker->setProgress(std::move(progress));
}

void PlannerInstance::setAbort(std::function<bool()> abort)
{
    m_impl->abort = std::move(abort);
}

PlanStatus PlannerInstance::run(const std::function<bool()>& stopWhen)
{
    Impl& d = *m_impl;
    if (d.exact) return PlanStatus::Exact;
    ob::PlannerTerminationCondition ptc(stopWhen);
    const auto begin = Clock::now();
    // long motion checks end early once the run must end
    d.counters.abort = d.abort;
    ob::PlannerStatus status;
    try {
        status = d.planner->solve(ptc);
    } catch (...) {
        d.counters.abort = nullptr;
        throw;
    }
    d.counters.abort = nullptr;
    d.seconds += std::chrono::duration<double>(Clock::now() - begin).count();
    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
        d.exact = true;
        return PlanStatus::Exact;
    }
    return status == ob::PlannerStatus::APPROXIMATE_SOLUTION ? PlanStatus::Approximate : PlanStatus::Timeout;
}

bool PlannerInstance::solved() const { return m_impl->exact; }

std::uint64_t PlannerInstance::iterations() const { return m_impl->counters.samples.load(); }

std::uint64_t PlannerInstance::collisionChecks() const { return m_impl->counters.states.load(); }

std::uint64_t PlannerInstance::motionChecks() const { return m_impl->counters.motions.load(std::memory_order_relaxed); }

PlanResult PlannerInstance::result(PlanStatus status, const StopToken& stop) const
{
    const Impl& d = *m_impl;
    PlanResult result;
    result.status = status;
    result.motionResolution = d.world.scene().motionResolution();
    result.usedParams = d.usedParams;
    VertexCount data(d.si);
    d.planner->getPlannerData(data);
    result.metrics.timeSeconds = d.seconds;
    result.metrics.treeNodes = data.count();
    result.metrics.iterations = d.counters.samples.load();
    result.metrics.collisionChecks = d.counters.states.load();
    result.metrics.motionChecks = d.counters.motions.load();
    result.metrics.regionChangeMotions = d.counters.regionMotions.load();
    result.metrics.regionChangeValidMotions = d.counters.regionValidMotions.load();
    result.metrics.regionChangeChecks = d.counters.regionStates.load();
    result.metrics.validSegments = d.counters.motions.load() == 0
                                       ? 100.0
                                       : 100.0 * double(d.counters.validMotions.load()) / double(d.counters.motions.load());
    result.metrics.refusedEnds = d.counters.refusedStates.load();
    const std::uint64_t attempted = d.counters.motions.load() + result.metrics.refusedEnds;
    result.metrics.validMotions = attempted == 0 ? 100.0 : 100.0 * double(d.counters.validMotions.load()) / double(attempted);
    if (status == PlanStatus::Exact || status == PlanStatus::Approximate) {
        // a copy: result() may be called again and must give the same answer
        og::PathGeometric solution(*d.pdef->getSolutionPath()->as<og::PathGeometric>());
        og::PathGeometric* path = &solution;
        auto lifted = [&](og::PathGeometric& p) {
            JointPath out;
            out.jointNames = d.world.scene().jointNames();
            for (const ob::State* s : p.getStates()) {
                Eigen::VectorXd q;
                d.checker->lift(s, q);
                out.waypoints.push_back(q);
            }
            return out;
        };
        result.metrics.lengthBeforeSimplifyRad = lifted(*path).lengthL1();
        if (d.simplifier && status == PlanStatus::Exact) {
            const std::uint64_t before = d.counters.states.load();
            const auto begin = Clock::now();
            const StopToken limit = stop.withTimeLimit(d.request.simplifyTimeLimit);
            ob::PlannerTerminationCondition ptc([&limit] { return limit.stopRequested(); });
            og::PathGeometric shortened(*path);
            m_impl->counters.abort = [&limit] { return limit.stopRequested(); };
            try {
                d.simplifier->simplify(shortened, ptc);
            } catch (...) {
                m_impl->counters.abort = nullptr;
                throw;
            }
            m_impl->counters.abort = nullptr;
            // OMPL shortens in the space's metric (JointMetric); keep the result only when it is not longer
            // in the seeds' (sum of joint changes)
            if (lifted(shortened).lengthL1() <= result.metrics.lengthBeforeSimplifyRad) solution = shortened;
            result.metrics.simplifySeconds = std::chrono::duration<double>(Clock::now() - begin).count();
            result.metrics.simplifyChecks = d.counters.states.load() - before;
        }
        result.path = lifted(*path);
        result.metrics.lengthRad = result.path.lengthL1();
    }
    result.metrics.peakMemoryMb = peakResidentMegabytes();
    return result;
}

}  // namespace sinergia::planning
