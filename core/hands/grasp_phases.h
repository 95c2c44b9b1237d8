#pragma once

#include "core/hands/glove_mapping.h"

#include <Eigen/Core>
#include <vector>

namespace sinergia::hands {

/// SEED_SPECS S4.4 [C]: where a grasp's pre-grasp phase ends.
struct PhaseSplitOptions {
    double tauMin = 0.20, tauMax = 0.80, tauStep = 0.01;  ///< candidate splits in normalised time
    /// z = [t^, q, dq/dt] (1 + 2n, the slide's (2 pi)^(1+2n)); false: positions only (n).
    bool withVelocities = true;
    double regularisation = 1e-6;  ///< variance floor of the standardised coordinates (Sigma + 1e-6 I)
};

/// The split of one grasp type (or of any sample set).
struct PhaseSplit {
    int graspType = -1;
    double tau = 0.0;          ///< the split: pre-grasp is t^ < tau
    double logLikeness = 0.0;  ///< ln L(Q_pre, Q_grasp) at tau, the smallest over the candidates
    std::vector<double> taus, logLikenesses;  ///< every candidate
    long long samples = 0;
};

/// The split minimising the likeness (seed 001 eq. 2, normalised) between the samples before and
/// after it: `z` has one row per sample, column 0 the normalised time t^ in [0, 1]; every column
/// is standardised over the rows first (zero mean, unit variance). A candidate that leaves fewer
/// than z.cols() + 1 samples on one side is skipped.
/// @throws InputError when no candidate has enough samples on both sides.
PhaseSplit splitPhases(const Eigen::MatrixXd& z, const PhaseSplitOptions& options = {});

/// The hand's phase-split samples of one grasp type: [t^, h (16), dh/dt (16)] per row of the
/// mapping (velocities by central differences within each run, 0 for a run of one sample), or
/// [t^, h] without velocities. Rows of other types are left out; `rows` receives the table rows used.
Eigen::MatrixXd phaseSamples(const GraspMapping& mapping, int graspType, bool withVelocities, std::vector<Eigen::Index>* rows = nullptr);

/// splitPhases per demonstrated grasp type, in type order.
std::vector<PhaseSplit> splitGraspPhases(const GraspMapping& mapping, const PhaseSplitOptions& options = {});

}  // namespace sinergia::hands
