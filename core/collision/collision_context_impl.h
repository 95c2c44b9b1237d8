#pragma once

// Internal to core/collision: the state of a CollisionContext, shared by the file that builds
// and updates it (collision_context.cpp) and the one that searches its pairs
// (collision_context_search.cpp).

#include "core/collision/body_tree.h"
#include "core/collision/collision_context.h"
#include "core/collision/shape_bounds.h"

#include <fcl/fcl.h>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace sinergia::collision {

/// FCL user data of an object: its body and part.
struct ObjectTag {
    int body = -1;
    int part = -1;
};

struct CollisionContext::Impl {
    std::vector<ObjectTag> tags;
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;          ///< collision geometry
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> distanceObjects;  ///< distance geometry
    std::vector<fcl::CollisionObjectd*> moving, fixed, movingDistance, fixedDistance;
    fcl::DynamicAABBTreeCollisionManagerd movingManager, fixedManager;
    fcl::DynamicAABBTreeCollisionManagerd movingDistanceManager, fixedDistanceManager;
    /// Object pairs (indices into `objects`) of the checked body pairs with a moving side,
    /// stored block by block (see Block).
    std::vector<std::pair<int, int>> pairs;
    /// A run of pairs whose one side lies in a cluster (a hand: the bodies below a link where
    /// several branches with collision geometry meet) and whose other side is one object or
    /// another cluster: when the cluster's box misses the other side's, none of them is tested.
    /// Blocks with clusterA < 0 are never skipped.
    struct Block {
        int clusterA = -1, clusterB = -1, object = -1;
        size_t begin = 0, end = 0;
    };
    std::vector<Block> blocks;
    std::vector<std::vector<int>> clusterObjects;  ///< object indices of each cluster
    std::vector<fcl::AABBd> clusterBoxes;
    /// Per object: a capsule. Two capsules are tested by FCL's distance(), which has their
    /// closed form (detail::capsuleCapsuleDistance); its collide() runs GJK on them, and the
    /// fingers' capsule pairs are most of a hand's pairs (bench_collision: the free check with
    /// hands 2.6x the dual arm's with collide(), 1.8x of the check before hands with distance()).
    std::vector<char> capsule;
    /// PairSearch::Hierarchy: the box hierarchy, the body pairs reported by this check
    /// (flags [a * bodies + b] and their list, to clear them), and the leaf tests of the last
    /// contacts, most recent first (tried first by stop-at-first checks).
    std::unique_ptr<BodyTree> tree;
    std::vector<char> reportedFlags;
    std::vector<int> reportedList;
    std::vector<int> recentHits;
    /// Per object: its bounds and the check they were computed for (computed when a pair of
    /// the object passes its box test).
    std::vector<ShapeBounds> bounds;
    std::vector<std::uint64_t> boundsCheck;
    std::uint64_t poses = 0;  ///< the poses of update(), counted from 1
    /// Per robot: its configuration at the last update (empty before the first) and whether
    /// that update moved it; an unmoved robot's links, objects and boxes are not recomputed.
    std::vector<Eigen::VectorXd> robotQ;
    std::vector<char> robotMoved;
};

/// Growth of the tight boxes [m]: pairs closer than this reach the narrow phase, so no
/// narrow-phase tolerance can make the hierarchy miss a contact the listed pairs report.
inline constexpr double kBoxMargin = 1e-5;
/// Pairs of recent contacts a stop-at-first check tries before the hierarchy.
inline constexpr size_t kRecentHits = 8;

}  // namespace sinergia::collision
