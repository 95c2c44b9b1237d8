#pragma once

#include "core/synergy/synergy_basis.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sinergia::synergy {

/// The polar frame of an annular-sector partition on the floor: rho is the distance from the
/// table centre [m], phi the angle about it from the reference direction [rad, in (-pi, pi]].
struct PolarFrame {
    double centreX = 0.0, centreY = 0.0;  ///< the table centre in the world [m]
    double azimuth = 0.0;                 ///< world angle of phi = 0 [rad]

    /// (rho, phi) of a floor point (x, y) [m].
    void polar(double x, double y, double& rho, double& phi) const;
    /// The floor point (x, y) [m] of (rho, phi).
    void point(double rho, double phi, double& x, double& y) const;
    /// The floor point (x, y) [m] in the frame's axes: origin at the centre, x along phi = 0.
    void local(double x, double y, double& u, double& v) const;
    /// The floor point (x, y) [m] of (u, v) in the frame's axes (the inverse of local).
    void global(double u, double v, double& x, double& y) const;
    /// A base at (x, y) with world yaw `yaw`: its yaw relative to facing the centre, in (-pi, pi].
    double relativeYaw(double x, double y, double yaw) const;
    /// The world yaw, in (-pi, pi], of a base at (x, y) whose yaw relative to facing the centre is `relative`.
    double worldYaw(double x, double y, double relative) const;
};

/// The rules of the recursive annular-sector partition (seed 000, "Synergies"; SEED_SPECS S5.5).
/// The slides give the structure and f, not one value: every default here is SEED_SPECS's choice.
struct SectorRules {
    double rhoMin = 0.4, rhoMax = 3.3;       ///< root sector [m]
    double phiMin = -M_PI / 2, phiMax = M_PI / 2;  ///< root sector [rad], relative to the frame's azimuth
    int minSamples = 500;                    ///< N_min: a sector keeps at least this many samples
    double aspectMin = 1.0 / 3.0, aspectMax = 3.0;  ///< AR = rho_mid (phi1 - phi0) / (rho1 - rho0) in [min, max]
    int cuts = 9;                            ///< interior cuts per axis, evenly spaced (10%, ..., 90%)
    double regulariser = 1e-6;               ///< [rad^2] added to every covariance's diagonal for L
    double likenessStop = 0.0;               ///< optional: keep a sector whole when its best f > this (0: off)
    /// SEED_SPECS S5.5's other reading: f = L(Q-, Q+) between the two halves instead of
    /// max(L(Q, Q-), L(Q, Q+)) against the parent (seed 000's slide); off by default
    bool siblingLikeness = false;
    double alpha = 0.05, beta = 0.05;        ///< each sector's box B and p (95% of the variance)
    int maxDepth = 20;                       ///< bound on the recursion
    int maxSectors = 512;                    ///< bound on the leaves

    /// @throws InputError naming the rule that is out of range.
    void check() const;
    /// True when (rho, phi) is finite and inside the root sector.
    bool inRoot(double rho, double phi) const;
};

/// One node of the partition: an annular sector [rho0, rho1] x [phi0, phi1], its samples'
/// synergy basis, and how it was split (a leaf has axis -1).
struct Sector {
    double rho0 = 0, rho1 = 0, phi0 = 0, phi1 = 0;  ///< [m], [rad]
    long long samples = 0;
    SynergyBasis basis;       ///< PCA of the samples' arm joints (no regulariser); p = basis.q
    int parent = -1;
    int axis = -1;            ///< 0: split by rho, 1: by phi, -1: a leaf
    double cut = 0.0;         ///< [m] or [rad]: samples below it go to `lower`
    int lower = -1, upper = -1;
    double f = 1.0;           ///< of the split: max(L(Q, Q-), L(Q, Q+))
    double logF = 0.0;        ///< ln f (f itself may underflow to 0)
    /// Leaves of a partition with base-and-arms bases (addBaseAndArmBases): PCA of the samples'
    /// base position, their yaw relative to facing the table (when built with it) and arm joints
    /// (names kFrameX, kFrameY[, kFrameYaw], then the arms); p_c = coupled.q by the same 95% rule.
    /// Empty otherwise.
    SynergyBasis coupled;
    /// Leaves with a base-and-arms basis: an even subsample of their samples (at most
    /// kCoupledPoints) as coordinates of the coupled basis's box (rows, size p_c; units of sigma,
    /// within +-lambda), what planning::SectorDraw::Demonstrations draws from. Empty otherwise.
    Eigen::MatrixXd coupledPoints;
    double aspectRatio() const;
};

/// Names of the base's position in the frame's axes [m], first in a base-and-arms basis
/// (Sector::coupled).
inline const char* const kFrameX = "frame_x";
inline const char* const kFrameY = "frame_y";
/// The most samples of a leaf kept as Sector::coupledPoints.
inline constexpr int kCoupledPoints = 500;
/// Name of the base's yaw relative to facing the table centre [rad], third in a base-and-arms
/// basis built with the yaw (PolarFrame::relativeYaw).
inline const char* const kFrameYaw = "frame_yaw";

/// What each leaf's base-and-arms basis holds (Sector::coupled), besides the arms' own basis.
enum class SectorPca {
    Arms,             ///< none: the arms' B_p alone (SEED_SPECS S5.6's sampler; `--pca arms`)
    PositionAndArms,  ///< the base's position and the arms (`--pca position+arms`)
    BaseAndArms,      ///< the base's position and yaw relative to facing the table, and the arms (`--pca base+arms`)
};
/// "arms", "position+arms", "base+arms".
const char* sectorPcaName(SectorPca pca);
/// @throws InputError naming `field` for any other name.
SectorPca sectorPcaFromName(const std::string& name, const std::string& field);

/// Two leaves that share a stretch of boundary, and the likeness of their bases.
struct SectorNeighbours {
    int a = -1, b = -1;       ///< node indices
    double likeness = 0.0;    ///< L(S_a, S_b) with the regulariser
};

/// The annular-sector partition of a mobile base's demonstrations: different base positions,
/// different arm synergies. Node 0 is the root sector.
struct SectorPartition {
    std::vector<std::string> jointNames;  ///< the arm joints of the bases (the torso configuration)
    std::vector<std::string> baseJoints;  ///< the base's x, y, yaw joints (scene names), for users of the frame
    PolarFrame frame;
    SectorRules rules;
    std::vector<Sector> nodes;
    long long samples = 0;                ///< in the root sector (samples outside it are not used)
    long long outside = 0;                ///< samples left out: outside the root sector
    double buildSeconds = 0.0;            ///< [s] wall clock of the build (not of the file read)

    std::vector<int> leaves() const;
    /// The leaf holding (rho, phi); points outside the root go to the nearest leaf (clamped).
    int locate(double rho, double phi) const;
    /// Every pair of leaves that share boundary, with their likeness.
    std::vector<SectorNeighbours> neighbours() const;
    /// True when the leaves have base-and-arms bases (Sector::coupled).
    bool hasBaseAndArmBases() const;
    /// True when they also have their demonstrated points (Sector::coupledPoints).
    bool hasCoupledPoints() const;
    /// What those bases hold (from the leaves' names).
    SectorPca pca() const;
};

/// Builds the partition (SEED_SPECS S5.5): from the root, a sector is split by rho or by phi
/// at the interior cut (rules.cuts evenly spaced along its extent) that minimises
/// f = max(L(Q, Q-), L(Q, Q+)) (seed 001 eq. 2, with Sigma + regulariser I), among the cuts
/// whose two halves both keep rules.minSamples and an aspect ratio within the rules; a sector
/// with no such cut (or whose best f exceeds likenessStop, when on) is a leaf.
/// @param rho, phi  each sample's base position in the partition's frame [m, rad]
/// @param arms      the samples' arm joints (rows), named by `names`
/// @throws InputError for sizes that disagree, a rule out of range, or fewer samples in the
///         root than minSamples.
SectorPartition buildSectorPartition(const Eigen::VectorXd& rho, const Eigen::VectorXd& phi, const Eigen::MatrixXd& arms,
                                     const std::vector<std::string>& names, const SectorRules& rules = {},
                                     const PolarFrame& frame = {});

/// Gives every leaf its base-and-arms basis (Sector::coupled): SEED_SPECS S5.5's option "(rho,
/// phi, yaw) in the PCA vector", after seed 000's "synergies (correlations) between robot
/// position and torso configurations". The vector is the base's position in the frame's axes
/// [m], with `yaw` given its yaw relative to facing the table centre [rad], and the arm
/// joints; the leaves, their splits, f and p (the arms' B_p) stay as built.
/// planning::SectorSpace then draws base position (and yaw) and arms together and sets a
/// state's arms from where its base stands (and how it is turned).
/// @param rho, phi, arms  as given to buildSectorPartition
/// @param yaw  each sample's world yaw [rad], in the partition's frame's world; empty: no yaw
/// @throws InputError for sizes that disagree.
void addBaseAndArmBases(SectorPartition& partition, const Eigen::VectorXd& rho, const Eigen::VectorXd& phi, const Eigen::MatrixXd& arms,
                        const Eigen::VectorXd& yaw = {});

/// JSON: frame, rules, joint names, every node (bounds, samples, split, basis), the leaves and
/// the neighbours' likeness. Written atomically.
nlohmann::json sectorPartitionToJson(const SectorPartition& partition);
void writeSectorPartitionJson(const std::string& path, const SectorPartition& partition);
/// @throws InputError naming the file and field.
SectorPartition readSectorPartitionJson(const std::string& path);

}  // namespace sinergia::synergy
