#pragma once

#include "core/hands/glove_recording.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::hands {

/// The virtual glove demonstrator (SEED_SPECS S4.9 [C]): operators grasping the nine objects with
/// the 15 grasp types, each demonstration a reach of the wrist from where `reference` holds the
/// arm's tool0 to the grasp, the hand pre-shaping from its rest posture to an aperture scaled by
/// the object (common to every type: the pre-grasp phase) by t^ = apertureTime, then closing on
/// the type's final posture (the grasp phase), with minimum-jerk time laws.
struct VirtualGloveOptions {
    int operators = 3;
    int repetitions = 4;             ///< per operator and type (3 x 4 = the seed's 12 per type)
    std::uint32_t seed = 1;
    double duration = 2.0;           ///< [s] of a demonstration (2 s at 50 Hz: 100 samples)
    double durationSpread = 0.15;    ///< +-15% per demonstration
    double rate = 50.0;              ///< [Hz]
    double apertureTime = 0.6;       ///< t^ of the largest aperture (the operator's own +-0.05)
    /// [rad] standard deviations of the repetitions along three latent "human synergy"
    /// directions of the finger angles (Santello-like low dimensionality) ...
    std::vector<double> latentSigma = {0.16, 0.11, 0.07};
    double isotropicNoise = 0.02;    ///< ... and of a smooth noise on every angle [rad]
    double operatorSpread = 0.08;    ///< [rad] each operator's rest posture and style offsets
    /// How each repetition ends: the closure (the final posture's flexions from the aperture)
    /// scaled by 1 +- closureSpread, and every angle of it moved by finalSpread [rad] (sd).
    double closureSpread = 0.15;
    double finalSpread = 0.06;
    /// The scene object the hand grasps (its position; every demonstration object stands there,
    /// within +-positionSpread).
    std::string spot = "soda_can";
    double positionSpread = 0.015;   ///< [m]
    std::vector<int> types;          ///< grasp types to demonstrate (indices); empty: all 15
};

/// The final posture of a grasp type on an object of `width` [m], as calibrated glove angles [rad]
/// (the wrist entries 0).
GloveSensors graspPosture(int type, double width);
/// The rest posture and the aperture for an object of `width` [m].
GloveSensors restPosture();
GloveSensors aperturePosture(double width);

/// [C] The grasp approach of the right hand: from the object's right side (+x), palm facing the
/// world's -x, fingers forward along +y (towards the table's far side), thumb up (world <- tcp:
/// x along the fingers, z out of the palm). The arm, mounted on the right, reaches it without
/// crossing in front of the object.
Eigen::Matrix3d graspOrientation();
/// [m] The grasp frame is this far above the object's centre [C]: the UR5's wrist, under the
/// flange when the fingers point forward, clears the table top.
constexpr double kGraspHeight = 0.04;
/// The grasp frame (`tcp`) lies at the object's centre moved back along the palm normal by the
/// type's standoff [m] for an object of `width` [m].
double graspStandoff(int type, double width);

/// Demonstrations of the right hand of the robot `robot` (a UR5 with an Allegro hand), seeded.
/// @throws InputError for a robot or spot the scene does not have, or options out of range.
GloveRecording recordGraspDemonstrations(const scene::Scene& scene, const std::string& robot, const Eigen::VectorXd& reference,
                                         const VirtualGloveOptions& options);

}  // namespace sinergia::hands
