#pragma once

#include "core/model/robot_model.h"

#include <memory>
#include <string>
#include <vector>

namespace sinergia::model {

/// Where mesh files named in a URDF are looked for.
/// - "package://PKG/REL": each search path S tried as S/PKG/REL, then S/REL.
/// - "file:///abs" and absolute paths: used as they are.
/// - relative paths: relative to the URDF's folder, then to each search path.
struct MeshSearchPaths {
    std::vector<std::string> directories;
};

/// Loads a URDF file with urdfdom. Links are ordered depth-first from the root, children
/// in the order urdfdom lists them (by joint name), which fixes the joint order. URDF has no
/// capsule: a <visual> or <collision> named "sinergia:capsule" whose geometry is a cylinder is
/// read as a capsule of that radius, its length the distance between the cap centres.
/// @throws InputError naming the file when it cannot be parsed, a mesh cannot be found,
///         or a movable joint has inconsistent limits.
std::shared_ptr<const RobotModel> loadUrdf(const std::string& path,
                                           const MeshSearchPaths& searchPaths = {});

/// Resolves a mesh URI as described for MeshSearchPaths; returns an empty string when no
/// candidate file exists.
std::string resolveMeshPath(const std::string& uri, const std::string& urdfDirectory,
                            const MeshSearchPaths& searchPaths);

}  // namespace sinergia::model
