#include "core/scene/scene_meshes.h"

#include "core/geometry/shape.h"
#include "core/model/robot_model.h"
#include "core/scene/scene.h"

namespace sinergia::scene {

MeshLibrary tessellateScene(const Scene& scene)
{
    MeshLibrary library;
    auto add = [&](const geometry::PlacedShape& shape) {
        auto& mesh = library[geometry::shapeKey(shape.shape)];
        if (!mesh) mesh = geometry::tessellate(shape.shape);
    };
    for (const auto& robot : scene.robots())
        for (const auto& link : robot.model->links()) {
            for (const auto& s : link.visuals) add(s);
            for (const auto& s : link.collisions) add(s);
        }
    for (const auto* bodies : {&scene.obstacles(), &scene.objects()})
        for (const auto& b : *bodies) add(b.shape);
    return library;
}

}  // namespace sinergia::scene
