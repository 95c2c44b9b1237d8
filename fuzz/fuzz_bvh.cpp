// libFuzzer target: the BVH reader and its import into the bundled dual-arm scene.
#include "core/demos/bvh.h"
#include "core/scene/scene_loader.h"
#include "fuzz/fuzz_input.h"

#include <memory>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const std::shared_ptr<const sinergia::scene::Scene> scene =
        sinergia::scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml");
    return sinergia::fuzz::readOne(data, size, ".bvh", [](const std::string& path) { sinergia::demos::importBvh(*scene, path); });
}
