#pragma once

#include "core/base/mobile_robot.h"
#include "core/synergy/sector_partition.h"

#include <Eigen/Core>
#include <memory>

namespace sinergia::base {

/// The table and the two targets of the mobile-base scene (seed 000, "Motion capture";
/// SEED_SPECS S5.3), in the world frame at the table centre. theta_t is the azimuth of the
/// targets about the table: theta_t = 0 puts the stand point on the table's -x side
/// (scenes/mobile_base/scene.yaml), so a robot that faces the table from polar angle phi has
/// yaw theta_t + phi, away from base_yaw's +-pi seam. Values are SEED_SPECS's choices [C]
/// except `standDistance`, this robot's: the UR5s reach the cylinders from 0.5 m (base front 0.5 m from the table edge).
struct TargetLayout {
    double tableRadius = 0.5;       ///< [m]
    double standDistance = 1.25;    ///< [m] table centre to the base centre at the stand point
    double pedestalOffset = 0.35;   ///< [m] each pedestal beside the stand point, at the table edge
    double pedestalRadius = 0.04;   ///< [m]
    double cylinderRadius = 0.03;   ///< [m] (6 cm diameter)
    double cylinderLength = 0.12;   ///< [m]

    /// The partition's polar frame for targets at theta_t: centre at the table, phi = 0 towards the stand point.
    synergy::PolarFrame frame(double thetaT) const;
    /// The base at the stand point, facing the table.
    BasePose standPose(double thetaT) const;
    /// The top centre of a pedestal (side 0 left, 1 right, as the robot at the stand sees them) of
    /// top height `height` [m].
    Eigen::Vector3d pedestalTop(double thetaT, int side, double height) const;
    /// The centre of the cylinder standing on that pedestal.
    Eigen::Vector3d cylinderCentre(double thetaT, int side, double height) const;

    /// `scene` with its bodies left_pedestal, right_pedestal, left_cylinder and right_cylinder
    /// placed for theta_t and the pedestals' top heights h_l, h_r [m].
    /// @throws InputError when the scene lacks one of them.
    std::shared_ptr<const scene::Scene> placeTargets(const scene::Scene& scene, double thetaT, double heightLeft,
                                                     double heightRight) const;
};

}  // namespace sinergia::base
