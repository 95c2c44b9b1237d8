#include "core/collision/collision_context.h"

#include "core/model/kinematics.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cassert>
#include <limits>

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
    /// Object pairs (indices into `objects`) of the checked body pairs with a moving side.
    std::vector<std::pair<int, int>> pairs;
};

CollisionContext::CollisionContext(const CollisionWorld& world, PairSearch search)
    : m_world(world), m_search(search), m_impl(std::make_unique<Impl>())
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
    for (size_t r = 0; r < robots.size(); ++r)
        model::computeLinkPoses(*robots[r].model, robots[r].base, q.data() + robots[r].dofOffset, m_linkPoses[r]);
    const auto& bodies = m_world.bodies();
    auto place = [&](const std::vector<fcl::CollisionObjectd*>& objects) {
        for (auto* object : objects) {
            const auto* tag = static_cast<const ObjectTag*>(object->getUserData());
            const auto& body = bodies[tag->body];
            object->setTransform(m_linkPoses[body.robot][body.link] * body.parts[tag->part].offset);
            object->computeAABB();
        }
    };
    place(m_impl->moving);
    if (m_search == PairSearch::Broadphase) m_impl->movingManager.update();
}

void CollisionContext::collideListed(CollisionReport& report, bool stopAtFirst)
{
    const auto& bodies = m_world.bodies();
    fcl::CollisionRequestd request;
    std::vector<std::pair<int, int>> reported;  // body pairs, each reported once
    auto& pairs = m_impl->pairs;
    for (size_t k = 0; k < pairs.size(); ++k) {
        const auto [a, b] = pairs[k];
        const fcl::CollisionObjectd& oa = *m_impl->objects[size_t(a)];
        const fcl::CollisionObjectd& ob = *m_impl->objects[size_t(b)];
        if (!oa.getAABB().overlap(ob.getAABB())) continue;
        const int ba = m_impl->tags[size_t(a)].body, bb = m_impl->tags[size_t(b)].body;
        if (std::find(reported.begin(), reported.end(), std::pair{ba, bb}) != reported.end()) continue;
        fcl::CollisionResultd result;
        fcl::collide(&oa, &ob, request, result);
        if (!result.isCollision()) continue;
        report.inCollision = true;
        report.pairs.emplace_back(bodies[size_t(ba)].name, bodies[size_t(bb)].name);
        if (stopAtFirst) {
            // the pair that collided is tried first next time: configurations a planner checks
            // in a row tend to hit the same obstacle (results do not depend on the order)
            std::rotate(pairs.begin(), pairs.begin() + long(k), pairs.begin() + long(k) + 1);
            return;
        }
        reported.emplace_back(ba, bb);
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
