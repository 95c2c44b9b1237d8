#include "core/collision/body_tree.h"

#include "core/collision/shape_bounds.h"

#include <fcl/geometry/bvh/BVH_model.h>

#include <algorithm>
#include <cassert>

namespace sinergia::collision {

WorldBox tightBox(const fcl::CollisionObjectd& object, double margin)
{
    const fcl::AABBd& fclBox = object.getAABB();
    const fcl::CollisionGeometryd& geometry = *object.collisionGeometry();
    const fcl::Matrix3d& R = object.getRotation();
    fcl::Vector3d t = object.getTranslation();
    double half[3];
    if (geometry.getNodeType() == fcl::BV_OBB) {
        // a mesh: the box of the oriented box at the root of its hierarchy
        const fcl::OBBd& root = static_cast<const fcl::BVHModel<fcl::OBBd>&>(geometry).getBV(0).bv;
        const fcl::Matrix3d axes = R * root.axis;
        t += R * root.To;
        for (int i = 0; i < 3; ++i)
            half[i] = std::abs(axes(i, 0)) * root.extent[0] + std::abs(axes(i, 1)) * root.extent[1] + std::abs(axes(i, 2)) * root.extent[2];
    } else if (!shapeHalfExtents(geometry, R, half)) {
        WorldBox box;
        for (int i = 0; i < 3; ++i) box.lo[i] = fclBox.min_[i], box.hi[i] = fclBox.max_[i];
        return box;
    }
    WorldBox box;
    for (int i = 0; i < 3; ++i) {
        box.lo[i] = std::max(t[i] - half[i] - margin, fclBox.min_[i]);
        box.hi[i] = std::min(t[i] + half[i] + margin, fclBox.max_[i]);
    }
    return box;
}

BodyTree::BodyTree(const std::vector<int>& objectRobot, const std::vector<int>& objectLink,
                   const std::vector<std::vector<int>>& parentLink, const std::vector<char>& paired)
    : m_objectCount(int(objectRobot.size())), m_paired(paired)
{
    assert(objectLink.size() == objectRobot.size() && paired.size() == objectRobot.size() * objectRobot.size());
    const int n = m_objectCount;
    m_children.resize(size_t(n));
    for (int o = 0; o < n; ++o) m_objectsOf.push_back({o});
    // per robot: a node per link subtree, children (stored after their parent link) first
    std::vector<int> roots;
    for (size_t r = 0; r < parentLink.size(); ++r) {
        const size_t links = parentLink[r].size();
        std::vector<std::vector<int>> members(links);
        for (int o = 0; o < n; ++o)
            if (objectRobot[size_t(o)] == int(r)) members[size_t(objectLink[size_t(o)])].push_back(o);
        for (size_t l = links; l-- > 0;) {
            int subtree = -1;
            if (members[l].size() == 1) subtree = members[l].front();
            else if (members[l].size() > 1) subtree = addNode(members[l]);
            const int parent = parentLink[r][l];
            if (subtree < 0) continue;
            if (parent < 0) roots.push_back(subtree);
            else members[size_t(parent)].push_back(subtree);
        }
    }
    // the scene's bodies (and any object of no robot) under one node
    std::vector<int> scene;
    for (int o = 0; o < n; ++o)
        if (objectRobot[size_t(o)] < 0) scene.push_back(o);
    if (scene.size() == 1) roots.push_back(scene.front());
    else if (scene.size() > 1) roots.push_back(addNode(scene));
    if (roots.size() == 1) emitSelf(roots.front());
    else if (roots.size() > 1) emitSelf(addNode(roots));
    m_boxes.resize(m_children.size());
}

int BodyTree::addNode(std::vector<int> children)
{
    std::vector<int> objects;
    for (int child : children) objects.insert(objects.end(), m_objectsOf[size_t(child)].begin(), m_objectsOf[size_t(child)].end());
    m_children.push_back(std::move(children));
    m_objectsOf.push_back(std::move(objects));
    return int(m_children.size()) - 1;
}

int BodyTree::pairedCount(int a, int b) const
{
    int count = 0;
    const size_t n = size_t(m_objectCount);
    for (int oa : m_objectsOf[size_t(a)])
        for (int ob : m_objectsOf[size_t(b)]) count += m_paired[size_t(oa) * n + size_t(ob)];
    return count;
}

void BodyTree::emitPair(int a, int b)
{
    if (pairedCount(a, b) == 0) return;
    const size_t at = m_tests.size();
    m_tests.push_back({a, b, 0, a < m_objectCount && b < m_objectCount});
    if (m_tests[at].leaf) {
        ++m_pairCount;
    } else {
        // descend into the side with more objects
        const bool splitA = m_objectsOf[size_t(a)].size() >= m_objectsOf[size_t(b)].size();
        const int split = splitA ? a : b, other = splitA ? b : a;
        for (int child : m_children[size_t(split)]) emitPair(child, other);
    }
    m_tests[at].skip = int(m_tests.size());
}

void BodyTree::emitSelf(int node)
{
    const auto& children = m_children[size_t(node)];
    for (size_t i = 0; i < children.size(); ++i)
        for (size_t j = i + 1; j < children.size(); ++j) emitPair(children[i], children[j]);
    for (int child : children) emitSelf(child);
}

void BodyTree::updateNodes()
{
    for (size_t node = size_t(m_objectCount); node < m_children.size(); ++node) {
        const auto& children = m_children[node];
        WorldBox box = m_boxes[size_t(children.front())];
        for (size_t i = 1; i < children.size(); ++i) {
            const WorldBox& child = m_boxes[size_t(children[i])];
            for (int k = 0; k < 3; ++k) box.lo[k] = std::min(box.lo[k], child.lo[k]), box.hi[k] = std::max(box.hi[k], child.hi[k]);
        }
        m_boxes[node] = box;
    }
}

}  // namespace sinergia::collision
