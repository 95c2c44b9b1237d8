#include "core/collision/collision_context.h"

#include "core/collision/collision_context_impl.h"
#include "core/model/kinematics.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cassert>
#include <limits>
#include <map>
#include <tuple>

namespace sinergia::collision {

namespace {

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
