#pragma once

#include "core/motion/arm_scene.h"
#include "core/motion/arm_targets.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sinergia::motion {

/// How the virtual subjects vary (SEED_SPECS S6.12). Every draw comes from `seed`.
struct VirtualHumanOptions {
    int subjects = 5;
    int trials = 5;
    std::uint32_t seed = 1;
    double comfortSpread = 0.0873;   ///< comfort posture offsets, uniform +-5 deg per joint [rad]
    double fittsSpread = 0.15;       ///< relative spread of each subject's Fitts a and b
    double periodMin = 3.0;          ///< circle period, uniform per trial [s]
    double periodMax = 5.0;
    double armScaleSpread = 0.06;    ///< arm-length scaling left after normalisation, uniform +-
    double tremor = 0.00524;         ///< tremor amplitude, 0.3 deg [rad], 8-12 Hz per subject
};

/// One virtual subject: the traits that make its motions its own.
struct VirtualSubject {
    std::string name;
    ArmVector comfort = ArmVector::Zero();  ///< the comfortable posture its circle posture is drawn to [rad]
    double fittsA = 0.10;                   ///< [s]
    double fittsB = 0.15;                   ///< [s/bit]
    double armScale = 1.0;                  ///< scales the circle it draws
    double reachBulge = 0.03;               ///< sideways bulge of its reach path [m]
    double tremorFrequency = 10.0;          ///< [Hz]
};

/// One recorded trial: the measured joints (with tremor) at the task's rate, and the hand poses
/// they give by FK: the targets of every compared method (S6.8).
struct HumanTrial {
    int subject = 0;  ///< 0-based
    int trial = 0;    ///< 0-based
    double period = 0.0;       ///< of its circle [s]
    size_t reachFrames = 0;    ///< frames of the reach before the circle
    std::vector<ArmVector> joints;
    std::vector<ArmTarget> targets;
    std::vector<Eigen::Vector3d> intended;  ///< where the subject aimed its hand (the reach path, the circle) [m]
    /// Mean and largest distance of the measured hand from where it aimed [m].
    double meanDrawingError() const;
    double maxDrawingError() const;
};

/// The subjects of a study, drawn from the seed.
std::vector<VirtualSubject> makeVirtualSubjects(const VirtualHumanOptions& options);

/// One trial of `subject` on the circle task (S6.12): from hanging, a minimum-jerk reach with
/// Fitts timing along a bulged path, solved by weighted damped least squares that favours the
/// shoulder (weights diag(1, 1, 0.5, 2, 5)), turning to full pose tracking with the elbow and wrist
/// favoured as the hand nears the circle; then the circle with minimum-jerk phase, the hand's
/// orientation held softly and the posture drawn to the subject's comfort posture; tremor added.
/// Not any compared method's model: no gravity, no springs to hanging, no network, no primitives.
HumanTrial recordCircleTrial(const ArmScene& scene, const VirtualSubject& subject, int subjectIndex, int trialIndex,
                             const VirtualHumanOptions& options);

/// Every subject's trials.
std::vector<HumanTrial> recordCircleStudy(const ArmScene& scene, const std::vector<VirtualSubject>& subjects,
                                          const VirtualHumanOptions& options);

}  // namespace sinergia::motion
