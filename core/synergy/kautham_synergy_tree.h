#pragma once

#include "core/synergy/velocity_partition.h"

#include <string>

namespace sinergia::synergy {

/// A velocity partition as Kautham's synergy-tree XML (SynergyTree::load): <Position> with the
/// root box as <Limits min max> and an axis-aligned control set (offset 0.5, unit controls of
/// eigValue 0.5, so a control value is the normalised joint value), and <Velocity> with the
/// velocity limits L_v (<Limits max>: the largest |mean| + 3 sigma of any leaf), the k-d tree
/// (<Root axis location>, <Left>/<Right>, a leaf <... synergy="k"/>; locations in control values)
/// and one control set per leaf: offset mu / L_v, PMDs of the normalised covariance as controls.
/// Atomic. @throws InputError when the file cannot be written.
void writeKauthamSynergyTree(const std::string& path, const VelocityPartition& partition);

/// Reads Kautham's synergy-tree XML as a velocity partition: the tree's splits become joint
/// splits (its position controls must be axis-aligned: each moves one joint), each leaf's
/// synergy a mean L_v b and covariance L_v U diag(a^2) U^T L_v. Kautham's files name no joints:
/// they are "dof0", "dof1", ..., which the human-likeness index takes in the path's joint order.
/// Kautham's checks hold (eigenvalues non-negative and
/// non-increasing, unit and orthogonal controls, offsets in [0, 1] and [-1, 1]); the tree's
/// depth is bounded (limits::kMaxXmlDepth).
/// @throws InputError naming the file, line and element.
VelocityPartition readKauthamSynergyTree(const std::string& path);

}  // namespace sinergia::synergy
