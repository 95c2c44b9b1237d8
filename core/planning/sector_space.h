#pragma once

#include "core/planning/planning_space.h"
#include "core/synergy/sector_partition.h"
#include "core/synergy/subspace.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace sinergia::planning {

/// How SectorSpace draws a point of a sector's box (the coordinates u along its synergies).
enum class SectorDraw {
    /// from the sector's fitted Gaussian: u_k ~ N(0, 1) in units of sigma_k, redrawn (a few
    /// times, then clamped) where it falls outside the box (|u_k| > lambda): as the
    /// demonstrations are spread, most draws near the mean
    Gaussian,
    /// uniform over the box, u_k ~ U[-lambda, lambda] (SEED_SPECS S5.6's sampler): the box's far
    /// corners as likely as its centre
    Uniform,
    /// from the demonstrations themselves (the default): a kernel density over the sector's
    /// demonstrated points in its box (synergy::Sector::coupledPoints), one of them drawn and
    /// moved by N(0, h^2) per coordinate (h in units of sigma, Silverman's rule for the points'
    /// count and dimension times the kernel width), redrawn (a few times, then clamped) outside
    /// the box. Where a sector's demonstrations gather in several places (the reaches to two
    /// pedestal heights), its draws do too; the Gaussian puts them between. Gaussian for a
    /// partition without the points (files written before them).
    Demonstrations,
};
/// "gaussian", "uniform", "demonstrations".
const char* sectorDrawName(SectorDraw draw);
/// The draw SectorSpace makes when asked for `draw` on `partition`: Demonstrations needs the
/// leaves' demonstrated points (synergy::SectorPartition::hasCoupledPoints), else it is Gaussian.
SectorDraw effectiveSectorDraw(SectorDraw draw, const synergy::SectorPartition& partition);
/// @throws InputError naming `field` for any other name.
SectorDraw sectorDrawFromName(const std::string& name, const std::string& field);
/// The widest kernel a user may ask for, times Silverman's rule.
inline constexpr double kMaxKernelWidth = 100.0;
/// A kernel width a user asked for along with `draw` (plan --kernel-width, the study's, Python's
/// kernel_width): only the demonstrations' draw has a kernel, of a width in (0, kMaxKernelWidth].
/// @throws InputError naming `field`.
void checkKernelWidth(double width, SectorDraw draw, const std::string& field);

/// The full space of a mobile dual-arm robot whose arms live in the B_p of the annular sector
/// its base is in (seed 000, "Motion planning": "each annular sector has a different B_p";
/// SEED_SPECS S5.6). Coordinates are the scene's configuration (z = q, the joint limits as
/// bounds), so motions are checked in the full space at the scene's resolution, as for any
/// space; the space steers the planner:
/// - its samples: the base uniform over the root sector's area (within the base's limits), the
///   yaw uniform over its limits, the arms mu_k + U_p (u . sigma_k) in the box of the sector k of
///   that base, u drawn as SectorDraw says (redrawn up to 16 times where the box reaches beyond
///   the joint limits, then clamped to them);
/// - every state a planner steps to has its arms projected onto the B_p of the sector its base
///   is in (the closest point of the box, clamped to the joint limits), so the trees follow the
///   sectors as the base moves.
/// With a partition whose leaves have base-and-arms bases (synergy::addBaseAndArmBases), a
/// sample is drawn where the demonstrations were: its sector with the sector's share of their
/// samples, its base position, its yaw (relative to facing the table, when the bases hold it:
/// SectorPca::BaseAndArms; else uniform) and arms together in that sector's base-and-arms box
/// (redrawn up to 16 times until its base is in that sector and it is within the limits; else
/// the uniform base with the arms projected); a state's arms are those of its sector's box
/// point closest to its base position, yaw and arms (its base is kept).
/// Joints of the scene that are neither the partition's base nor its arms are left as sampled
/// (uniform within their limits) and as stepped.
class SectorSpace final : public PlanningSpace {
public:
    /// @param kernelWidth  SectorDraw::Demonstrations's kernel width, a multiple of Silverman's
    ///                     rule for each sector's points (1: the rule)
    /// @throws InputError when the partition names base or arm joints the scene does not have,
    ///         or for a kernel width that is not positive.
    SectorSpace(const scene::Scene& scene, const synergy::SectorPartition& partition, SectorDraw draw = SectorDraw::Demonstrations,
                double kernelWidth = 1.0);

    int dimension() const override { return static_cast<int>(m_lower.size()); }
    const Eigen::VectorXd& lowerBounds() const override { return m_lower; }
    const Eigen::VectorXd& upperBounds() const override { return m_upper; }
    void lift(const Eigen::VectorXd& z, Eigen::VectorXd& q) const override { q = z; }
    const char* kind() const override { return "sector synergy space"; }
    bool isSubspace() const override { return false; }
    bool steers() const override { return true; }
    void sample(const UniformSource& uniform, Eigen::VectorXd& z) const override;
    void project(Eigen::VectorXd& z) const override;

    /// The leaf (node index of the partition) whose sector holds the base of q.
    int sector(const Eigen::VectorXd& q) const;
    int region(const Eigen::VectorXd& z) const override { return sector(z); }
    /// q with its arms moved to the closest point of its sector's B_p.
    Eigen::VectorXd projected(const Eigen::VectorXd& q) const;
    const synergy::SectorPartition& partition() const { return m_partition; }

private:
    /// One coordinate of a box point along a synergy, in units of its sigma (m_draw).
    double drawAlong(const UniformSource& uniform, double lambda) const;
    /// A point of leaf k's coupled box (units of sigma) as m_draw says.
    void drawCoupled(const UniformSource& uniform, int k, Eigen::VectorXd& u) const;
    /// The base position of z in the frame's axes, then its arms (a coupled basis's vector).
    Eigen::VectorXd coupledVector(const Eigen::VectorXd& z) const;
    /// The arms' first index in a coupled vector: after the base's position (and yaw).
    Eigen::Index coupledBase() const { return m_coupledYaw ? 3 : 2; }
    /// True when v's entries from `first` on, in the arms' joint order, are within their limits.
    bool armsWithinLimits(const Eigen::VectorXd& v, Eigen::Index first) const;
    /// Sets z's arms from a vector of the arms' joint order, clamped to the joint limits.
    void setArms(const Eigen::VectorXd& arms, Eigen::VectorXd& z) const;

    const synergy::SectorPartition& m_partition;
    SectorDraw m_draw = SectorDraw::Gaussian;  ///< the draw made (effectiveSectorDraw)
    std::array<int, 3> m_base{};
    std::vector<int> m_arms;
    std::vector<std::unique_ptr<synergy::SubspaceBox>> m_boxes;  ///< per node; leaves only
    std::vector<std::unique_ptr<synergy::SubspaceBox>> m_coupled;  ///< per node; leaves with a coupled basis
    bool m_coupledYaw = false;                ///< the coupled bases hold the base's yaw (synergy::kFrameYaw)
    std::vector<int> m_leaves;                ///< the leaves with a coupled basis
    std::vector<double> m_cumulativeSamples;  ///< their demonstration samples, accumulated
    std::vector<double> m_bandwidth;          ///< per node: SectorDraw::Demonstrations's h [sigma] (leaves only)
    Eigen::VectorXd m_lower, m_upper;
};

}  // namespace sinergia::planning
