#pragma once

#include "core/motion/arm_model.h"

#include <string>

namespace sinergia::motion {

/// The circle-drawing task of seed 002 S5.2 in the arm's world frame (at the shoulder, x forward,
/// y left, z up): a circle on a vertical wall x = wallDistance, in its y-z plane. SEED_SPECS
/// S6.8's scaling to Pepper: wall 0.6 L ahead (the subjects' 40 cm), centre level with the
/// shoulder and 0.05 m medial, radius 0.25 L, one revolution in 4 s, after a reach from hanging.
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
