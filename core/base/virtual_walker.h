#pragma once

#include "core/base/marker_recording.h"
#include "core/base/mobile_robot.h"
#include "core/base/target_layout.h"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace sinergia::base {

/// One of seed 000's parameterised demonstrations ("Motion capture"; SEED_SPECS S5.3).
struct WalkParameters {
    double thetaT = 0.0;       ///< [rad] the targets' azimuth about the table
    double rho = 2.0;          ///< [m] the start's distance from the table centre
    double phi = 0.0;          ///< [rad] the start's polar angle, relative to theta_t
    double psi = 0.0;          ///< [rad] the start heading, relative to the line of sight to the table centre
    double heightLeft = 1.0;   ///< [m] h_l: the left pedestal's top
    double heightRight = 1.0;  ///< [m] h_r: the right pedestal's top
};

/// The seed's grid: theta_t in {-pi/4, 0, pi/4}, rho in {2, 3}, phi and psi in {-pi/6, 0, pi/6},
/// h_l and h_r in {1, 1.5}: 216 combinations, theta_t outermost and h_r innermost.
std::vector<WalkParameters> walkParameterGrid();

/// The virtual walker's human (SEED_SPECS S5.7; every value a [C] default).
struct WalkerOptions {
    double rate = 50.0;                 ///< [Hz]
    std::uint32_t seed = 1;             ///< demonstration k draws from (seed, firstIndex + k)
    /// Where the parameters given start in the seed's grid (walkParameterGrid): a slice of the
    /// grid recorded with its first index gives the same demonstrations as the whole grid does.
    int firstIndex = 0;
    double speedMin = 1.0, speedMax = 1.3;      ///< [m/s] peak walking speed, drawn per demonstration
    double prepareMin = 1.0, prepareMax = 1.5;  ///< [m] d_prep: remaining distance when the arms start to prepare
    double timingNoise = 0.1;           ///< +-10% on every duration
    double postureNoise = 0.02;         ///< [rad] SD of each arm joint's offset from the nominal posture
    double markerNoise = 0.002;         ///< [m] SD of each marker coordinate
    double swingAmplitude = 0.1;        ///< [rad] walking arm swing at the shoulder
    double stepFrequency = 1.8;         ///< [Hz]
    double reachDuration = 1.3;         ///< [s] the reach from pre-grasp to grasp, before the timing noise
    double holdDuration = 0.3;          ///< [s] at the grasp
    double standJitter = 0.03;          ///< [m] the stand point varies by up to this
    double humanUpperArm = 0.30;        ///< [m] the person's shoulder-elbow length (+-5% per demonstration)
    double humanShoulderWidth = 0.38;   ///< [m]
    double graspGap = 0.005;            ///< [m] the palm to the cylinder's surface at the grasp
    double preGraspSide = 0.20;         ///< [m] the pre-grasp: the grasp moved out sideways (away from the cylinder)
    double preGraspBack = 0.25;         ///< [m] and back along the fingers
    /// A demonstration whose robot-sized person would touch the table, a pedestal, a cylinder or
    /// itself is drawn again (new human variation), up to maxAttempts times; the last is kept.
    bool redrawColliding = true;
    int maxAttempts = 20;
};

/// A demonstration as the walker moved the robot-sized person: the ground truth behind its markers.
struct WalkDemonstration {
    WalkParameters parameters;
    int execution = 0;
    std::vector<double> times;                   ///< [s]
    std::vector<Eigen::VectorXd> configurations; ///< scene configurations (base and arms), one per sample
    double prepareTime = 0.0, reachTime = 0.0;   ///< [s] when the arms start to prepare, to reach
    double largestArmStep = 0.0;                 ///< [rad] between consecutive samples
    int attempts = 1;                            ///< draws until one did not collide (redrawColliding)
};

struct WalkRecording {
    MarkerRecording markers;  ///< operator 1, execution k + 1 for parameters[k]
    std::vector<WalkDemonstration> demonstrations;
};

/// The arms' rest posture on the base (hands hanging by the body, elbows down) as IK solutions
/// chosen by a human elbow.
std::array<model::Ur5Joints, 2> restPosture(const MobileDualArm& robot);

/// Records the walks (SEED_SPECS S5.7): a minimum-jerk walk along a smooth path from the start
/// (rho, phi, psi) to the stand point facing the targets, at 1.0-1.3 m/s peak; the arms at rest
/// with a walking swing, preparing (joint-space minimum jerk to the pre-grasp aimed at h_l, h_r)
/// once within d_prep, then reaching the cylinders along minimum-jerk Cartesian wrist paths
/// through the UR5 IK (sideways onto each cylinder: the palm faces it from outside, the fingers
/// forward, above the thumb), and holding. The person is the robot scaled to `humanUpperArm`; markers
/// carry noise. Seeded: the same options give the same recording.
/// @throws InputError for options out of range.
WalkRecording recordWalks(const MobileDualArm& robot, const TargetLayout& layout, const std::vector<WalkParameters>& parameters,
                          const WalkerOptions& options = {});

}  // namespace sinergia::base
