#pragma once

#include "core/demos/recording.h"
#include "core/scene/scene.h"
#include "core/synergy/joint_table.h"

#include <Eigen/Core>
#include <vector>

namespace sinergia::collision {
class CollisionWorld;
}

namespace sinergia::demos {

struct MappingOptions {
    double rate = 50.0;         ///< [Hz] time column of the joint table: sample id / rate
    bool circularAdjust = true; ///< seed 000's joint-angle adjustment by circular mean
    /// When given, each execution's IK branches are chosen to collide least in this world;
    /// mapped samples still in collision are counted.
    const collision::CollisionWorld* world = nullptr;
    /// With a world: leave out the samples still in collision (counted in `inCollision`).
    bool dropColliding = false;
};

struct MappingResult {
    synergy::JointTable joints;  ///< one row per mapped sample, the scene's joint names
    long long samples = 0;
    long long mapped = 0;
    long long unreachable = 0;   ///< samples with a wrist that no IK solution within limits reaches
    std::vector<long long> unreachableIds;
    long long adjusted = 0;      ///< joint values shifted by 2 pi by the circular-mean adjustment
    long long inCollision = 0;   ///< samples with no collision-free solution (world given); left out when dropColliding
};

/// Maps a recording onto the scene's left and right UR5s (seed 001 §V-C, seed 000): each
/// wrist's hand pose (tracker pose and glove angles) becomes the arm's tool0 pose, solved
/// with the analytic IK (all solutions within limits). In each execution each arm follows
/// one branch continuously (every sample takes the solution nearest the previous one); the
/// branch starts from the first sample's solution nearest `reference` (the rest posture,
/// "home"), or, with a world, from the nearest one whose samples collide in at most a tenth
/// of the checked ones (contacts with the other arm count for the right arm only), else the
/// one that collides least (a person's arm goes around the table, not through it). Then, per joint,
/// theta_bar = atan2(sum sin, sum cos) and each value with |theta - theta_bar| > pi is shifted
/// by -+2 pi when the shifted value is within the joint's limits.
/// Samples that cannot be mapped are counted and listed, never invented; the rows of the
/// joint table are the mapped samples only. Joints of other robots keep `reference` values.
MappingResult mapRecording(const scene::Scene& scene, const Recording& recording, const Eigen::VectorXd& reference,
                           const MappingOptions& options = {});

}  // namespace sinergia::demos
