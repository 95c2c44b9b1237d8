#pragma once

#include "core/hands/glove_mapping.h"
#include "core/hands/grasp_synergies.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::experiments {

/// One candidate grasp of the hand-arm query (SEED_SPECS S4.7-4.8 [C]).
struct GraspGoal {
    int family = 0;             ///< the grasp family whose final posture the hand takes
    int graspType = 0;          ///< the family's first type: its standoff places the palm
    Eigen::VectorXd q;          ///< scene configuration [rad]
    double standoff = 0.0;      ///< [m] the grasp frame's distance from the object's centre along the palm normal
    double backedOff = 0.0;     ///< [m] moved further back than the standoff to be free of collisions
    double azimuth = 0.0;       ///< [rad] the approach turned about the object's vertical axis (world z) from hands::graspOrientation
    double tilt = 0.0;          ///< [rad] the fingers turned down about the palm normal: world <- tcp = Rz(azimuth) graspOrientation Rz(-tilt)
    bool valid = false;         ///< collision-free within limits (else `why`)
    double straightLength = 0.0;  ///< [rad] sum of |dq| of the straight segment from the study's start (a valid goal)
    std::string straightBlocked;  ///< that segment checked at the motion resolution: empty when free, else the first pair hit
    std::string why;
};

/// The grasp goals turn the approach about the object's vertical axis in steps of this [rad]
/// (0, -15, +15, -30, +30, ... degrees, kGraspAzimuthTurns azimuths) until one is collision-free [C].
constexpr double kGraspAzimuthStep = 0.2617993877991494;
constexpr int kGraspAzimuthTurns = 9;
/// Where no azimuth is free, the fingers tilt down about the palm normal in the same steps
/// (0, 15, 30, 45 degrees) [C].
constexpr int kGraspTilts = 4;

/// The hand's mean posture [rad] (Allegro order) over the samples with t^ >= `from` of the
/// grasp types in `types` (the final grasp posture; t^ < `until` for the start posture).
hands::HandVector meanHandPosture(const hands::GraspMapping& mapping, const std::vector<int>& types, double from, double until);

/// One goal per family on the scene object `object`: the palm as the demonstrations approach it (hands::graspOrientation, kGraspHeight above the centre)
/// (hands::graspStandoff of the family's first type, object width 2 x its radius), the arm by the
/// UR5's analytic IK (the collision-free solution nearest `reference`), the hand at the family's
/// mean final posture; moved back along the palm normal in 1 cm steps (at most 8 cm) while it
/// collides, the whole approach turned about the object's vertical axis (kGraspAzimuthStep)
/// while no distance is free, and the fingers tilted down while no azimuth is. Invalid goals are returned too, with why.
/// @throws InputError when the scene has no such robot or object.
std::vector<GraspGoal> graspGoals(const scene::Scene& scene, const std::string& robot, const std::string& object,
                                  const hands::GraspMapping& mapping, const hands::GraspFamilies& families,
                                  const Eigen::VectorXd& reference);

}  // namespace sinergia::experiments
