#pragma once

#include "core/geometry/tessellation.h"

#include <map>
#include <memory>
#include <string>

namespace sinergia::scene {

class Scene;

/// Every shape of a scene, tessellated once per shapeKey.
using MeshLibrary = std::map<std::string, std::shared_ptr<const geometry::RenderMesh>>;

/// Tessellates (and reads the mesh files of) every visual and collision shape of a scene. No
/// OpenGL: it runs on any thread, so a controller prepares it off the GUI thread.
/// @throws InputError when a mesh file cannot be read.
MeshLibrary tessellateScene(const scene::Scene& scene);

}  // namespace sinergia::scene
