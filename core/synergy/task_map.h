#pragma once

#include "core/synergy/likeness.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sinergia::synergy {

/// Tasks as points whose Euclidean distances d_ij approximate D_ij = 1 - L_ij (seed 001, §VI-A).
struct TaskMap {
    std::vector<std::string> tasks;
    Eigen::MatrixXd points;          ///< n x dims
    Eigen::MatrixXd points2d;        ///< n x 2: the points on their best-fit plane, origin at `origin`
    std::string origin;              ///< the task at the 2-D origin
    double maxRelativeError = 0.0;   ///< eq. (7) of `points`
    double mdsMaxRelativeError = 0.0;  ///< eq. (7) of classical MDS, the starting point
    Eigen::VectorXd planeDistances;  ///< each point's distance from the best-fit plane
    std::vector<std::vector<std::string>> families;
    double familyThreshold = 0.0;
};

/// max over i != j of |d_ij - D_ij| / D_ij (eq. 7); pairs with D_ij < 1e-12 (identical
/// bases) are left out, as the relative error is undefined there.
double maxRelativeError(const Eigen::MatrixXd& points, const Eigen::MatrixXd& distances);

/// Classical MDS to `dims` dimensions, then minimisation of eq. (7) through a log-sum-exp
/// surrogate of increasing sharpness (gradient descent with backtracking); keeps the best
/// points seen. Deterministic. Families: average-linkage clustering on D, merging while the
/// closest clusters are nearer than `familyThreshold`.
/// @throws InputError for fewer than 2 tasks, dims outside [1, 3] or an unknown origin.
TaskMap computeTaskMap(const LikenessMatrix& likeness, int dims = 3, const std::string& origin = "",
                       double familyThreshold = 0.5);

void writeTaskMapJson(const std::string& path, const TaskMap& map);

}  // namespace sinergia::synergy
