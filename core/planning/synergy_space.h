#pragma once

#include "core/planning/planning_space.h"
#include "core/synergy/subspace.h"

namespace sinergia::planning {

/// The PMD subspace B_q of a synergy basis as a planning space (seed 001, §III-B):
/// coordinates z in [-lambda, lambda]^q, lifted to mu + sum z_j sigma_j u_j.
class SynergySpace final : public PlanningSpace {
public:
    /// @param q PMDs (default: the basis's q). @throws InputError when the basis's joints are
    ///        not the scene's.
    SynergySpace(const scene::Scene& scene, const synergy::SynergyBasis& basis, int q = 0);

    int dimension() const override { return m_box.dimension(); }
    const Eigen::VectorXd& lowerBounds() const override { return m_lower; }
    const Eigen::VectorXd& upperBounds() const override { return m_upper; }
    void lift(const Eigen::VectorXd& z, Eigen::VectorXd& q) const override { q = m_box.lift(z); }
    const char* kind() const override { return "synergy subspace"; }
    bool isSubspace() const override { return true; }
    const synergy::SubspaceBox& box() const { return m_box; }

private:
    synergy::SubspaceBox m_box;
    Eigen::VectorXd m_lower, m_upper;
};

}  // namespace sinergia::planning
