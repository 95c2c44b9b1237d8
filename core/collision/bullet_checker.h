#pragma once

#include "core/collision/collision_context.h"

#include <Eigen/Core>
#include <memory>

namespace sinergia::collision {

/// A second collision backend on Bullet's collision world, for cross-checking FCL: the same
/// bodies, shapes and checked pairs as a CollisionWorld. Primitives map to Bullet's own
/// (box, z-cylinder, sphere, z-capsule); meshes to their convex hulls (coarser than FCL's
/// triangle meshes). A pair collides when Bullet reports a contact with distance <= 0;
/// `deepestPenetration` says by how much. One per thread.
class BulletChecker {
public:
    explicit BulletChecker(const CollisionWorld& world);
    ~BulletChecker();
    BulletChecker(const BulletChecker&) = delete;
    BulletChecker& operator=(const BulletChecker&) = delete;

    /// Every colliding checked pair at q (size scene.dofCount()).
    CollisionReport check(const Eigen::VectorXd& q);
    /// The deepest penetration [m] found by the last check (0 when none).
    double deepestPenetration() const { return m_deepest; }
    /// The smallest distance of the last check's pairs when under `nearThreshold` [m]
    /// (negative: penetration), or +infinity.
    double closestDistance() const { return m_closest; }
    void setNearThreshold(double metres) { m_near = metres; }

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    double m_deepest = 0.0;
    double m_closest = 0.0;
    double m_near = 0.0;
};

}  // namespace sinergia::collision
