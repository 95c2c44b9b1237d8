#pragma once

#include "core/collision/collision_world.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sinergia::collision {

/// The result of a full collision check.
struct CollisionReport {
    bool inCollision = false;
    std::vector<std::pair<std::string, std::string>> pairs;  ///< body names of colliding pairs
};

/// The smallest distance between any checked pair of bodies.
struct DistanceReport {
    double distance = 0.0;  ///< [m]; 0 when some pair is in collision
    std::string first, second;
};

/// How a context finds the candidate pairs of a check.
enum class PairSearch {
    PairList,    ///< the checked pairs listed once, each tested by FCL's boxes, hands as clusters
    Broadphase,  ///< FCL's dynamic AABB trees (moving bodies, fixed bodies), rebuilt per check
    /// Tight boxes per shape and a box hierarchy along the kinematic trees (robot -> arm ->
    /// hand -> finger, the scene's bodies apart): whole groups of pairs are skipped at once.
    /// Same answers and colliding pairs as PairList (tests/core/test_collision.cpp).
    Hierarchy,
    /// Hierarchy, or PairList when robot links collide with meshes: a mesh test is costly, and
    /// PairList's order (the last colliding pair and its group first) finds a contact sooner
    /// (bench_collision: BM_DualArmRealMeshes 0.87x with Hierarchy) (default).
    Automatic,
};

/// One thread's collision checker for a CollisionWorld: its own FCL objects (sharing the
/// world's geometry), broadphase structures and forward-kinematics buffers. Not
/// thread-safe; make one per thread. The world must outlive it.
class CollisionContext {
public:
    explicit CollisionContext(const CollisionWorld& world, PairSearch search = PairSearch::Automatic);
    ~CollisionContext();
    CollisionContext(const CollisionContext&) = delete;
    CollisionContext& operator=(const CollisionContext&) = delete;

    const CollisionWorld& world() const { return m_world; }

    /// True when any checked pair collides at configuration q (size scene.dofCount());
    /// stops at the first contact. Counts one check.
    bool inCollision(const Eigen::VectorXd& q);
    /// Every colliding checked pair at q. Counts one check.
    CollisionReport check(const Eigen::VectorXd& q);
    /// Minimum distance over the checked pairs at q.
    DistanceReport minimumDistance(const Eigen::VectorXd& q);

    /// Number of configurations checked since construction or the last reset.
    std::uint64_t checkCount() const { return m_checks; }
    void resetCheckCount() { m_checks = 0; }

    /// World poses of every link of robot r after the last query (world <- link).
    const std::vector<Eigen::Isometry3d>& linkPoses(int robot) const { return m_linkPoses[robot]; }

private:
    struct Impl;
    void update(const Eigen::VectorXd& q);
    CollisionReport collide(const Eigen::VectorXd& q, bool stopAtFirst);
    void collideListed(CollisionReport& report, bool stopAtFirst);
    void collideTree(CollisionReport& report, bool stopAtFirst);

    const CollisionWorld& m_world;
    PairSearch m_search;
    std::unique_ptr<Impl> m_impl;
    std::vector<std::vector<Eigen::Isometry3d>> m_linkPoses;
    std::uint64_t m_checks = 0;
};

}  // namespace sinergia::collision
