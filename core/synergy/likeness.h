#pragma once

#include "core/synergy/synergy_basis.h"

#include <string>
#include <vector>

namespace sinergia::synergy {

/// The regulariser of the likeness index: every variance sigma_j^2 of both bases is raised
/// to at least `varianceFloor` [rad^2] before use, so that rank-deficient bases (a joint that
/// never moved) give a finite, positive index. The same floor on both sides keeps L(S, S) = 1.
struct LikenessOptions {
    double varianceFloor = 1e-8;
};

/// ln L(S_A, S_B) of seed 001, eqs. (2)-(5), computed in the log domain with a Cholesky
/// log-determinant: mean difference wrapped per joint to [-pi, pi), sigmas paired by rank.
/// Always <= 0 (Fiedler's determinant bound); round-off above 0 is returned as 0.
/// @throws InputError when the bases have different joint names, or when their summed
///         covariance is singular (a joint that moved in neither, with a zero variance floor).
double logLikeness(const SynergyBasis& a, const SynergyBasis& b, const LikenessOptions& options = {});

/// L = exp(ln L), in (0, 1]; may underflow to a tiny positive number, never NaN.
double likeness(const SynergyBasis& a, const SynergyBasis& b, const LikenessOptions& options = {});

/// Likeness of every pair; symmetric with ones on the diagonal.
struct LikenessMatrix {
    std::vector<std::string> tasks;
    Eigen::MatrixXd values;
    /// D = 1 - L, the pseudo-distance of the task map (eq. 6).
    Eigen::MatrixXd distances() const { return Eigen::MatrixXd::Ones(values.rows(), values.cols()) - values; }
};

LikenessMatrix likenessMatrix(const std::vector<SynergyBasis>& bases, const std::vector<std::string>& names,
                              const LikenessOptions& options = {});

void writeLikenessJson(const std::string& path, const LikenessMatrix& matrix);
/// @throws InputError naming the file and field, as checkLikenessMatrix.
LikenessMatrix readLikenessJson(const std::string& path);
/// What a likeness matrix is: at least 2 tasks, one row and column per task, values in [0, 1],
/// ones on the diagonal, symmetric.
/// @throws InputError naming `source` and the first entry that is not.
void checkLikenessMatrix(const LikenessMatrix& matrix, const std::string& source);

}  // namespace sinergia::synergy
