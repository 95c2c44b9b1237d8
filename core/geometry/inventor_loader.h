#pragma once

#include "core/geometry/mesh_loader.h"

#include <memory>
#include <string>

namespace sinergia::geometry {

/// True for the extensions Coin3D reads here: Open Inventor (.iv) and VRML (.wrl, .vrml;
/// 1.0 and 2.0), in any letter case.
bool isInventorFile(const std::string& path);

/// Loads every shape of an Open Inventor or VRML file through Coin3D as triangles, with the
/// file's transforms applied, then `scale`. Calls are serialised (Coin keeps global state).
/// Nesting deeper than limits::kMaxXmlDepth and anything that reads other files (File and
/// Inline nodes, texture file names, URLs) are refused before Coin reads the file.
/// @throws InputError naming the line Coin reports, or when the file holds no triangles.
std::shared_ptr<const TriangleMesh> loadInventorMesh(const std::string& path, const Eigen::Vector3d& scale);

}  // namespace sinergia::geometry
