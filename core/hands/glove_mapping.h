#pragma once

#include "core/demos/recording.h"
#include "core/hands/glove_recording.h"
#include "core/hands/human_hand.h"
#include "core/synergy/joint_table.h"

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::hands {

struct GloveMappingOptions {
    GloveCalibration calibration = defaultGloveCalibration();
    /// [rad/s] Within a run no joint moves faster (the arms' rule, demos::kMaxJointSpeed); where
    /// a joint would, the run ends.
    double maxJointSpeed = demos::kMaxJointSpeed;
    bool circularAdjust = true;  ///< seed 000's joint-angle adjustment, run by run
    /// Weight [m^2/rad^2] of the pull of the fingertip-mapped joints towards the previous
    /// sample's values: keeps them defined where the tips do not depend on them (a straight
    /// finger's j0) and the run continuous.
    double fingertipRegularisation = 1e-5;
    int fingertipIterations = 20;  ///< Gauss-Newton steps of the fingertip mapping per sample
    /// [rad] The fingertip-mapped joints move at most this far from the previous sample (5 rad/s
    /// at 50 Hz): where their optimum jumps (a finger passing straight, where its j0 no longer
    /// moves the tip, flips the twist that best matches the human abduction) the mapping follows
    /// it over a few samples instead of tearing the run. 0: unbounded.
    double fingertipStepLimit = 0.1;
};

/// Grasp demonstrations mapped onto an arm-hand (a UR5 with an Allegro hand).
struct GraspMapping {
    /// The robot's joints (scene names, scene order), `time` from each demonstration's start and
    /// the run identity (operator, execution, run): an execution is one demonstration.
    synergy::JointTable joints;
    std::vector<int> graspType;      ///< per row, an index into graspTypes()
    std::vector<double> phaseTime;   ///< per row: t / the demonstration's duration, in [0, 1]
    std::vector<int> executionType;  ///< grasp type of each execution
    std::vector<int> handColumns;    ///< the columns of joint_0.0 ... joint_15.0 (Allegro order)
    std::vector<int> armColumns;     ///< the six arm joints' columns
    long long samples = 0, mapped = 0;
    long long unreachable = 0;       ///< wrist poses no IK solution within limits reaches (left out)
    long long splits = 0;            ///< runs that begin inside a demonstration
    long long adjusted = 0;          ///< values shifted by 2 pi by the circular-mean adjustment
    long long clampedFlexions = 0;   ///< flexion angles outside the Allegro limits (clamped)
    double largestStep = 0.0;        ///< largest joint change between consecutive samples of a run [rad]
    std::vector<long long> splitsByColumn;  ///< per joint column: the splits where it moved furthest
    /// |Allegro fingertip - s x human fingertip| per digit (index, middle, ring, thumb), over the samples [m].
    std::array<double, kDigits> tipErrorMean{}, tipErrorMax{};
};

/// The hand part of the mapping for one sample (SEED_SPECS S4.3): the flexion joints
/// joint-to-joint from the calibrated angles (clamped to the limits; the little finger
/// dropped), then j0, j4, j8, j12, j13 by the fingertip-position mapping: min over them of
/// sum_f |p_f(h) - s p_f^human|^2 (+ the regularisation towards `previous`), within the limits
/// and within fingertipStepLimit of `previous`, warm-started from `previous`. Returns the hand joints [rad], Allegro order.
HandVector mapHandSample(const AllegroHand& allegro, const HumanHandModel& human, const GloveSensors& angles,
                         const HandVector& previous, const GloveMappingOptions& options, int* clamped = nullptr);

/// Maps a glove recording onto the robot `robot` of the scene (a UR5 + Allegro): the hand per
/// sample with mapHandSample, the arm from the wrist (tracker pose x calibrated glove wrist
/// flexion and abduction, as demos::WristSample::handPose) as the tool0 pose through the UR5's
/// analytic IK, each demonstration on one branch (the solution nearest the previous sample,
/// the first nearest `reference`). A run is continuous or it is split, as the arms' mapping:
/// where a joint would move faster than maxJointSpeed, or a sample is unreachable (left out,
/// counted), a new run starts. Then the circular-mean adjustment, run by run.
/// @throws InputError when the robot is not in the scene or is not a UR5 with an Allegro hand.
GraspMapping mapGloveRecording(const scene::Scene& scene, const std::string& robot, const GloveRecording& recording,
                               const Eigen::VectorXd& reference, const GloveMappingOptions& options = {});

}  // namespace sinergia::hands
