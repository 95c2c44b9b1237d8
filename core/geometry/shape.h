#pragma once

#include <Eigen/Geometry>
#include <string>

namespace sinergia::geometry {

/// The kind of a geometric primitive or mesh.
enum class ShapeKind { Box, Cylinder, Sphere, Capsule, Mesh };

/// A shape in its own frame. Cylinders and capsules are along their local z axis and
/// centred at the origin; boxes are centred. Sizes in metres.
struct Shape {
    ShapeKind kind = ShapeKind::Box;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();   ///< box side lengths [m]
    double radius = 0.0;                              ///< cylinder, sphere, capsule [m]
    double length = 0.0;                              ///< cylinder, capsule (between cap centres) [m]
    std::string meshPath;                             ///< mesh: absolute, resolved path
    Eigen::Vector3d meshScale = Eigen::Vector3d::Ones();
};

/// A shape placed in a frame (a link frame or the world), with a display colour.
struct PlacedShape {
    Shape shape;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< frame <- shape
    Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};
};

/// Human-readable name of a shape kind ("box", "cylinder", ...).
inline const char* shapeKindName(ShapeKind kind)
{
    switch (kind) {
    case ShapeKind::Box: return "box";
    case ShapeKind::Cylinder: return "cylinder";
    case ShapeKind::Sphere: return "sphere";
    case ShapeKind::Capsule: return "capsule";
    case ShapeKind::Mesh: return "mesh";
    }
    return "unknown";
}

}  // namespace sinergia::geometry
