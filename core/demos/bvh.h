#pragma once

#include "core/demos/recording.h"
#include "core/scene/scene.h"

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace sinergia::demos {

/// A BVH motion-capture file: the skeleton (HIERARCHY) and its frames (MOTION).
struct BvhJoint {
    std::string name;
    int parent = -1;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    std::vector<std::string> channels;  ///< e.g. Xposition, Zrotation, in file order
    int firstChannel = 0;               ///< index of its first value in a frame
    Eigen::Vector3d endSite = Eigen::Vector3d::Zero();  ///< offset of its End Site, if any
    bool hasEndSite = false;
};

struct BvhMotion {
    std::vector<BvhJoint> joints;  ///< parents first
    Eigen::MatrixXd frames;        ///< frames x channels
    double frameTime = 0.0;        ///< [s]

    int jointIndex(const std::string& name) const;
    /// Global poses of every joint at `frame` (BVH units and axes). Rotations compose in the
    /// order the channels are listed (any order), angles in degrees, as the format defines.
    std::vector<Eigen::Isometry3d> globalPoses(int frame) const;
};

/// @throws InputError naming the file and line for a malformed hierarchy or motion block.
BvhMotion readBvh(const std::string& path);

/// Options of the import into a dual-arm scene.
struct BvhImportOptions {
    double rate = 50.0;  ///< [Hz] of the recording written
};

/// Imports a BVH into the scene's workspace as a recording of both wrists.
/// The arms are found by name (hand/wrist joints such as lHand, LeftHand, LeftWrist; the
/// elbow is the hand's parent and the shoulder the elbow's parent). Placement is
/// shoulder-centred scaling by arm length: each wrist's offset from its own shoulder, turned
/// from BVH axes (y up, +x the performer's left, +z forward) into the scene's (x right,
/// y forward, z up), is scaled by (UR5 arm length |a2| + |a3|) / (the performer's upper arm +
/// forearm) and added to the robot shoulder (the arm's shoulder-pan frame). The hand frame:
/// z from the wrist towards the middle-finger knuckle (or the hand's end site), y towards the
/// thumb, x = y x z. Frames are resampled to `rate` (linear positions, slerp rotations);
/// glove angles are 0 (the hand orientation already holds the wrist's flexion).
/// @throws InputError when the arms cannot be found or the scene lacks left/right UR5s.
Recording importBvh(const scene::Scene& scene, const std::string& path, const BvhImportOptions& options = {});

}  // namespace sinergia::demos
