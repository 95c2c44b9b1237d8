#pragma once

#include "core/scene/scene.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace sinergia::collision {

/// One collision shape of a body, with its offset from the body frame.
struct BodyPart {
    std::shared_ptr<fcl::CollisionGeometry<double>> geometry;          ///< for collision queries
    std::shared_ptr<fcl::CollisionGeometry<double>> distanceGeometry;  ///< for distance (meshes: OBBRSS)
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();          ///< body <- shape
};

/// A rigid body of the collision world: a robot link or a scene obstacle/object.
struct CollisionBody {
    std::string name;   ///< "robot/link" for links, the scene name for obstacles and objects
    int robot = -1;     ///< scene robot index, -1 for the environment
    int link = -1;      ///< link index in that robot's model
    bool moving = false;  ///< its pose depends on some joint
    std::vector<BodyPart> parts;
};

/// Why a pair of bodies is never checked.
enum class ExclusionReason { None, RigidlyConnected, Adjacent, AllowedByScene };
const char* exclusionReasonName(ExclusionReason reason);

/// The constant part of collision checking for one scene: FCL geometry built once, the
/// bodies, and which pairs are checked. Pairs are excluded when their relative pose never
/// changes (same rigid group, including everything fixed to the world), when they are
/// adjacent links of one robot (joined by one movable joint), or when the scene allows
/// them. Shared read-only by every thread; each thread checks through its own
/// CollisionContext.
class CollisionWorld {
public:
    /// @throws InputError when an allowed pair names an unknown body, or a mesh fails to load.
    explicit CollisionWorld(std::shared_ptr<const scene::Scene> scene);
    ~CollisionWorld();

    const scene::Scene& scene() const { return *m_scene; }
    /// Unique in the process: tells per-thread caches which world a context belongs to.
    std::uint64_t id() const { return m_id; }
    std::shared_ptr<const scene::Scene> scenePtr() const { return m_scene; }
    const std::vector<CollisionBody>& bodies() const { return m_bodies; }

    /// Why bodies a and b are not checked (None: they are).
    ExclusionReason exclusion(int a, int b) const { return m_exclusion[a * m_bodies.size() + b]; }
    bool checked(int a, int b) const { return exclusion(a, b) == ExclusionReason::None; }
    /// Number of body pairs that are checked.
    int checkedPairCount() const;

    /// Body index for a link of a robot, or -1 when the link has no collision geometry.
    int bodyOfLink(int robot, int link) const;

private:
    std::shared_ptr<const scene::Scene> m_scene;
    std::uint64_t m_id = 0;
    std::vector<CollisionBody> m_bodies;
    std::vector<ExclusionReason> m_exclusion;
    std::vector<std::vector<int>> m_linkBody;  ///< [robot][link] -> body or -1
};

}  // namespace sinergia::collision
