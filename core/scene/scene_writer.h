#pragma once

#include "core/scene/scene.h"

#include <string>

namespace sinergia::scene {

/// A scene as a scene file that loadScene() reads back to the same scene: robots (URDF, base
/// pose, scale, base joints, locked joints), obstacles and objects, allowed pairs, named
/// configurations (per robot), the motion resolution; numbers with 15 significant digits. Files
/// it names are written relative to the folder of `path` when they are inside it, absolute
/// otherwise. Atomic.
/// @throws InputError when the file cannot be written.
void writeSceneYaml(const std::string& path, const Scene::Description& scene, const std::string& header = "");

}  // namespace sinergia::scene
