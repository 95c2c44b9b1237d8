#pragma once

#include "core/scene/scene.h"

#include <memory>
#include <string>

namespace sinergia::scene {

/// Loads a scene: a YAML scene file, or a bare URDF file (".urdf": that robot at the
/// origin, no obstacles, its zero configuration named "zero" when within limits).
/// Paths inside a scene file are relative to the file.
/// @throws InputError naming the file, line and field of the first problem.
std::shared_ptr<const Scene> loadScene(const std::string& path);

}  // namespace sinergia::scene
