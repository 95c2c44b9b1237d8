#pragma once

#include "core/synergy/joint_table.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sinergia::synergy {

/// A task's synergy basis S = (mu, [sigma_1 u_1 ... sigma_m u_m]) (seed 001, Section III-A),
/// with the box and subspace figures of Section III-B.
struct SynergyBasis {
    std::vector<std::string> jointNames;
    Eigen::VectorXd mean;              ///< mu, the barycentre [rad]
    Eigen::VectorXd sigma;             ///< standard deviations along the PMDs, descending [rad]
    Eigen::MatrixXd vectors;           ///< column j is the unit eigenvector u_j of sigma_j
    Eigen::VectorXd varianceFraction;  ///< sigma_j^2 / sum sigma_k^2 (sums to 1; all 0 for constant data)
    long long samples = 0;
    double alpha = 0.05;               ///< box confidence: B holds (1 - alpha) of the distribution
    double beta = 0.05;                ///< PMDs until the accumulated variance reaches 1 - beta
    int q = 0;                         ///< PMDs kept
    double lambda = 0.0;               ///< box half-side in units of sigma
    std::string dataHash;
    std::string name;                  ///< task or source name (optional)

    int dimension() const { return static_cast<int>(mean.size()); }
    /// Sigma = U D^2 U^T.
    Eigen::MatrixXd covariance() const;
    double totalVariance() const { return sigma.squaredNorm(); }
};

/// lambda = sqrt(2) erf^-1((1 - alpha)^(1/m)) (seed 001, Section III-B); alpha in (0, 1).
double boxLambda(double alpha, int m);

/// The smallest q whose accumulated variance fraction reaches 1 - beta (at least 1).
int pmdCount(const Eigen::VectorXd& varianceFraction, double beta);

/// PCA of a joint table: sample covariance (divided by N - 1), eigenvectors sorted by
/// descending variance. Sign convention: each u_j has its largest-magnitude component
/// positive (the first such component on ties), so bases of the same data are identical.
/// Constant columns give zero sigmas (kept; documented, not an error).
/// @throws InputError for fewer than 2 samples or alpha/beta outside (0, 1).
SynergyBasis computeSynergyBasis(const JointTable& table, double alpha = 0.05, double beta = 0.05);

/// Same, from samples (rows) with names.
SynergyBasis computeSynergyBasis(const Eigen::MatrixXd& samples, const std::vector<std::string>& names,
                                 double alpha, double beta, const std::string& dataHash);

/// The basis of a distribution given by its mean and covariance (the PCA of
/// computeSynergyBasis, after the covariance): for callers that accumulate moments themselves.
/// @throws InputError for alpha/beta outside their ranges or sizes that disagree.
SynergyBasis basisFromMoments(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance, long long samples,
                              const std::vector<std::string>& names, double alpha, double beta, const std::string& dataHash);

/// JSON as in DESIGN.md (joint_names, mean, sigma, vectors (u_1..u_m, each a list), variance_fraction,
/// samples, alpha, beta, q, lambda, data_hash), written atomically.
void writeBasisJson(const std::string& path, const SynergyBasis& basis);
/// @throws InputError naming the file and field for missing fields, wrong sizes or non-finite values.
SynergyBasis readBasisJson(const std::string& path);

/// The basis file's JSON object, and back (errors name `source` as the file).
nlohmann::json basisToJson(const SynergyBasis& basis);
SynergyBasis basisFromJson(const nlohmann::json& json, const std::string& source);

/// Where the basis's joints are in a configuration with joint names `names`: one column per
/// basis joint, in basis order. A basis may cover part of the joints (a hand's among an arm-hand's).
/// @throws InputError (naming the basis, field joint_names) for a joint that `names` does not have.
std::vector<int> basisColumns(const SynergyBasis& basis, const std::vector<std::string>& names);

}  // namespace sinergia::synergy
