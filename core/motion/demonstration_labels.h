#pragma once

#include "core/motion/arm_targets.h"
#include "core/motion/motion_features.h"
#include "core/motion/planning_levels.h"

#include <vector>

namespace sinergia::motion {

/// One frame of a demonstration, labelled for the decision model and the coupling network.
struct LabelledFrame {
    int trial = 0;                   ///< which demonstration (index into the caller's list)
    size_t frame = 0;
    ArmTarget target;                ///< the hand pose at this frame (FK of `joints`)
    ArmVector previous = ArmVector::Zero();  ///< theta(t - 1) [rad]
    ArmVector joints = ArmVector::Zero();    ///< theta(t) [rad]
    MotionFeatures features{};       ///< of `previous` towards `target`
    PlanningLevel level = PlanningLevel::Reaching;
    Primitive primitive = Primitive::SREPWP;  ///< nearest of the level's four (Hamming)
    Primitive pooledPrimitive = Primitive::SREPWP;  ///< nearest of all eight (no levels: CMMP)
};

/// The goal of a path for the planning levels: its last target, and how far the first is from it.
HpsGoal pathGoal(const std::vector<ArmTarget>& targets);

/// Labels every frame but the first of one demonstration (S6.5): the level by the HPS on the
/// demonstrated hand, the primitive by the joint groups moving faster than `threshold` of their
/// peak. `joints` and `targets` have one entry per frame.
std::vector<LabelledFrame> labelDemonstration(const ArmModel& model, int trial, const std::vector<ArmVector>& joints,
                                              const std::vector<ArmTarget>& targets, const HpsParameters& hps,
                                              double threshold = 0.05);

}  // namespace sinergia::motion
