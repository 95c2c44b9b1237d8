#pragma once

#include "core/motion/arm_model.h"

#include <string>

namespace sinergia::motion {

/// The circle-drawing task of seed 002 S5.2 in the arm's world frame (at the shoulder, x forward,
/// y left, z up): a circle on a vertical wall x = wallDistance, in its y-z plane; radius 0.25 L
/// (L the arm's length), centre level with the shoulder, one revolution in 4 s after a reach
/// from hanging (SEED_SPECS S6.8). Two of S6.8's values changed, measured on Pepper's limits:
/// - the wall is 0.75 L ahead, not 0.6 L: the elbow bends at most 89.5 deg (RElbowRoll <= 1.562
///   rad), so the hand stays at least 0.252 m from the shoulder, and a circle on a wall 0.6 L =
///   0.214 m ahead passes 0.218-0.255 m from it, mostly out of reach;
/// - the centre is 0.05 m lateral, not medial: RShoulderRoll cannot bring the upper arm past the
///   sagittal plane, and the virtual subjects' hands then miss a medial circle by 12.7 mm on
///   average (89 mm at worst), against 1.7 mm (13.5 mm) for the lateral one.
inline constexpr double kWallDistanceFactor = 0.75;
struct CircleTask {
    double wallDistance = 0.0;                         ///< x of the wall plane [m]
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< [m], on the wall
    double radius = 0.0;                               ///< [m]
    double period = 4.0;                               ///< one revolution [s]
    double rate = 100.0;                               ///< samples per second [Hz]
};

/// The bundled scene of the arm: the model, the wall it draws on, and its hanging posture.
struct ArmScene {
    std::string name;
    std::string path;  ///< the file it came from ("" when built in code)
    ArmModel model;
    CircleTask circle;
    ArmVector hanging = ArmVector::Zero();  ///< the arm hanging naturally, the start of every trial [rad]
    Eigen::Vector3d wallSize = Eigen::Vector3d(0.01, 1.0, 1.0);  ///< the wall as a box: thickness, width, height [m]
};

/// The task of S6.8 for an arm of length L = L_u + L_f + L_t.
CircleTask defaultCircleTask(const ArmModel& model);

/// Pepper's right arm with the S6.8 wall and circle, built in code (the same values as the
/// bundled scenes/pepper_arm/scene.yaml).
ArmScene pepperArmScene();

/// The hanging posture of Pepper's right arm: pitch 1.55, roll -0.10, yaw 0, elbow 0.10, wrist 0 rad.
ArmVector pepperHangingPosture();

}  // namespace sinergia::motion
