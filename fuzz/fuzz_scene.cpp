// libFuzzer target: the YAML scene loader (robots' URDFs, obstacles, configurations, tasks).
#include "core/scene/scene_loader.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return sinergia::fuzz::readOne(data, size, ".yaml", [](const std::string& path) { sinergia::scene::loadScene(path); });
}
