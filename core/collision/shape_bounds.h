#pragma once

#include <fcl/narrowphase/collision_object.h>

namespace sinergia::collision {

/// Half extents [m] along the axes of a frame F of a box, sphere, capsule or cylinder whose
/// orientation in F is R (F <- shape; the shape's frame is at its centre). False for other
/// geometry (meshes, ...).
bool shapeHalfExtents(const fcl::CollisionGeometryd& geometry, const fcl::Matrix3d& R, double half[3]);

/// What a pair test needs of one object at its current transform to prove two objects apart
/// without the narrow phase: the capsule that bounds it (a segment and a radius [m], world
/// frame) and, for a box, its frame and half extents.
struct ShapeBounds {
    bool known = false;  ///< a box, sphere, capsule or cylinder: the bounds hold
    bool box = false;
    fcl::Vector3d p = fcl::Vector3d::Zero(), q = fcl::Vector3d::Zero();  ///< segment ends (world)
    double radius = 0.0;
    fcl::Matrix3d rotation = fcl::Matrix3d::Identity();  ///< world <- shape
    fcl::Vector3d centre = fcl::Vector3d::Zero();        ///< world
    fcl::Vector3d half = fcl::Vector3d::Zero();          ///< a box's half extents
};

ShapeBounds shapeBounds(const fcl::CollisionObjectd& object);

/// True only when the two objects are more than `margin` [m] apart: their bounding capsules
/// are, or one's box in the other's box frame misses that box. Conservative: false says nothing.
bool provenApart(const ShapeBounds& a, const fcl::CollisionObjectd& objectA, const ShapeBounds& b,
                 const fcl::CollisionObjectd& objectB, double margin);

}  // namespace sinergia::collision
