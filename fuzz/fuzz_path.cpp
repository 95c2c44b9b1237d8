// libFuzzer target: the path JSON reader, then the path's scene resolved and the path validated
// against the bundled single-arm scene when its joints are that scene's.
#include "core/collision/collision_world.h"
#include "core/planning/path_io.h"
#include "core/planning/path_validator.h"
#include "core/scene/scene_loader.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const auto scene = sinergia::scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/single_arm/scene.yaml");
    static const sinergia::collision::CollisionWorld world(scene);
    return sinergia::fuzz::readOne(data, size, ".json", [](const std::string& path) {
        const sinergia::planning::PathFile file = sinergia::planning::readPathJson(path);
        sinergia::planning::resolveScenePath(file, path);
        if (file.path.jointNames == scene->jointNames() && file.path.waypoints.size() < 100)
            sinergia::planning::validatePath(world, file.path, scene->motionResolution());
    });
}
