#pragma once

#include "core/synergy/velocity_partition.h"

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace sinergia::synergy {

/// How far a motion direction is from a velocity synergy (seed 000, "Human like index";
/// DESIGN.md): eta in [0, 1], 0 aligned, 1 opposed.
struct Misalignment {
    double eta = 0.0;
    double rho = 1.0;       ///< 2 P(mu . x < 0) for x ~ N(mu, Sigma); 1 when mu = 0
    double phiMu = 0.0;     ///< sgn(v . mu) exp(-1/2 (w - mu)^T Sigma^-1 (w - mu))
    double phiSigma = 0.0;  ///< 2 (v^T Sigma v) / (u1^T Sigma u1) - 1
};

/// The misalignment of direction v (any length > 0) against the velocity synergy (mu, Sigma).
/// w, which the seed leaves undefined, is the point of the line {t v / |v|} closest to mu in
/// the Mahalanobis metric: t = (v^T Sigma^-1 mu) / (v^T Sigma^-1 v). Variances are floored at
/// `varianceFloor` [(rad/s)^2] so that flat synergies stay finite.
Misalignment misalignment(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance, const Eigen::VectorXd& v,
                          double varianceFloor = 1e-8);

/// A velocity synergy prepared for many misalignment queries: the floored covariance, its
/// inverse and largest variance, computed once.
struct PreparedSynergy {
    Eigen::VectorXd mean;
    Eigen::MatrixXd covariance, inverse;
    double maxVariance = 0.0;
    double rho = 1.0;
};
PreparedSynergy prepareSynergy(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance, double varianceFloor = 1e-8);
Misalignment misalignment(const PreparedSynergy& synergy, const Eigen::VectorXd& v);

struct SegmentHumanLikeness {
    int segment = 0;        ///< joins waypoints segment and segment + 1
    double length = 0.0;    ///< [rad, Euclidean]
    double eta = 0.0;       ///< length-weighted over the cells the segment crosses
};

/// Q_P of a path against a partition: 1 - sum eta_i |dq_i| / L, L the path's Euclidean length.
/// Each segment is split where it crosses cell boundaries and every piece takes the eta of
/// its own cell, so subdividing a path does not change Q_P. Zero-length steps carry no weight
/// (counted in zeroLengthSteps).
struct HumanLikeness {
    double index = 1.0;  ///< Q_P in [0, 1]
    double length = 0.0;
    int zeroLengthSteps = 0;
    std::vector<SegmentHumanLikeness> segments;
};

/// @throws InputError for a path of fewer than 2 waypoints, a path of zero length, or joint
///         names that are not the partition's.
HumanLikeness humanLikeness(const VelocityPartition& partition, const std::vector<Eigen::VectorXd>& waypoints,
                            const std::vector<std::string>& jointNames);

/// Q_P of a joint-space recording, run by run (synergy::tableRuns): each run is a path, and the
/// steps of all runs are pooled, so runs weigh by their lengths; no step joins two runs.
/// Segment indices are the rows the steps start from.
/// @throws InputError for joint names that are not the partition's, or no run that moves.
HumanLikeness tableHumanLikeness(const VelocityPartition& partition, const JointTable& table);

/// The baseline a demonstration is compared with: a random walk with the same step lengths.
/// Each run starts where the table's run starts; each step keeps the length of the table's
/// step [rad, Euclidean] in a direction uniform on the sphere of joint space. Seeded.
JointTable randomWalkLike(const JointTable& table, std::uint32_t seed);

/// Q_P of `walks` random walks like `table` (seeds seed, seed + 1, ...): mean and sample SD.
struct RandomWalkBaseline {
    int walks = 0;
    double mean = 0.0;
    double sd = 0.0;
};
/// @throws InputError as tableHumanLikeness, or for walks < 1.
RandomWalkBaseline randomWalkBaseline(const VelocityPartition& partition, const JointTable& table, int walks, std::uint32_t seed);

}  // namespace sinergia::synergy
