#pragma once

#include "core/synergy/joint_table.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sinergia::synergy {

/// Joint velocities of a joint-space recording (seed 000, "first-order synergies"): the
/// positions are smoothed by a centred moving average of `window` samples (5 = 0.1 s at
/// 50 Hz; shorter at the ends), then differentiated by central differences (one-sided at the
/// ends), run by run (synergy::tableRuns: the run columns, and a time that restarts or jumps);
/// without a time column the samples are `1/rate` apart. Positions are returned
/// alongside (the smoothed ones), row for row. A run of a single sample has no velocity: it is
/// left out and counted. @throws InputError when no run has 2 samples.
struct VelocitySamples {
    std::vector<std::string> jointNames;
    Eigen::MatrixXd positions;   ///< N x m [rad]
    Eigen::MatrixXd velocities;  ///< N x m [rad/s]
    long long isolatedSamples = 0;  ///< single-sample runs left out
};
VelocitySamples jointVelocities(const JointTable& table, double rate = 50.0, int window = 5);

/// One cell of a velocity-synergy partition: a box of the configuration space and the
/// velocity synergy (mean and covariance of the joint velocities) of its samples.
struct PartitionCell {
    Eigen::VectorXd lower, upper;  ///< the box [rad]; the root spans the samples' range
    long long samples = 0;
    Eigen::VectorXd mean;          ///< mu of the velocities [rad/s]
    Eigen::MatrixXd covariance;    ///< Sigma of the velocities [(rad/s)^2]
    Eigen::VectorXd sigma;         ///< its principal standard deviations, descending
    Eigen::MatrixXd vectors;       ///< columns: the PMDs of the velocities
    int axis = -1;                 ///< split axis, -1 for a leaf
    double split = 0.0;            ///< samples with q[axis] < split go to `left`
    int left = -1, right = -1;
    double splitLikeness = 1.0;    ///< L between the two halves when split
};

/// A k-d tree over the configuration space whose leaves hold their own velocity synergies.
struct VelocityPartition {
    std::vector<std::string> jointNames;
    std::vector<PartitionCell> nodes;  ///< node 0 is the root
    int minSamples = 0;

    /// The leaf whose box holds q (points outside the root box go to the nearest leaf along
    /// the tree's splits).
    int locate(const Eigen::VectorXd& q) const;
    std::vector<int> leaves() const;
};

/// Builds the partition: a cell is split along the axis and at the position (the 25, 50 or
/// 75% quantile of its samples along that axis) that make the two halves' velocity
/// distributions least alike by the likeness index, as long as both halves keep at least
/// `minSamples` samples; a cell with fewer than 2 x minSamples stays a leaf. `maxDepth` bounds
/// the tree. @throws InputError for minSamples < 2 or fewer samples than minSamples.
VelocityPartition buildVelocityPartition(const VelocitySamples& samples, int minSamples = 500, int maxDepth = 12);

/// A partition of one cell (the box lower..upper) whose velocity synergy has mean `mean` and no
/// spread: a uniform vector field along `mean` (what the FOS planners follow), for checks and benches.
VelocityPartition uniformPartition(const std::vector<std::string>& jointNames, const Eigen::VectorXd& lower,
                                   const Eigen::VectorXd& upper, const Eigen::VectorXd& mean);

/// Whether the partition is over these joints (a configuration's, in order): the same names, or
/// a Kautham synergy tree's positional dof0, dof1, ... (readKauthamSynergyTree) of as many.
bool partitionMatches(const VelocityPartition& partition, const std::vector<std::string>& jointNames);

/// JSON: joint_names, min_samples, cells (bounds, sample counts, mu, Sigma, PMDs, split), written atomically.
void writePartitionJson(const std::string& path, const VelocityPartition& partition);
/// @throws InputError naming the file and field.
VelocityPartition readPartitionJson(const std::string& path);
/// The partition file's JSON object, and back (errors name `source` as the file).
nlohmann::json partitionToJson(const VelocityPartition& partition);
VelocityPartition partitionFromJson(const nlohmann::json& json, const std::string& source);
/// A partition file: Sinergia's JSON, or Kautham's synergy-tree XML (".xml",
/// readKauthamSynergyTree()). @throws InputError naming the file and field.
VelocityPartition readVelocityPartition(const std::string& path);

}  // namespace sinergia::synergy
