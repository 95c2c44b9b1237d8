#pragma once

#include <Eigen/Core>
#include <functional>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::planning {

/// The space a planner searches: coordinates z within box bounds, lifted to a full scene
/// configuration q for checking. The lift is affine, so a straight segment in z maps to a
/// straight segment in q and motions are checked at the same joint-space resolution in
/// every space (fair comparisons between full-space and subspace planning).
class PlanningSpace {
public:
    virtual ~PlanningSpace() = default;
    virtual int dimension() const = 0;
    virtual const Eigen::VectorXd& lowerBounds() const = 0;
    virtual const Eigen::VectorXd& upperBounds() const = 0;
    /// q = lift(z); q has the scene's dofCount().
    virtual void lift(const Eigen::VectorXd& z, Eigen::VectorXd& q) const = 0;
    /// Short description for results ("joint space", "synergy subspace").
    virtual const char* kind() const = 0;
    /// True for a subspace of the joint space (B_q): its paths need connecting segments to
    /// configurations outside it, and its dimension is a number of PMDs.
    virtual bool isSubspace() const = 0;

    /// A uniform number in [low, high), from the planner's own seeded generator.
    using UniformSource = std::function<double(double low, double high)>;
    /// True when the space steers a planner (seed 000, "Including base movements"; SEED_SPECS
    /// S5.6): it draws the planner's random samples (sample()) and moves every state the planner
    /// creates by stepping from one state towards another (project()). False (the default): the
    /// planner samples uniformly within the bounds and keeps its states as they are.
    virtual bool steers() const { return false; }
    /// A random sample z (size dimension()) drawn with `uniform`; only called when steers().
    virtual void sample(const UniformSource& uniform, Eigen::VectorXd& z) const
    {
        z.resize(dimension());
        for (int i = 0; i < dimension(); ++i) z[i] = uniform(lowerBounds()[i], upperBounds()[i]);
    }
    /// Moves z onto the states the space admits (in place); only called when steers().
    virtual void project(Eigen::VectorXd& z) const { (void)z; }
    /// The region of z whose subspace steers the planner (SectorSpace: the sector its base is
    /// in); the same for every z in a space of one region (the default). Asked only when
    /// steers(): motions whose ends are in different regions are counted apart
    /// (PlanMetrics::regionChangeMotions).
    virtual int region(const Eigen::VectorXd& z) const
    {
        (void)z;
        return 0;
    }
};

/// The scene's full joint space: z = q, bounds = joint limits.
class JointSpace final : public PlanningSpace {
public:
    explicit JointSpace(const scene::Scene& scene);
    int dimension() const override { return static_cast<int>(m_lower.size()); }
    const Eigen::VectorXd& lowerBounds() const override { return m_lower; }
    const Eigen::VectorXd& upperBounds() const override { return m_upper; }
    void lift(const Eigen::VectorXd& z, Eigen::VectorXd& q) const override { q = z; }
    const char* kind() const override { return "joint space"; }
    bool isSubspace() const override { return false; }

private:
    Eigen::VectorXd m_lower, m_upper;
};

}  // namespace sinergia::planning
