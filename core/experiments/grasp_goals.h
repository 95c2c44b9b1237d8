#pragma once

#include "core/hands/glove_mapping.h"
#include "core/hands/grasp_synergies.h"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::experiments {

/// How a grasp goal's hand is posed (SEED_SPECS S4.7's K [C]).
enum class GraspHand {
    /// The family's mean final posture, then every digit that stops short of the object closed
    /// further along its own closing motion (from the family's pre-shape, t^ in [0.55, 0.65), to
    /// that mean), up to as far again, to the last step before it touches the object: the
    /// fingers on the object, as a grasp holds it. A digit that touches something else first,
    /// or nothing, goes back to the mean (unless a digit closed past it is then in the way).
    /// Without samples in the pre-shape window there is no closing motion: the mean is kept.
    Contact,
    /// The family's mean final posture: the virtual glove does not model contact, and its
    /// postures leave the digits up to a few centimetres off the object.
    Mean,
};

const char* graspHandName(GraspHand hand);
/// "contact" or "mean". @throws InputError (field `field`) for any other name.
GraspHand graspHandFromName(const std::string& name, const std::string& field);

/// One candidate grasp of the hand-arm query (SEED_SPECS S4.7-4.8 [C]).
struct GraspGoal {
    int family = 0;             ///< the grasp family whose final posture the hand takes
    int graspType = 0;          ///< the family's first type: its standoff places the palm
    Eigen::VectorXd q;          ///< scene configuration [rad]
    double standoff = 0.0;      ///< [m] the grasp frame's distance from the object's centre along the palm normal
    double backedOff = 0.0;     ///< [m] moved further back than the standoff to be free of collisions
    double azimuth = 0.0;       ///< [rad] the approach turned about the object's vertical axis (world z) from hands::graspOrientation
    double tilt = 0.0;          ///< [rad] the fingers turned down about the palm normal: world <- tcp = Rz(azimuth) graspOrientation Rz(-tilt)
    /// Per digit (index, middle, ring, thumb): how far it was closed past the mean posture, as a
    /// fraction of its mean closing motion (0 with GraspHand::Mean), and whether it stops at the object.
    std::array<double, hands::kDigits> closedPast{};
    std::array<bool, hands::kDigits> onObject{};
    bool valid = false;         ///< collision-free within limits (else `why`)
    double straightLength = 0.0;  ///< [rad] sum of |dq| of the straight segment from the study's start (a valid goal)
    std::string straightBlocked;  ///< that segment checked at the motion resolution: empty when free, else the first pair hit
    std::uint64_t straightChecks = 0;  ///< the configurations checking that segment at the resolution takes (planning::JointPath::checkedStates)
    std::string why;
};

/// The grasp goals turn the approach about the object's vertical axis in steps of this [rad]
/// (0, -15, +15, -30, +30, ... degrees, kGraspAzimuthTurns azimuths) until one is collision-free [C].
constexpr double kGraspAzimuthStep = 0.2617993877991494;
constexpr int kGraspAzimuthTurns = 9;
/// Where no azimuth is free, the fingers tilt down about the palm normal in the same steps
/// (0, 15, 30, 45 degrees) [C].
constexpr int kGraspTilts = 4;

/// GraspHand::Contact: a digit closes past the mean posture in steps of 1 / kGraspClosingSteps of
/// its mean closing motion (a fingertip moves a few millimetres a step), up to kGraspClosingSteps
/// steps; the motion runs from the family's pre-shape, its mean over t^ in kGraspPreShape (the
/// virtual glove's widest aperture, at t^ = 0.6), to its mean final posture [C].
constexpr int kGraspClosingSteps = 100;
constexpr std::pair<double, double> kGraspPreShape{0.55, 0.65};

/// The hand's mean posture [rad] (Allegro order) over the samples with t^ >= `from` of the
/// grasp types in `types` (the final grasp posture; t^ < `until` for the start posture); zero
/// when no sample falls there. `samples`, when given, gets how many did.
hands::HandVector meanHandPosture(const hands::GraspMapping& mapping, const std::vector<int>& types, double from, double until,
                                  long long* samples = nullptr);

/// One goal per family on the scene object `object`: the palm as the demonstrations approach it (hands::graspOrientation, kGraspHeight above the centre)
/// (hands::graspStandoff of the family's first type, object width 2 x its radius), the arm by the
/// UR5's analytic IK (the collision-free solution nearest `reference`), the hand at the family's
/// mean final posture; moved back along the palm normal in 1 cm steps (at most 8 cm) while it
/// collides, the whole approach turned about the object's vertical axis (kGraspAzimuthStep)
/// while no distance is free, and the fingers tilted down while no azimuth is; with
/// GraspHand::Contact the digits then closed onto the object. Invalid goals are returned too, with why.
/// @throws InputError when the scene has no such robot or object.
std::vector<GraspGoal> graspGoals(const scene::Scene& scene, const std::string& robot, const std::string& object,
                                  const hands::GraspMapping& mapping, const hands::GraspFamilies& families,
                                  const Eigen::VectorXd& reference, GraspHand handPose = GraspHand::Contact);

}  // namespace sinergia::experiments
