#pragma once

#include <fcl/narrowphase/collision_object.h>

#include <vector>

namespace sinergia::collision {

/// An axis-aligned box in the world frame [m], tested inline (FCL's AABB::overlap is not).
struct WorldBox {
    double lo[3] = {0.0, 0.0, 0.0};
    double hi[3] = {0.0, 0.0, 0.0};

    bool overlaps(const WorldBox& other) const
    {
        return lo[0] <= other.hi[0] && other.lo[0] <= hi[0] && lo[1] <= other.hi[1] && other.lo[1] <= hi[1] &&
               lo[2] <= other.hi[2] && other.lo[2] <= hi[2];
    }
};

/// The box of an object at its current transform: for boxes, spheres, cylinders and capsules
/// the tight box of the shape, for OBB meshes the box of their root OBB, grown by `margin` [m], clipped to the box FCL computes
/// (CollisionObject::computeAABB, which bounds the shape's bounding sphere, must have been
/// called); for other geometry FCL's box. Clipping keeps every pair the FCL box rejects
/// rejected; the margin keeps every pair a narrow-phase tolerance could call in contact.
WorldBox tightBox(const fcl::CollisionObjectd& object, double margin);

/// A bounding-box hierarchy over the collision objects of a world that follows the kinematic
/// trees: per robot a node per link subtree with collision geometry (robot -> arm -> wrist ->
/// hand -> finger -> phalanx), the fixed scene bodies under one node, all under a root. The
/// object pairs to check are the leaves of a flattened traversal of node pairs: a test whose
/// boxes miss skips every test beneath it. Built once per context; the boxes change per check.
class BodyTree {
public:
    /// A node pair of the traversal; nodes [0, objectCount) are the objects.
    struct Test {
        int a = -1, b = -1;
        int skip = 0;       ///< the next test when the boxes of a and b miss
        bool leaf = false;  ///< a and b are objects: a pair to check
    };

    /// `objectRobot[o]`, `objectLink[o]`: robot and link of object o (-1, -1 for the scene's
    /// bodies); `parentLink[r][l]`: parent link of link l of robot r (-1 for the root);
    /// `paired[a * n + b]`: objects a and b are a pair to check (symmetric).
    BodyTree(const std::vector<int>& objectRobot, const std::vector<int>& objectLink,
             const std::vector<std::vector<int>>& parentLink, const std::vector<char>& paired);

    int objectCount() const { return m_objectCount; }
    const std::vector<Test>& tests() const { return m_tests; }
    /// Number of object pairs among the leaves (each pair to check exactly once).
    int pairCount() const { return m_pairCount; }

    /// Boxes of every node; the first objectCount() are set by the caller before updateNodes().
    std::vector<WorldBox>& boxes() { return m_boxes; }
    const std::vector<WorldBox>& boxes() const { return m_boxes; }
    /// Node boxes from their children's (children are stored before their parents).
    void updateNodes();

private:
    int addNode(std::vector<int> children);
    int pairedCount(int a, int b) const;
    void emitPair(int a, int b);
    void emitSelf(int node);

    int m_objectCount = 0;
    int m_pairCount = 0;
    std::vector<std::vector<int>> m_children;   ///< per node (empty for objects)
    std::vector<std::vector<int>> m_objectsOf;  ///< per node: the objects beneath it
    std::vector<char> m_paired;
    std::vector<Test> m_tests;
    std::vector<WorldBox> m_boxes;
};

}  // namespace sinergia::collision
