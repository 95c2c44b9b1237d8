// libFuzzer target: Open Inventor models through Coin3D (loadInventorMesh; VRML takes the same
// path). Coin itself is not instrumented: this finds what gets past the loader's own checks.
#include "core/geometry/inventor_loader.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return sinergia::fuzz::readOne(data, size, ".iv", [](const std::string& path) {
        sinergia::geometry::loadInventorMesh(path, Eigen::Vector3d::Ones());
    });
}
