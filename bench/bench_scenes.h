#pragma once

// Scenes the benchmarks share.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace sinergia::bench {

inline const std::string kDualArmScene = SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml";

/// The dual-arm scene with the real UR5 (COLLADA/STL meshes) in place of the bundled arm,
/// or "" without shared/data.
inline std::string meshScene()
{
    namespace fs = std::filesystem;
    const std::string urdf = SINERGIA_SOURCE_DIR "/../shared/data/ur5/ur5.urdf";
    if (!fs::exists(urdf)) return {};
    std::ifstream in(kDualArmScene);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::string from = "../robots/ur5_hand.urdf";
    for (size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), fs::canonical(urdf).string());
    // the partition file is named relative to the bundled scene
    const std::string partition = "velocity_partition: free.partition.json";
    if (size_t at = text.find(partition); at != std::string::npos)
        text.replace(at, partition.size(), "velocity_partition: " + (fs::path(kDualArmScene).parent_path() / "free.partition.json").string());
    // same mount, table and objects; the real UR5 has no hand, and its root frame is turned
    // by pi from the DH base, so the named configurations are other poses there
    const std::string path = (fs::temp_directory_path() / "sinergia_bench_mesh_scene.yaml").string();
    std::ofstream(path) << text;
    return path;
}

}  // namespace sinergia::bench
