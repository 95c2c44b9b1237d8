#pragma once

#include "core/demos/recording.h"
#include "core/scene/scene.h"
#include "core/synergy/joint_table.h"

#include <Eigen/Core>
#include <vector>

namespace sinergia::demos {

struct MappingOptions {
    double rate = 50.0;         ///< [Hz] time column of the joint table: sample id / rate
    bool circularAdjust = true; ///< seed 000's joint-angle adjustment by circular mean
};

struct MappingResult {
    synergy::JointTable joints;  ///< one row per mapped sample, the scene's joint names
    long long samples = 0;
    long long mapped = 0;
    long long unreachable = 0;   ///< samples with a wrist that no IK solution within limits reaches
    std::vector<long long> unreachableIds;
    long long adjusted = 0;      ///< joint values shifted by 2 pi by the circular-mean adjustment
};

/// Maps a recording onto the scene's left and right UR5s (seed 001 §V-C, seed 000): each
/// wrist's hand pose (tracker pose and glove angles) becomes the arm's tool0 pose, solved
/// with the analytic IK (all solutions within limits); the solution kept is the one nearest
/// the previous sample's (continuity), and at the start of each execution the one nearest
/// `reference` (the rest posture, "home": every task and the free movement then stay in
/// the same IK branches, as a person's arm does). Then, per joint,
/// theta_bar = atan2(sum sin, sum cos) and each value with |theta - theta_bar| > pi is shifted
/// by -+2 pi when the shifted value is within the joint's limits.
/// Samples that cannot be mapped are counted and listed, never invented; the rows of the
/// joint table are the mapped samples only. Joints of other robots keep `reference` values.
MappingResult mapRecording(const scene::Scene& scene, const Recording& recording, const Eigen::VectorXd& reference,
                           const MappingOptions& options = {});

}  // namespace sinergia::demos
