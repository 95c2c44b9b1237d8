#pragma once

#include "core/hands/grasp_phases.h"
#include "core/hands/grasp_taxonomy.h"
#include "core/synergy/synergy_basis.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sinergia::hands {

/// The clustering check of SEED_SPECS S4.6 [C]: the grasp-phase bases of the types clustered by
/// D = 1 - L (average linkage) into as many clusters as there are families.
struct FamilyClustering {
    std::vector<int> cluster;       ///< per grasp type (graspTypes() order; -1 when not demonstrated)
    Eigen::MatrixXd likeness;       ///< L between the types' grasp bases (demonstrated types, in order)
    std::vector<int> types;         ///< the demonstrated types, the rows of `likeness`
    /// Share of the types whose cluster is their family under the best one-to-one matching of
    /// clusters to families, and the Rand index of the two partitions (share of agreeing pairs).
    double agreement = 0.0, randIndex = 0.0;
};

/// Synergies of seed 000's "Analysis" and "Synergies" slides on the hand's 16 joints.
struct GraspSynergies {
    std::vector<PhaseSplit> splits;               ///< per demonstrated type
    synergy::SynergyBasis preGrasp;               ///< pooled over every type's pre-grasp samples
    std::vector<synergy::SynergyBasis> families;  ///< grasp phase, pooled per family (families.names order)
    std::vector<synergy::SynergyBasis> types;     ///< grasp phase per demonstrated type (splits order)
    GraspFamilies grouping;
    /// Seed 000's table: row k-1 is the accumulated variance [0, 1] of the first k PMDs; column 0
    /// pre-grasp, column 1 + f family f.
    Eigen::MatrixXd accumulatedVariance;
    std::vector<int> q;                           ///< PMDs for 1 - beta, per column
    FamilyClustering clustering;
};

/// The hand's samples (16 columns, Allegro order) of the rows whose phase is pre-grasp (t^ < tau
/// of their type; `preGrasp`) or grasp, of the types in `types` (empty: all).
Eigen::MatrixXd phaseHandSamples(const GraspMapping& mapping, const std::vector<PhaseSplit>& splits, bool preGrasp,
                                 const std::vector<int>& types = {});

/// Splits every type's demonstrations into phases, pools the pre-grasp samples of every type
/// into one basis and the grasp samples per family, computes each type's grasp basis and the
/// clustering check. "Merged" is pooled PCA over the union of the samples (SEED_SPECS S4.5).
/// @throws InputError when a family has no demonstrated type or too few samples.
GraspSynergies computeGraspSynergies(const GraspMapping& mapping, const GraspFamilies& families, const PhaseSplitOptions& phases = {},
                                     double alpha = 0.05, double beta = 0.05);

/// The most families a one-to-one matching of clusters to families takes (the grasp types' 15).
inline constexpr int kMaxMatchedFamilies = 20;

/// The most items (of cluster[i] in [0, clusters), family[i] in [0, families)) that the best
/// one-to-one matching of clusters to families puts in their own family.
/// @throws InputError for more than kMaxMatchedFamilies families or more clusters than families.
int bestOneToOneMatch(const std::vector<int>& cluster, const std::vector<int>& family, int clusters, int families);

/// The clustering check on given per-type bases.
FamilyClustering clusterGraspBases(const std::vector<synergy::SynergyBasis>& bases, const std::vector<int>& types,
                                   const GraspFamilies& families);

}  // namespace sinergia::hands
