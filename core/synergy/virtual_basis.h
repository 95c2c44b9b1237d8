#pragma once

#include "core/synergy/likeness.h"
#include "core/synergy/synergy_basis.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sinergia::synergy {

/// The "virtual" basis of a planned path (seed 001, §VI-B): PCA over the path sampled densely,
/// every `step` [rad] of the largest joint change along each segment, waypoints included, so
/// that the basis does not depend on how the planner spaced its waypoints.
/// @throws InputError for a path of fewer than 2 waypoints or a non-positive step.
SynergyBasis virtualBasis(const std::vector<Eigen::VectorXd>& waypoints, const std::vector<std::string>& jointNames,
                          double step = 0.01, double alpha = 0.05, double beta = 0.05);

struct RankedBasis {
    std::string name;
    double likeness = 0.0;     ///< L; 0 where it is below the smallest double
    double logLikeness = 0.0;  ///< ln L, exact where L underflows: the ranking's key
};

/// The library ranked by likeness to `basis`, most alike first, leaving out the basis named
/// `exclude` (Free-movement in §VI-B). Table IV's row.
std::vector<RankedBasis> rankByLikeness(const SynergyBasis& basis, const std::vector<SynergyBasis>& library,
                                        const std::vector<std::string>& names, const std::string& exclude = "",
                                        const LikenessOptions& options = {});

}  // namespace sinergia::synergy
