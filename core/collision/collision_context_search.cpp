// The pair searches of a CollisionContext: the listed pairs (PairSearch::PairList) and the box
// hierarchy (PairSearch::Hierarchy); the broadphase search is FCL's managers (collision_context.cpp).

#include "core/collision/collision_context_impl.h"

#include <algorithm>
#include <limits>

namespace sinergia::collision {

void CollisionContext::collideListed(CollisionReport& report, bool stopAtFirst)
{
    const auto& bodies = m_world.bodies();
    fcl::CollisionRequestd request;
    const fcl::DistanceRequestd distanceRequest;  // no nearest points: the distance alone
    std::vector<std::pair<int, int>> reported;  // body pairs, each reported once
    auto& pairs = m_impl->pairs;
    auto& blocks = m_impl->blocks;
    for (size_t c = 0; c < m_impl->clusterObjects.size(); ++c) {
        const auto& members = m_impl->clusterObjects[c];
        fcl::AABBd box = m_impl->objects[size_t(members.front())]->getAABB();
        for (size_t i = 1; i < members.size(); ++i) box += m_impl->objects[size_t(members[i])]->getAABB();
        m_impl->clusterBoxes[c] = box;
    }
    for (size_t bi = 0; bi < blocks.size(); ++bi) {
        const Impl::Block& block = blocks[bi];
        if (block.clusterA >= 0) {
            const fcl::AABBd& other = block.clusterB >= 0 ? m_impl->clusterBoxes[size_t(block.clusterB)]
                                                          : m_impl->objects[size_t(block.object)]->getAABB();
            if (!m_impl->clusterBoxes[size_t(block.clusterA)].overlap(other)) continue;
        }
        for (size_t k = block.begin; k < block.end; ++k) {
            const auto [a, b] = pairs[k];
            const fcl::CollisionObjectd& oa = *m_impl->objects[size_t(a)];
            const fcl::CollisionObjectd& ob = *m_impl->objects[size_t(b)];
            if (!oa.getAABB().overlap(ob.getAABB())) continue;
            const int ba = m_impl->tags[size_t(a)].body, bb = m_impl->tags[size_t(b)].body;
            if (std::find(reported.begin(), reported.end(), std::pair{ba, bb}) != reported.end()) continue;
            if (m_impl->capsule[size_t(a)] && m_impl->capsule[size_t(b)]) {
                fcl::DistanceResultd distance;
                fcl::distance(&oa, &ob, distanceRequest, distance);
                if (distance.min_distance > 0.0) continue;
            } else {
                fcl::CollisionResultd result;
                fcl::collide(&oa, &ob, request, result);
                if (!result.isCollision()) continue;
            }
            report.inCollision = true;
            report.pairs.emplace_back(bodies[size_t(ba)].name, bodies[size_t(bb)].name);
            if (stopAtFirst) {
                // the pair that collided (and its block) is tried first next time: configurations a
                // planner checks in a row tend to hit the same obstacle (results do not depend on the order)
                std::rotate(pairs.begin() + long(block.begin), pairs.begin() + long(k), pairs.begin() + long(k) + 1);
                std::rotate(blocks.begin(), blocks.begin() + long(bi), blocks.begin() + long(bi) + 1);
                return;
            }
            reported.emplace_back(ba, bb);
        }
    }
}

void CollisionContext::collideTree(CollisionReport& report, bool stopAtFirst)
{
    const auto& bodies = m_world.bodies();
    const size_t bodyCount = bodies.size();
    const fcl::CollisionRequestd request;
    const fcl::DistanceRequestd distanceRequest;  // no nearest points: the distance alone
    const auto& tests = m_impl->tree->tests();
    const auto& boxes = m_impl->tree->boxes();
    // bounds at the poses of this check
    auto bounds = [&](int o) -> const ShapeBounds& {
        if (m_impl->boundsCheck[size_t(o)] != m_impl->poses) {
            m_impl->bounds[size_t(o)] = shapeBounds(*m_impl->objects[size_t(o)]);
            m_impl->boundsCheck[size_t(o)] = m_impl->poses;
        }
        return m_impl->bounds[size_t(o)];
    };
    // the same narrow phase as collideListed, objects in the same order, after the cheap
    // proofs that the pair is apart
    auto contact = [&](int a, int b) {
        const fcl::CollisionObjectd& oa = *m_impl->objects[size_t(a)];
        const fcl::CollisionObjectd& ob = *m_impl->objects[size_t(b)];
        if (provenApart(bounds(a), oa, bounds(b), ob, kBoxMargin)) return false;
        if (m_impl->capsule[size_t(a)] && m_impl->capsule[size_t(b)]) {
            fcl::DistanceResultd distance;
            fcl::distance(&oa, &ob, distanceRequest, distance);
            return distance.min_distance <= 0.0;
        }
        fcl::CollisionResultd result;
        fcl::collide(&oa, &ob, request, result);
        return result.isCollision();
    };
    auto record = [&](int a, int b) {
        report.inCollision = true;
        report.pairs.emplace_back(bodies[size_t(m_impl->tags[size_t(a)].body)].name, bodies[size_t(m_impl->tags[size_t(b)].body)].name);
    };
    // the pairs of the last contacts first: configurations a planner checks in a row tend to
    // hit the same obstacle (results do not depend on the order)
    auto& recent = m_impl->recentHits;
    auto remember = [&](size_t at, int leaf) {
        recent.erase(recent.begin() + long(std::min(at, recent.size() - 1)));
        recent.insert(recent.begin(), leaf);
    };
    if (stopAtFirst) {
        for (size_t k = 0; k < recent.size(); ++k) {
            const BodyTree::Test& test = tests[size_t(recent[k])];
            const int a = std::min(test.a, test.b), b = std::max(test.a, test.b);
            if (boxes[size_t(a)].overlaps(boxes[size_t(b)]) && contact(a, b)) {
                record(a, b);
                remember(k, recent[k]);
                return;
            }
        }
    }
    for (size_t i = 0; i < tests.size();) {
        const BodyTree::Test& test = tests[i];
        if (!boxes[size_t(test.a)].overlaps(boxes[size_t(test.b)])) {
            i = size_t(test.skip);
            continue;
        }
        ++i;
        if (!test.leaf) continue;
        const int a = std::min(test.a, test.b), b = std::max(test.a, test.b);
        const int pair = m_impl->tags[size_t(a)].body * int(bodyCount) + m_impl->tags[size_t(b)].body;
        if (m_impl->reportedFlags[size_t(pair)]) continue;  // several parts of one pair: reported once
        if (!contact(a, b)) continue;
        record(a, b);
        if (stopAtFirst) {
            if (recent.size() < kRecentHits) recent.push_back(int(i) - 1);
            remember(recent.size() - 1, int(i) - 1);
            return;
        }
        m_impl->reportedFlags[size_t(pair)] = 1;
        m_impl->reportedList.push_back(pair);
    }
    for (int pair : m_impl->reportedList) m_impl->reportedFlags[size_t(pair)] = 0;
    m_impl->reportedList.clear();
}

}  // namespace sinergia::collision
