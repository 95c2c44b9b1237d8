#pragma once

#include "core/synergy/velocity_partition.h"

#include <Eigen/Core>
#include <string>

namespace sinergia::interop {

/// Kautham's synergy-tree XML: the position control set (offset and PMDs of the positions)
/// and the velocity k-d tree, each leaf a control set of its velocity PMDs. DOFs are named
/// by the joint names given.
void writeKauthamSynergyTree(const std::string& path, const synergy::VelocityPartition& partition, const Eigen::VectorXd& positionMean,
                             const Eigen::MatrixXd& positionVectors, const Eigen::VectorXd& positionSigma);

}  // namespace sinergia::interop
