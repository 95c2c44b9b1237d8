#include "core/planning/synergy_rrt_connect.h"

#include "core/planning/ompl_setup.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <limits>

namespace sinergia::planning {
namespace ob = ompl::base;
namespace og = ompl::geometric;

struct SynergyRRTConnect::Tree {
    std::vector<Eigen::VectorXd> nodes;
    std::vector<int> parents;
    const synergy::SubspaceBox* box = nullptr;  ///< the tree's synergies, or nullptr

    /// The node nearest x in the metric of `weights` (per coordinate).
    int nearest(const Eigen::VectorXd& x, const Eigen::VectorXd& weights) const
    {
        int best = 0;
        double bestDistance = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < nodes.size(); ++i)
            if (const double d = (nodes[i] - x).cwiseProduct(weights).squaredNorm(); d < bestDistance) bestDistance = d, best = int(i);
        return best;
    }
    int add(const Eigen::VectorXd& q, int parent)
    {
        nodes.push_back(q);
        parents.push_back(parent);
        return int(nodes.size()) - 1;
    }
};

SynergyRRTConnect::SynergyRRTConnect(const ob::SpaceInformationPtr& si) : ob::Planner(si, "SynergyRRTConnect")
{
    specs_.recognizedGoal = ob::GOAL_STATE;
    specs_.directed = false;
    declareParam<double>("range", this, &SynergyRRTConnect::setRange, &SynergyRRTConnect::range, "0.:0.01:10.");
    declareParam<double>("steer", this, &SynergyRRTConnect::setSteer, &SynergyRRTConnect::steer, "0.:0.05:1.");
    declareParam<int>("alternations", this, &SynergyRRTConnect::setAlternations, &SynergyRRTConnect::alternations, "1:1:10000");
    declareParam<bool>("synergy_sampling", this, &SynergyRRTConnect::setSynergySampling, &SynergyRRTConnect::synergySampling, "0,1");
    declareParam<bool>("nearest_goal_tree", this, &SynergyRRTConnect::setNearestGoalTree, &SynergyRRTConnect::nearestGoalTree, "0,1");
    declareParam<bool>("alone_when_trapped", this, &SynergyRRTConnect::setAloneWhenTrapped, &SynergyRRTConnect::aloneWhenTrapped, "0,1");
}

SynergyRRTConnect::~SynergyRRTConnect() = default;

void SynergyRRTConnect::setGuidance(std::shared_ptr<const SynergyGuidance> guidance) { m_guidance = std::move(guidance); }

void SynergyRRTConnect::setup()
{
    ob::Planner::setup();
    const auto* space = si_->getStateSpace()->as<ob::RealVectorStateSpace>();
    const auto& bounds = space->getBounds();
    const int n = int(space->getDimension());
    m_lower.resize(n);
    m_upper.resize(n);
    for (int i = 0; i < n; ++i) m_lower[i] = bounds.low[size_t(i)], m_upper[i] = bounds.high[size_t(i)];
    // the space's metric (JointMetric): distances, nearest nodes and the range in it
    const auto* weighted = dynamic_cast<const detail::WeightedStateSpace*>(space);
    m_weights = weighted && weighted->weights().size() == n ? weighted->weights() : Eigen::VectorXd::Ones(n);
    if (!(m_range > 0.0)) m_range = 0.2;
}

void SynergyRRTConnect::clear()
{
    ob::Planner::clear();
    m_trees.clear();
    m_sampler.reset();
    m_iteration = m_nextGoal = 0;
}

void SynergyRRTConnect::pull(const Tree& tree, Eigen::VectorXd& q) const
{
    if (!tree.box || !m_guidance || m_steer <= 0.0) return;
    const auto& coords = m_guidance->handCoordinates;
    Eigen::VectorXd h(Eigen::Index(coords.size()));
    for (size_t j = 0; j < coords.size(); ++j) h[Eigen::Index(j)] = q[coords[j]];
    const Eigen::VectorXd projected = tree.box->project(h).point;
    for (size_t j = 0; j < coords.size(); ++j) q[coords[j]] += m_steer * (projected[Eigen::Index(j)] - h[Eigen::Index(j)]);
}

void SynergyRRTConnect::sample(const Tree& tree, Eigen::VectorXd& x)
{
    sampleUniform(x);
    placeHand(tree, x);
}

void SynergyRRTConnect::sampleUniform(Eigen::VectorXd& x)
{
    // the space's sampler draws (and counts) a uniform state
    ob::State* state = si_->allocState();
    m_sampler->sampleUniform(state);
    x = detail::fromState(state, si_->getStateDimension());
    si_->freeState(state);
}

void SynergyRRTConnect::placeHand(const Tree& tree, Eigen::VectorXd& x)
{
    if (!m_synergySampling || !tree.box || !m_guidance) return;
    Eigen::VectorXd z(tree.box->dimension());
    for (Eigen::Index k = 0; k < z.size(); ++k) z[k] = m_rng.uniformReal(-1.0, 1.0) * tree.box->lambda();
    const Eigen::VectorXd h = tree.box->lift(z);
    const auto& coords = m_guidance->handCoordinates;
    for (size_t j = 0; j < coords.size(); ++j) x[coords[j]] = h[Eigen::Index(j)];
}

double SynergyRRTConnect::distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
{
    return (a - b).cwiseProduct(m_weights).norm();
}

bool SynergyRRTConnect::motionFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
{
    ob::State* sa = si_->allocState();
    ob::State* sb = si_->allocState();
    detail::toState(a, sa);
    detail::toState(b, sb);
    // the motion check tests the end first (MotionCheckOrder::Halving; InOrder: last): no
    // separate end test, which would check every free end twice and keep the blocked ones out
    // of the motions
    const bool free = si_->checkMotion(sa, sb);
    si_->freeState(sa);
    si_->freeState(sb);
    return free;
}

int SynergyRRTConnect::extend(Tree& tree, const Eigen::VectorXd& x, bool connecting)
{
    const int near = tree.nearest(x, m_weights);
    const Eigen::VectorXd& from = tree.nodes[size_t(near)];
    const double d = distance(x, from);
    if (d < 1e-12) return -1;
    const Eigen::VectorXd step = d <= m_range ? x : Eigen::VectorXd(from + (m_range / d) * (x - from));
    Eigen::VectorXd q = step;
    pull(tree, q);
    // towards the other tree the pull may bend the step but not undo it: where it would take
    // back more than half of the step's progress (the target lies away from this tree's B_q,
    // e.g. beyond a box that does not overlap the other tree's), the step goes unpulled, so
    // that two trees with different synergies still meet
    if (connecting && distance(q, x) > d - 0.5 * std::min(d, m_range)) q = step;
    q = q.cwiseMax(m_lower).cwiseMin(m_upper);
    if ((q - from).squaredNorm() < 1e-16) return -1;
    if (!motionFree(from, q)) return -1;
    return tree.add(q, near);
}

bool SynergyRRTConnect::connect(Tree& a, Tree& b, int newInA, const ob::PlannerTerminationCondition& ptc, int& joinA, int& joinB)
{
    // b and a extend towards each other's newest node in turn, each along its own synergies;
    // with `alone_when_trapped`, a tree that is trapped stops and the other goes on alone
    // towards its newest node (as RRT-Connect's greedy connect), until it is trapped too
    Tree* trees[2] = {&a, &b};
    int newest[2] = {newInA, -1};
    bool trapped[2] = {false, false};
    int m = 1;
    for (int k = 0; k < m_alternations && !ptc; ++k) {
        const int o = 1 - m;
        const int target = newest[o] >= 0 ? newest[o] : trees[o]->nearest(trees[m]->nodes[size_t(newest[m])], m_weights);
        const Eigen::VectorXd goal = trees[o]->nodes[size_t(target)];
        const int added = extend(*trees[m], goal, true);
        if (added < 0) {
            if (!m_aloneWhenTrapped || trapped[o]) return false;
            trapped[m] = true;
            newest[o] = target;
            m = o;
            continue;
        }
        const Eigen::VectorXd& y = trees[m]->nodes[size_t(added)];
        if (distance(y, goal) <= m_range + 1e-12 && ((y - goal).squaredNorm() < 1e-18 || motionFree(y, goal))) {
            joinA = m == 0 ? added : target;
            joinB = m == 0 ? target : added;
            return true;
        }
        newest[m] = added;
        newest[o] = target;
        if (!trapped[o]) m = o;
    }
    return false;
}

void SynergyRRTConnect::storeSolution(const Tree& start, int nodeS, const Tree& goal, int nodeG)
{
    auto path = std::make_shared<og::PathGeometric>(si_);
    std::vector<int> branch;
    for (int i = nodeS; i >= 0; i = start.parents[size_t(i)]) branch.push_back(i);
    std::reverse(branch.begin(), branch.end());
    ob::State* s = si_->allocState();
    auto append = [&](const Eigen::VectorXd& q) {
        detail::toState(q, s);
        path->append(s);
    };
    for (int i : branch) append(start.nodes[size_t(i)]);
    for (int i = nodeG; i >= 0; i = goal.parents[size_t(i)])
        if ((goal.nodes[size_t(i)] - start.nodes[size_t(nodeS)]).squaredNorm() > 1e-18 || i != nodeG) append(goal.nodes[size_t(i)]);
    si_->freeState(s);
    pdef_->addSolutionPath(path, false, 0.0, getName());
}

ob::PlannerStatus SynergyRRTConnect::solve(const ob::PlannerTerminationCondition& ptc)
{
    checkValidity();
    const int n = int(si_->getStateDimension());
    if (m_trees.empty()) {
        const ob::State* startState = pdef_->getStartState(0);
        if (!startState) return ob::PlannerStatus::INVALID_START;
        auto start = std::make_unique<Tree>();
        start->add(detail::fromState(startState, n), -1);
        start->box = m_guidance ? m_guidance->start.get() : nullptr;
        m_trees.push_back(std::move(start));
        std::vector<Eigen::VectorXd> goals;
        if (const auto* many = dynamic_cast<const ob::GoalStates*>(pdef_->getGoal().get()))
            for (std::size_t k = 0; k < many->getStateCount(); ++k) goals.push_back(detail::fromState(many->getState(k), n));
        else if (const auto* one = dynamic_cast<const ob::GoalState*>(pdef_->getGoal().get()))
            goals.push_back(detail::fromState(one->getState(), n));
        if (goals.empty()) return ob::PlannerStatus::INVALID_GOAL;
        for (size_t k = 0; k < goals.size(); ++k) {
            auto tree = std::make_unique<Tree>();
            tree->add(goals[k], -1);
            if (m_guidance && k < m_guidance->goals.size()) tree->box = m_guidance->goals[k].get();
            m_trees.push_back(std::move(tree));
        }
        m_sampler = si_->allocStateSampler();
    }
    Tree& start = *m_trees[0];
    const size_t goalCount = m_trees.size() - 1;
    Eigen::VectorXd x;
    while (!ptc) {
        ++m_iteration;
        const bool fromStart = m_iteration % 2 == 1;
        Tree* chosen = &start;
        if (fromStart) sample(start, x);
        else if (!m_nearestGoalTree) {
            chosen = m_trees[1 + (m_nextGoal++ % goalCount)].get();
            sample(*chosen, x);
        } else {
            sampleUniform(x);
            double best = std::numeric_limits<double>::infinity();
            for (size_t k = 1; k < m_trees.size(); ++k) {
                const Tree& t = *m_trees[k];
                if (const double d = distance(t.nodes[size_t(t.nearest(x, m_weights))], x); d < best) best = d, chosen = m_trees[k].get();
            }
            placeHand(*chosen, x);
        }
        Tree& active = *chosen;
        const int added = extend(active, x, false);
        if (added < 0) continue;
        Tree* target = &start;
        if (fromStart) {
            // the goal tree whose nearest node is closest to the new node
            double best = std::numeric_limits<double>::infinity();
            for (size_t k = 1; k < m_trees.size(); ++k) {
                const Tree& t = *m_trees[k];
                if (const double d = distance(t.nodes[size_t(t.nearest(active.nodes[size_t(added)], m_weights))], active.nodes[size_t(added)]); d < best)
                    best = d, target = m_trees[k].get();
            }
        }
        int joinActive = -1, joinTarget = -1;
        if (!connect(active, *target, added, ptc, joinActive, joinTarget)) continue;
        if (fromStart) storeSolution(start, joinActive, *target, joinTarget);
        else storeSolution(start, joinTarget, active, joinActive);
        return ob::PlannerStatus::EXACT_SOLUTION;
    }
    return ob::PlannerStatus::TIMEOUT;
}

void SynergyRRTConnect::getPlannerData(ob::PlannerData& data) const
{
    ob::Planner::getPlannerData(data);
    ob::State* s = si_->allocState();
    for (size_t t = 0; t < m_trees.size(); ++t) {
        const Tree& tree = *m_trees[t];
        for (size_t i = 0; i < tree.nodes.size(); ++i) {
            detail::toState(tree.nodes[i], s);
            // vertices are copied; tagged by tree so that equal states of two trees stay apart
            const ob::PlannerDataVertex vertex(s, int(t));
            if (tree.parents[i] < 0) {
                if (t == 0) data.addStartVertex(vertex);
                else data.addGoalVertex(vertex);
            } else {
                ob::State* p = si_->allocState();
                detail::toState(tree.nodes[size_t(tree.parents[i])], p);
                data.addEdge(ob::PlannerDataVertex(p, int(t)), vertex);
                si_->freeState(p);
            }
        }
    }
    si_->freeState(s);
}

}  // namespace sinergia::planning
