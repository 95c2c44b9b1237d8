#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace sinergia::geometry {

/// A triangle mesh in its own frame [m], scale already applied.
struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices
};

/// Loads every mesh of a file (STL, COLLADA, OBJ, ... through assimp; Open Inventor and VRML
/// through Coin3D) into one triangle mesh, with node transforms and the file's unit scale
/// applied, then `scale`.
/// @throws InputError when the file cannot be read or holds no triangles.
std::shared_ptr<const TriangleMesh> loadTriangleMesh(const std::string& path,
                                                     const Eigen::Vector3d& scale);

}  // namespace sinergia::geometry
