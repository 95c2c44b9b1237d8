#pragma once

#include <memory>
#include <string>
#include <vector>

namespace sinergia::geometry {
struct Shape;
}

namespace sinergia::geometry {

/// Triangles ready for the GPU: interleaved position (3 floats) and normal (3 floats) per
/// vertex, three vertices per triangle, in the shape's own frame [m].
struct RenderMesh {
    std::vector<float> vertices;
    int vertexCount() const { return static_cast<int>(vertices.size() / 6); }
};

/// Tessellates a primitive (box, cylinder and capsule along z, sphere) or loads a mesh file
/// (scale applied) into triangles with outward normals.
/// @throws InputError when a mesh file cannot be read.
std::shared_ptr<const RenderMesh> tessellate(const Shape& shape);

/// A key that is equal for shapes that tessellate to the same triangles.
std::string shapeKey(const Shape& shape);

}  // namespace sinergia::geometry
