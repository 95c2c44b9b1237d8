// libFuzzer target: triangle meshes through assimp (loadTriangleMesh), the formats URDFs name.
// The first byte picks the extension (assimp chooses its importer by it): STL, OBJ, COLLADA or
// PLY; the rest is the file.
#include "core/geometry/mesh_loader.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0) return 0;
    static const char* const extensions[] = {".stl", ".obj", ".dae", ".ply"};
    return sinergia::fuzz::readOne(data + 1, size - 1, extensions[data[0] % 4], [](const std::string& path) {
        sinergia::geometry::loadTriangleMesh(path, Eigen::Vector3d::Ones());
    });
}
