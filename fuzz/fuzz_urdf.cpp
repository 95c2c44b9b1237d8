// libFuzzer target: the URDF loader (urdfdom, then the tree, limits and shapes).
#include "core/model/urdf_loader.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return sinergia::fuzz::readOne(data, size, ".urdf", [](const std::string& path) { sinergia::model::loadUrdf(path); });
}
