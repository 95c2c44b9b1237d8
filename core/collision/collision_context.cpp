#include "core/collision/collision_context.h"

#include "core/collision/body_tree.h"
#include "core/collision/shape_bounds.h"
#include "core/model/kinematics.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cassert>
#include <limits>
#include <map>
#include <tuple>

namespace sinergia::collision {

namespace {

/// FCL user data of an object: its body and part.
struct ObjectTag {
    int body = -1;
    int part = -1;
};

struct CollideData {
    const CollisionWorld* world = nullptr;
    bool stopAtFirst = true;
    CollisionReport* report = nullptr;
    fcl::CollisionRequestd request;
};

struct DistanceData {
    const CollisionWorld* world = nullptr;
    DistanceReport* report = nullptr;
};

bool collideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* raw)
{
    auto* data = static_cast<CollideData*>(raw);
    const auto* t1 = static_cast<const ObjectTag*>(o1->getUserData());
    const auto* t2 = static_cast<const ObjectTag*>(o2->getUserData());
    if (!data->world->checked(t1->body, t2->body)) return false;
    // several parts of one pair: report the pair once
    if (!data->stopAtFirst) {
        const auto& n1 = data->world->bodies()[t1->body].name;
        const auto& n2 = data->world->bodies()[t2->body].name;
        for (const auto& [a, b] : data->report->pairs)
            if ((a == n1 && b == n2) || (a == n2 && b == n1)) return false;
    }
    fcl::CollisionResultd result;
    fcl::collide(o1, o2, data->request, result);
    if (!result.isCollision()) return false;
    data->report->inCollision = true;
    data->report->pairs.emplace_back(data->world->bodies()[t1->body].name, data->world->bodies()[t2->body].name);
    return data->stopAtFirst;
}

bool distanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* raw, double& best)
{
    auto* data = static_cast<DistanceData*>(raw);
    const auto* t1 = static_cast<const ObjectTag*>(o1->getUserData());
    const auto* t2 = static_cast<const ObjectTag*>(o2->getUserData());
    if (!data->world->checked(t1->body, t2->body)) return false;
    // FCL's own GJK with a tight tolerance: libccd's default leaves errors of ~1e-4 m on
    // cylinders, and they depended on the order of queries
    fcl::DistanceRequestd request;
    request.gjk_solver_type = fcl::GST_INDEP;
    request.distance_tolerance = 1e-9;
    fcl::DistanceResultd result;
    // the report holds the running minimum of every query of this check (FCL's `best`
    // starts afresh with each manager query)
    best = std::min(best, data->report->distance);
    fcl::distance(o1, o2, request, result);
    const double d = std::max(0.0, result.min_distance);
    if (d < data->report->distance) {
        best = d;
        data->report->distance = d;
        data->report->first = data->world->bodies()[t1->body].name;
        data->report->second = data->world->bodies()[t2->body].name;
    }
    return best <= 0.0;
}

}  // namespace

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

namespace {
/// Growth of the tight boxes [m]: pairs closer than this reach the narrow phase, so no
/// narrow-phase tolerance can make the hierarchy miss a contact the listed pairs report.
constexpr double kBoxMargin = 1e-5;
/// Pairs of recent contacts a stop-at-first check tries before the hierarchy.
constexpr size_t kRecentHits = 8;
}  // namespace

namespace {

/// Per link of a model: the cluster root it lies under (the topmost link from which two or more
/// child branches carry collision geometry), or -1.
std::vector<int> clusterRoots(const model::RobotModel& model)
{
    const auto& links = model.links();
    const auto& joints = model.joints();
    std::vector<int> carries(links.size(), 0);  // the subtree has collision geometry
    std::vector<int> branches(links.size(), 0);  // child subtrees that do
    for (size_t i = links.size(); i-- > 0;) {
        carries[i] = carries[i] || !links[i].collisions.empty();
        if (i == 0) break;
        const int parent = joints[size_t(links[i].parentJoint)].parentLink;
        if (carries[i]) carries[size_t(parent)] = 1, ++branches[size_t(parent)];
    }
    std::vector<int> root(links.size(), -1);
    for (size_t i = 0; i < links.size(); ++i) {
        const int parent = i == 0 ? -1 : joints[size_t(links[i].parentJoint)].parentLink;
        if (parent >= 0 && root[size_t(parent)] >= 0) root[i] = root[size_t(parent)];
        else if (branches[i] >= 2) root[i] = int(i);
    }
    return root;
}

}  // namespace

namespace {

/// The search PairSearch::Automatic stands for in this world.
PairSearch resolveSearch(const CollisionWorld& world, PairSearch search)
{
    if (search != PairSearch::Automatic) return search;
    for (const auto& robot : world.scene().robots())
        for (const auto& link : robot.model->links())
            for (const auto& shape : link.collisions)
                if (shape.shape.kind == geometry::ShapeKind::Mesh) return PairSearch::PairList;
    return PairSearch::Hierarchy;
}

}  // namespace

CollisionContext::CollisionContext(const CollisionWorld& world, PairSearch search)
    : m_world(world), m_search(resolveSearch(world, search)), m_impl(std::make_unique<Impl>())
{
    const auto& bodies = world.bodies();
    size_t partCount = 0;
    for (const auto& body : bodies) partCount += body.parts.size();
    m_impl->tags.reserve(partCount);  // tags are pointed to: no reallocation
    m_linkPoses.resize(world.scene().robots().size());

    // static poses: obstacles in the world, robot links fixed to their base
    const auto& robots = world.scene().robots();
    for (size_t r = 0; r < robots.size(); ++r) {
        Eigen::VectorXd zero = Eigen::VectorXd::Zero(robots[r].model->dofCount());
        model::computeLinkPoses(*robots[r].model, robots[r].base, zero.data(), m_linkPoses[r]);
    }
    for (size_t b = 0; b < bodies.size(); ++b) {
        const auto& body = bodies[b];
        const Eigen::Isometry3d bodyPose = body.robot >= 0 ? m_linkPoses[body.robot][body.link] : Eigen::Isometry3d::Identity();
        for (size_t p = 0; p < body.parts.size(); ++p) {
            m_impl->tags.push_back({static_cast<int>(b), static_cast<int>(p)});
            for (bool distance : {false, true}) {
                const auto& geometry = distance ? body.parts[p].distanceGeometry : body.parts[p].geometry;
                auto object = std::make_unique<fcl::CollisionObjectd>(geometry, bodyPose * body.parts[p].offset);
                object->setUserData(&m_impl->tags.back());
                object->computeAABB();
                auto& list = distance ? (body.moving ? m_impl->movingDistance : m_impl->fixedDistance)
                                      : (body.moving ? m_impl->moving : m_impl->fixed);
                list.push_back(object.get());
                (distance ? m_impl->distanceObjects : m_impl->objects).push_back(std::move(object));
            }
        }
    }
    // every part pair of every checked body pair that can move relative to each other
    for (size_t a = 0; a < m_impl->objects.size(); ++a)
        for (size_t b = a + 1; b < m_impl->objects.size(); ++b) {
            const auto& ta = m_impl->tags[a];
            const auto& tb = m_impl->tags[b];
            if ((bodies[size_t(ta.body)].moving || bodies[size_t(tb.body)].moving) && world.checked(ta.body, tb.body))
                m_impl->pairs.emplace_back(int(a), int(b));
        }
    for (const auto& object : m_impl->objects)
        m_impl->capsule.push_back(object->collisionGeometry()->getNodeType() == fcl::GEOM_CAPSULE);
    // clusters (the hands) and the pairs in blocks by (cluster, other side)
    std::vector<int> objectCluster(m_impl->objects.size(), -1);
    {
        std::map<std::pair<int, int>, int> clusterOf;  // (robot, root link) -> cluster
        std::vector<std::vector<int>> roots;
        for (const auto& robot : robots) roots.push_back(clusterRoots(*robot.model));
        for (size_t o = 0; o < m_impl->objects.size(); ++o) {
            const auto& body = bodies[size_t(m_impl->tags[o].body)];
            if (body.robot < 0 || !body.moving) continue;
            const int root = roots[size_t(body.robot)][size_t(body.link)];
            if (root < 0) continue;
            auto [at, added] = clusterOf.try_emplace({body.robot, root}, int(m_impl->clusterObjects.size()));
            if (added) m_impl->clusterObjects.emplace_back();
            m_impl->clusterObjects[size_t(at->second)].push_back(int(o));
            objectCluster[o] = at->second;
        }
        m_impl->clusterBoxes.resize(m_impl->clusterObjects.size());
    }
    std::map<std::tuple<int, int, int>, std::vector<std::pair<int, int>>> grouped;
    std::vector<std::tuple<int, int, int>> order;
    for (const auto& [a, b] : m_impl->pairs) {
        const int ca = objectCluster[size_t(a)], cb = objectCluster[size_t(b)];
        std::tuple<int, int, int> key{-1, -1, -1};
        if (ca != cb && ca >= 0 && cb >= 0) key = {std::min(ca, cb), std::max(ca, cb), -1};
        else if (ca != cb) key = ca >= 0 ? std::tuple{ca, -1, b} : std::tuple{cb, -1, a};
        auto& list = grouped[key];
        if (list.empty()) order.push_back(key);
        list.emplace_back(a, b);
    }
    m_impl->pairs.clear();
    for (const auto& key : order) {
        Impl::Block block;
        std::tie(block.clusterA, block.clusterB, block.object) = key;
        block.begin = m_impl->pairs.size();
        for (const auto& pair : grouped[key]) m_impl->pairs.push_back(pair);
        block.end = m_impl->pairs.size();
        m_impl->blocks.push_back(block);
    }
    if (m_search == PairSearch::Hierarchy) {
        const size_t n = m_impl->objects.size();
        std::vector<int> objectRobot, objectLink;
        for (const auto& tag : m_impl->tags) {
            objectRobot.push_back(bodies[size_t(tag.body)].robot);
            objectLink.push_back(bodies[size_t(tag.body)].link);
        }
        std::vector<std::vector<int>> parentLink;
        for (const auto& robot : robots) {
            const auto& links = robot.model->links();
            parentLink.emplace_back(links.size(), -1);
            for (size_t l = 1; l < links.size(); ++l)
                parentLink.back()[l] = robot.model->joints()[size_t(links[l].parentJoint)].parentLink;
        }
        std::vector<char> paired(n * n, 0);
        for (const auto& [a, b] : m_impl->pairs) paired[size_t(a) * n + size_t(b)] = paired[size_t(b) * n + size_t(a)] = 1;
        m_impl->tree = std::make_unique<BodyTree>(objectRobot, objectLink, parentLink, paired);
        assert(m_impl->tree->pairCount() == int(m_impl->pairs.size()));
        for (size_t o = 0; o < n; ++o) m_impl->tree->boxes()[o] = tightBox(*m_impl->objects[o], kBoxMargin);
        m_impl->tree->updateNodes();
        m_impl->reportedFlags.assign(bodies.size() * bodies.size(), 0);
        m_impl->bounds.resize(n);
        m_impl->boundsCheck.assign(n, 0);
    }
    m_impl->movingManager.registerObjects(m_impl->moving);
    m_impl->fixedManager.registerObjects(m_impl->fixed);
    m_impl->movingDistanceManager.registerObjects(m_impl->movingDistance);
    m_impl->fixedDistanceManager.registerObjects(m_impl->fixedDistance);
    m_impl->movingManager.setup();
    m_impl->fixedManager.setup();
    m_impl->movingDistanceManager.setup();
    m_impl->fixedDistanceManager.setup();
}

CollisionContext::~CollisionContext() = default;

void CollisionContext::update(const Eigen::VectorXd& q)
{
    assert(q.size() == m_world.scene().dofCount());
    const auto& robots = m_world.scene().robots();
    auto& moved = m_impl->robotMoved;
    moved.resize(robots.size());
    m_impl->robotQ.resize(robots.size());
    for (size_t r = 0; r < robots.size(); ++r) {
        const Eigen::Map<const Eigen::VectorXd> qr(q.data() + robots[r].dofOffset, robots[r].model->dofCount());
        auto& last = m_impl->robotQ[r];
        moved[r] = last.size() != qr.size() || !std::equal(qr.begin(), qr.end(), last.begin());
        if (!moved[r]) continue;
        model::computeLinkPoses(*robots[r].model, robots[r].base, qr.data(), m_linkPoses[r]);
        last = qr;
    }
    const auto& bodies = m_world.bodies();
    auto place = [&](const std::vector<fcl::CollisionObjectd*>& objects) {
        for (auto* object : objects) {
            const auto* tag = static_cast<const ObjectTag*>(object->getUserData());
            const auto& body = bodies[tag->body];
            if (!moved[size_t(body.robot)]) continue;
            object->setTransform(m_linkPoses[body.robot][body.link] * body.parts[tag->part].offset);
            object->computeAABB();
        }
    };
    place(m_impl->moving);
    if (m_search == PairSearch::Broadphase) m_impl->movingManager.update();
    if (m_search == PairSearch::Hierarchy) {
        ++m_impl->poses;
        auto& boxes = m_impl->tree->boxes();
        for (size_t o = 0; o < m_impl->objects.size(); ++o) {
            const auto& body = bodies[size_t(m_impl->tags[o].body)];
            if (body.moving && moved[size_t(body.robot)]) boxes[o] = tightBox(*m_impl->objects[o], kBoxMargin);
        }
        m_impl->tree->updateNodes();
    }
}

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

CollisionReport CollisionContext::collide(const Eigen::VectorXd& q, bool stopAtFirst)
{
    ++m_checks;
    update(q);
    CollisionReport report;
    CollideData data;
    data.world = &m_world;
    data.report = &report;
    data.stopAtFirst = stopAtFirst;
    if (m_search == PairSearch::PairList) {
        collideListed(report, stopAtFirst);
        return report;
    }
    if (m_search == PairSearch::Hierarchy) {
        collideTree(report, stopAtFirst);
        return report;
    }
    // moving bodies among themselves, then against everything fixed
    m_impl->movingManager.collide(&data, collideCallback);
    if (!(stopAtFirst && report.inCollision)) m_impl->movingManager.collide(&m_impl->fixedManager, &data, collideCallback);
    return report;
}

bool CollisionContext::inCollision(const Eigen::VectorXd& q)
{
    return collide(q, true).inCollision;
}

CollisionReport CollisionContext::check(const Eigen::VectorXd& q)
{
    return collide(q, false);
}

DistanceReport CollisionContext::minimumDistance(const Eigen::VectorXd& q)
{
    CollisionReport collisions = check(q);
    DistanceReport report;
    if (collisions.inCollision) {
        report.distance = 0.0;
        report.first = collisions.pairs.front().first;
        report.second = collisions.pairs.front().second;
        return report;
    }
    const auto& bodies = m_world.bodies();
    for (auto* object : m_impl->movingDistance) {
        const auto* tag = static_cast<const ObjectTag*>(object->getUserData());
        const auto& body = bodies[tag->body];
        object->setTransform(m_linkPoses[body.robot][body.link] * body.parts[tag->part].offset);
        object->computeAABB();
    }
    m_impl->movingDistanceManager.update();
    report.distance = std::numeric_limits<double>::infinity();
    DistanceData data;
    data.world = &m_world;
    data.report = &report;
    m_impl->movingDistanceManager.distance(&data, distanceCallback);
    m_impl->movingDistanceManager.distance(&m_impl->fixedDistanceManager, &data, distanceCallback);
    return report;
}

}  // namespace sinergia::collision
