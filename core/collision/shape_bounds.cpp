#include "core/collision/shape_bounds.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/capsule_capsule.h>

#include <algorithm>
#include <cmath>

namespace sinergia::collision {

bool shapeHalfExtents(const fcl::CollisionGeometryd& geometry, const fcl::Matrix3d& R, double half[3])
{
    switch (geometry.getNodeType()) {
    case fcl::GEOM_BOX: {
        const fcl::Vector3d h = static_cast<const fcl::Boxd&>(geometry).side * 0.5;
        for (int i = 0; i < 3; ++i) half[i] = std::abs(R(i, 0)) * h[0] + std::abs(R(i, 1)) * h[1] + std::abs(R(i, 2)) * h[2];
        return true;
    }
    case fcl::GEOM_SPHERE: {
        const double r = static_cast<const fcl::Sphered&>(geometry).radius;
        half[0] = half[1] = half[2] = r;
        return true;
    }
    case fcl::GEOM_CAPSULE: {
        const auto& capsule = static_cast<const fcl::Capsuled&>(geometry);
        for (int i = 0; i < 3; ++i) half[i] = std::abs(R(i, 2)) * 0.5 * capsule.lz + capsule.radius;
        return true;
    }
    case fcl::GEOM_CYLINDER: {
        // the end discs: radius * sin(angle between the axis and axis i)
        const auto& cylinder = static_cast<const fcl::Cylinderd&>(geometry);
        for (int i = 0; i < 3; ++i)
            half[i] = std::abs(R(i, 2)) * 0.5 * cylinder.lz + cylinder.radius * std::sqrt(std::max(0.0, 1.0 - R(i, 2) * R(i, 2)));
        return true;
    }
    default: return false;
    }
}

ShapeBounds shapeBounds(const fcl::CollisionObjectd& object)
{
    ShapeBounds bounds;
    const fcl::CollisionGeometryd& geometry = *object.collisionGeometry();
    const fcl::Matrix3d& R = object.getRotation();
    const fcl::Vector3d& t = object.getTranslation();
    bounds.rotation = R;
    bounds.centre = t;
    fcl::Vector3d axis = fcl::Vector3d::Zero();  // half the segment, in the shape frame
    switch (geometry.getNodeType()) {
    case fcl::GEOM_BOX: {
        // the capsule along the longest side, through the centre of the other two's face
        bounds.box = true;
        bounds.half = static_cast<const fcl::Boxd&>(geometry).side * 0.5;
        int longest = 0;
        for (int i = 1; i < 3; ++i)
            if (bounds.half[i] > bounds.half[longest]) longest = i;
        axis[longest] = bounds.half[longest];
        const int u = (longest + 1) % 3, v = (longest + 2) % 3;
        bounds.radius = std::hypot(bounds.half[u], bounds.half[v]);
        break;
    }
    case fcl::GEOM_SPHERE: bounds.radius = static_cast<const fcl::Sphered&>(geometry).radius; break;
    case fcl::GEOM_CAPSULE: {
        const auto& capsule = static_cast<const fcl::Capsuled&>(geometry);
        axis[2] = 0.5 * capsule.lz;
        bounds.radius = capsule.radius;
        break;
    }
    case fcl::GEOM_CYLINDER: {
        // the capsule of the same axis and radius holds the cylinder
        const auto& cylinder = static_cast<const fcl::Cylinderd&>(geometry);
        axis[2] = 0.5 * cylinder.lz;
        bounds.radius = cylinder.radius;
        break;
    }
    default: return bounds;
    }
    bounds.known = true;
    bounds.p = t + R * axis;
    bounds.q = t - R * axis;
    return bounds;
}

namespace {

/// The other object's box in the box frame of `box` misses that box by more than margin.
bool outsideBox(const ShapeBounds& box, const ShapeBounds& other, const fcl::CollisionObjectd& otherObject, double margin)
{
    const fcl::Matrix3d R = box.rotation.transpose() * other.rotation;  // box <- other
    const fcl::Vector3d c = box.rotation.transpose() * (other.centre - box.centre);
    double half[3];
    if (!shapeHalfExtents(*otherObject.collisionGeometry(), R, half)) return false;
    for (int i = 0; i < 3; ++i)
        if (std::abs(c[i]) > box.half[i] + half[i] + margin) return true;
    return false;
}

}  // namespace

bool provenApart(const ShapeBounds& a, const fcl::CollisionObjectd& objectA, const ShapeBounds& b,
                 const fcl::CollisionObjectd& objectB, double margin)
{
    if (!a.known || !b.known) return false;
    double s = 0.0, t = 0.0;
    fcl::Vector3d ca, cb;
    const double reach = a.radius + b.radius + margin;
    if (fcl::detail::closestPtSegmentSegment(a.p, a.q, b.p, b.q, &s, &t, &ca, &cb) > reach * reach) return true;
    if (a.box && outsideBox(a, b, objectB, margin)) return true;
    if (b.box && outsideBox(b, a, objectA, margin)) return true;
    return false;
}

}  // namespace sinergia::collision
