#include "core/planning/vector_field_rrt.h"

#include "core/planning/ompl_setup.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>

#include <limits>

namespace sinergia::planning {
namespace ob = ompl::base;
namespace og = ompl::geometric;

VectorFieldRRT::VectorFieldRRT(const ob::SpaceInformationPtr& si, VectorField field, double exploration,
                               double initialLambda, unsigned int updateFrequency, bool originalExtend)
    : og::VFRRT(si, std::move(field), exploration, initialLambda, updateFrequency), m_originalExtend(originalExtend)
{
    setRange(0.0);  // chosen at setup from the space's extent, unless the caller sets one
}

ob::PlannerStatus VectorFieldRRT::solve(const ob::PlannerTerminationCondition& ptc)
{
    // OMPL's own solve under a condition already met takes the start states into the tree and
    // works out the field's mean norm, which the direction draws below are scaled by; its
    // samples are set-up, not iterations
    if (!sampler_) sampler_ = si_->allocStateSampler();
    ob::PlannerStatus setUp;
    {
        struct Uncounted {  // for the set-up only, whichever way it ends
            detail::CountingSampler* sampler;
            explicit Uncounted(detail::CountingSampler* s) : sampler(s)
            {
                if (sampler) sampler->setCounting(false);
            }
            ~Uncounted()
            {
                if (sampler) sampler->setCounting(true);
            }
        } uncounted(dynamic_cast<detail::CountingSampler*>(sampler_.get()));
        setUp = og::VFRRT::solve(ob::plannerAlwaysTerminatingCondition());
    }
    if (setUp == ob::PlannerStatus::INVALID_START || nn_->size() == 0) return ob::PlannerStatus::INVALID_START;

    // OMPL's loop, with Kautham's step to a goal sample within reach
    ob::Goal* goal = pdef_->getGoal().get();
    auto* sampleable = dynamic_cast<ob::GoalSampleableRegion*>(goal);
    Motion* solution = nullptr;
    Motion* approximate = nullptr;
    double approximateDistance = std::numeric_limits<double>::infinity();
    Motion sample(si_);  // its state is freed below (RRT's motions do not own their states)
    struct FreeSample {
        const ob::SpaceInformationPtr& si;
        ob::State* state;
        ~FreeSample() { si->freeState(state); }
    } freeSample{si_, sample.state};
    while (!ptc) {
        const bool towardGoal = sampleable && rng_.uniform01() < goalBias_ && sampleable->canSample();
        if (towardGoal)
            sampleable->sampleGoal(sample.state);
        else
            sampler_->sampleUniform(sample.state);
        Motion* near = nn_->nearest(&sample);
        // drawn for every sample, as in both: the draw advances the gain's update count
        const Eigen::VectorXd direction = getNewDirection(near->state, sample.state);
        Motion* motion = nullptr;
        if (!m_originalExtend && towardGoal && si_->distance(near->state, sample.state) < maxDistance_) {
            if (si_->checkMotion(near->state, sample.state)) {
                motion = new Motion(si_);
                si_->copyState(motion->state, sample.state);
                motion->parent = near;
                updateExplorationEfficiency(motion);
                nn_->add(motion);
            }
        } else {
            motion = extendTree(near, sample.state, direction);
        }
        if (!motion) continue;
        double distance = 0.0;
        if (goal->isSatisfied(motion->state, &distance)) {
            approximateDistance = distance;
            solution = motion;
            break;
        }
        if (distance < approximateDistance) {
            approximateDistance = distance;
            approximate = motion;
        }
    }
    const bool exact = solution != nullptr;
    if (!exact) solution = approximate;
    if (!solution) return ob::PlannerStatus::TIMEOUT;
    lastGoalMotion_ = solution;
    std::vector<Motion*> chain;
    for (Motion* m = solution; m; m = m->parent) chain.push_back(m);
    auto path = std::make_shared<og::PathGeometric>(si_);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) path->append((*it)->state);
    pdef_->addSolutionPath(path, !exact, approximateDistance, getName());
    return {true, !exact};
}

}  // namespace sinergia::planning
