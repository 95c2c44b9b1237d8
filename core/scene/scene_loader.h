#pragma once

#include "core/scene/scene.h"

#include <memory>
#include <string>
#include <vector>

namespace sinergia::scene {

/// Loads a scene: a YAML scene file, a bare URDF file (".urdf": that robot at the origin, no
/// obstacles, its zero configuration named "zero" when within limits), or a Kautham problem
/// (".xml", see kautham_problem.h; its models also looked for in setKauthamModelFolders()).
/// Paths inside a scene file are relative to the file.
/// @throws InputError naming the file, line and field of the first problem.
std::shared_ptr<const Scene> loadScene(const std::string& path);

/// Folders where loadScene() looks for the models of Kautham problems (after the problem's
/// own folder; `--models DIR` of the command line). Process-wide; set before loading.
void setKauthamModelFolders(std::vector<std::string> folders);
const std::vector<std::string>& kauthamModelFolders();

}  // namespace sinergia::scene
