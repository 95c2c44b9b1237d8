#pragma once

#include "core/planning/synergy_guidance.h"

#include <ompl/base/Planner.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace sinergia::planning {

/// RRT-Connect with the three modifications of seed 000 [C: SEED_SPECS S4.7 fills each one]:
/// - extensions steered towards the synergy subspace: after the step of at most `range` towards
///   the sample, the hand is pulled a share `steer` of the way to its projection on the tree's
///   B_q (h' += steer (Pi_S(h') - h')); samples draw the hand inside the tree's B_q and the rest
///   uniformly (the "reduced dimension");
/// - one tree per goal state (multi-goal): odd iterations grow the start tree and try the goal
///   tree nearest the new node, even ones grow the goal tree whose nearest node is closest to a
///   uniform sample (`nearest_goal_tree`; off: the goal trees in turn, SEED_SPECS S4.7) and try
///   the start tree;
/// - a less greedy connection: the two trees alternately extend towards each other's newest
///   node, each along its own synergies, at most `alternations` times, until they are within
///   `range` and the straight segment between them is free. A tree whose step is trapped stops
///   and the other goes on alone towards its newest node until it is trapped too
///   (`alone_when_trapped`; off: the connection fails, SEED_SPECS S4.7). Around a grasp nearly
///   every step of a goal tree collides, and a connection that waits for it to move fails. In a
///   connection the pull never takes back more than half of a step's progress towards the other
///   tree (else the step goes unpulled): trees whose boxes do not overlap would otherwise settle
///   apart and never meet.
/// Without guidance (or with steer 0 and synergy_sampling 0) it is a multi-goal RRT-Connect with
/// the alternating connection. The path joins the two trees' branches and is not shortened.
/// Motions are checked by the space information's motion validator; samples are drawn from its
/// state sampler (counted as iterations) and the hand part replaced by the tree's box sample.
/// Deterministic for a seed (its generator is built under the caller's seeding of OMPL); honours
/// the termination condition between any two extensions.
class SynergyRRTConnect : public ompl::base::Planner {
public:
    explicit SynergyRRTConnect(const ompl::base::SpaceInformationPtr& si);
    ~SynergyRRTConnect() override;

    /// The synergies of the start tree and of each goal (nullptr: none).
    void setGuidance(std::shared_ptr<const SynergyGuidance> guidance);

    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void setup() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    double range() const { return m_range; }
    void setRange(double range) { m_range = range; }
    double steer() const { return m_steer; }
    void setSteer(double steer) { m_steer = steer; }
    int alternations() const { return m_alternations; }
    void setAlternations(int n) { m_alternations = n; }
    bool synergySampling() const { return m_synergySampling; }
    void setSynergySampling(bool on) { m_synergySampling = on; }
    /// On (the default): the goal tree whose nearest node is closest to the (uniform) sample
    /// extends. Off (SEED_SPECS S4.7): the goal trees extend in turn.
    bool nearestGoalTree() const { return m_nearestGoalTree; }
    void setNearestGoalTree(bool on) { m_nearestGoalTree = on; }
    /// On (the default): in a connection, a trapped tree stops and the other goes on alone.
    /// Off (SEED_SPECS S4.7): a trapped step ends the connection.
    bool aloneWhenTrapped() const { return m_aloneWhenTrapped; }
    void setAloneWhenTrapped(bool on) { m_aloneWhenTrapped = on; }

private:
    struct Tree;
    /// The node added by one guided extension of `tree` towards x, or -1 when trapped;
    /// `connecting`: x is the other tree's node (the pull keeps at least half the progress).
    int extend(Tree& tree, const Eigen::VectorXd& x, bool connecting);
    void sample(const Tree& tree, Eigen::VectorXd& x);
    /// A uniform state; sample() is this plus placeHand().
    void sampleUniform(Eigen::VectorXd& x);
    /// The hand of x drawn in the tree's B_q (synergy_sampling).
    void placeHand(const Tree& tree, Eigen::VectorXd& x);
    void pull(const Tree& tree, Eigen::VectorXd& q) const;
    bool motionFree(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
    /// In the space's metric (m_weights).
    double distance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;
    bool connect(Tree& a, Tree& b, int newInA, const ompl::base::PlannerTerminationCondition& ptc, int& joinA, int& joinB);
    void storeSolution(const Tree& a, int nodeA, const Tree& b, int nodeB);

    std::shared_ptr<const SynergyGuidance> m_guidance;
    std::vector<std::unique_ptr<Tree>> m_trees;  ///< [0] the start tree, then one per goal
    ompl::base::StateSamplerPtr m_sampler;
    ompl::RNG m_rng;
    Eigen::VectorXd m_lower, m_upper;
    Eigen::VectorXd m_weights;  ///< per coordinate: ones in radians, 1 / range in JointMetric::Ranges
    double m_range = 0.2;
    double m_steer = 0.5;
    int m_alternations = 100;
    bool m_synergySampling = true;
    bool m_nearestGoalTree = true;
    bool m_aloneWhenTrapped = true;
    std::size_t m_iteration = 0;
    std::size_t m_nextGoal = 0;
};

}  // namespace sinergia::planning
