#pragma once

#include "core/planning/planning_space.h"
#include "core/synergy/velocity_partition.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sinergia::planning {

/// The vector field of a velocity-synergy partition over a planning space's coordinates, as
/// Kautham's FOS planners follow it (SynergyTree::vectorField): at z, the unit mean velocity mu
/// of the partition's leaf holding the configuration lift(z), zero where mu is. In a subspace
/// (an affine lift q = q0 + J z) the direction is mapped to the coordinates z whose joint motion is
/// nearest to it (least squares, J^+ mu), then made unit again.
class SynergyField {
public:
    /// @throws InputError when the partition is not over `jointNames` (the scene's joints: the
    ///         same names, or a Kautham tree's positional dof0, dof1, ... of as many).
    SynergyField(const synergy::VelocityPartition& partition, const PlanningSpace& space, const std::vector<std::string>& jointNames);

    /// f(z), of the space's dimension; unit or zero.
    Eigen::VectorXd operator()(const Eigen::VectorXd& z) const;

private:
    const synergy::VelocityPartition& m_partition;
    const PlanningSpace& m_space;
    Eigen::MatrixXd m_pseudoInverse;  ///< J^+ of the lift (the identity for the joint space)
    bool m_identity = true;
};

/// The upstream criterion of a path (in the field's space coordinates) along the field: what
/// FOSRRTstar minimises (OMPL's VFUpstreamCriterionOptimizationObjective; Ko et al. 2014, eq. 1).
/// Each segment is cut into pieces of at most `step` (Euclidean), each adding |dz| (|f| - f . u),
/// u the segment's direction and f the field at the piece's start: 0 along the field, 2 |dz|
/// against it, |dz| across it or where the field is zero.
double upstreamCriterion(const SynergyField& field, const std::vector<Eigen::VectorXd>& waypoints, double step);

}  // namespace sinergia::planning
