#include "core/collision/bullet_checker.h"

#include "core/common/error.h"
#include "core/geometry/mesh_loader.h"
#include "core/model/kinematics.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <limits>

namespace sinergia::collision {
namespace {

btTransform toBullet(const Eigen::Isometry3d& pose)
{
    const Eigen::Matrix3d& r = pose.linear();
    btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
    return btTransform(basis, btVector3(pose.translation().x(), pose.translation().y(), pose.translation().z()));
}

std::unique_ptr<btCollisionShape> makeShape(const geometry::Shape& s)
{
    constexpr double margin = 1e-4;  // Bullet's default 4 cm would round every corner
    switch (s.kind) {
    case geometry::ShapeKind::Box: {
        auto box = std::make_unique<btBoxShape>(btVector3(s.size.x() / 2, s.size.y() / 2, s.size.z() / 2));
        box->setMargin(margin);
        return box;
    }
    case geometry::ShapeKind::Cylinder: {
        auto cylinder = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, s.length / 2));
        cylinder->setMargin(margin);
        return cylinder;
    }
    case geometry::ShapeKind::Sphere: return std::make_unique<btSphereShape>(s.radius);
    case geometry::ShapeKind::Capsule: return std::make_unique<btCapsuleShapeZ>(s.radius, s.length);
    case geometry::ShapeKind::Mesh: {
        auto hull = std::make_unique<btConvexHullShape>();
        for (const auto& v : geometry::loadTriangleMesh(s.meshPath, s.meshScale)->vertices)
            hull->addPoint(btVector3(v.x(), v.y(), v.z()), false);
        hull->recalcLocalAabb();
        hull->setMargin(margin);
        return hull;
    }
    }
    return nullptr;
}

struct PairResult : btCollisionWorld::ContactResultCallback {
    double deepest = 1e9;
    btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int, const btCollisionObjectWrapper*, int,
                             int) override
    {
        deepest = std::min(deepest, double(point.getDistance()));
        return 0;
    }
};

}  // namespace

struct BulletChecker::Impl {
    const CollisionWorld& world;
    btDefaultCollisionConfiguration configuration;
    btCollisionDispatcher dispatcher{&configuration};
    btDbvtBroadphase broadphase;
    btCollisionWorld bullet{&dispatcher, &broadphase, &configuration};
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btCollisionObject>> objects;
    struct Part {
        int body;
        Eigen::Isometry3d offset;
    };
    std::vector<Part> parts;
    std::vector<std::pair<int, int>> pairs;  ///< part indices
    std::vector<std::vector<Eigen::Isometry3d>> linkPoses;

    explicit Impl(const CollisionWorld& w) : world(w) {}
    ~Impl()
    {
        for (auto& o : objects) bullet.removeCollisionObject(o.get());
    }
};

BulletChecker::BulletChecker(const CollisionWorld& world) : m_impl(std::make_unique<Impl>(world))
{
    Impl& d = *m_impl;
    const auto& scene = world.scene();
    d.linkPoses.resize(scene.robots().size());
    // the world's bodies, in its order: each robot's links with collision shapes, then
    // obstacles and objects
    std::vector<const std::vector<geometry::PlacedShape>*> shapesOf;
    for (size_t r = 0; r < scene.robots().size(); ++r)
        for (const auto& link : scene.robots()[r].model->links())
            if (!link.collisions.empty()) shapesOf.push_back(&link.collisions);
    std::vector<std::vector<geometry::PlacedShape>> environment;
    for (const auto* list : {&scene.obstacles(), &scene.objects()})
        for (const auto& body : *list) environment.push_back({body.shape});
    for (const auto& e : environment) shapesOf.push_back(&e);
    if (shapesOf.size() != world.bodies().size()) throw std::logic_error("Bullet checker: bodies differ from the world's");
    for (size_t b = 0; b < shapesOf.size(); ++b) {
        for (const auto& placed : *shapesOf[b]) {
            d.shapes.push_back(makeShape(placed.shape));
            auto object = std::make_unique<btCollisionObject>();
            object->setCollisionShape(d.shapes.back().get());
            d.parts.push_back({int(b), placed.origin});
            d.bullet.addCollisionObject(object.get());
            d.objects.push_back(std::move(object));
        }
    }
    for (size_t a = 0; a < d.parts.size(); ++a)
        for (size_t b = a + 1; b < d.parts.size(); ++b) {
            const int ba = d.parts[a].body, bb = d.parts[b].body;
            if ((world.bodies()[size_t(ba)].moving || world.bodies()[size_t(bb)].moving) && world.checked(ba, bb))
                d.pairs.emplace_back(int(a), int(b));
        }
}

BulletChecker::~BulletChecker() = default;

CollisionReport BulletChecker::check(const Eigen::VectorXd& q)
{
    Impl& d = *m_impl;
    const auto& scene = d.world.scene();
    for (size_t r = 0; r < scene.robots().size(); ++r)
        model::computeLinkPoses(*scene.robots()[r].model, scene.robots()[r].base, q.data() + scene.robots()[r].dofOffset,
                                d.linkPoses[r]);
    for (size_t p = 0; p < d.parts.size(); ++p) {
        const auto& body = d.world.bodies()[size_t(d.parts[p].body)];
        const Eigen::Isometry3d pose = body.robot >= 0 ? d.linkPoses[size_t(body.robot)][size_t(body.link)] * d.parts[p].offset
                                                       : d.parts[p].offset;
        d.objects[p]->setWorldTransform(toBullet(pose));
    }
    d.bullet.updateAabbs();
    CollisionReport report;
    m_deepest = 0.0;
    m_closest = std::numeric_limits<double>::infinity();
    std::vector<std::pair<int, int>> reported;
    for (const auto& [a, b] : d.pairs) {
        PairResult result;
        result.m_closestDistanceThreshold = btScalar(m_near);
        d.bullet.contactPairTest(d.objects[size_t(a)].get(), d.objects[size_t(b)].get(), result);
        m_closest = std::min(m_closest, result.deepest);
        if (result.deepest > 0.0) continue;
        m_deepest = std::max(m_deepest, -result.deepest);
        const std::pair<int, int> bodies{d.parts[size_t(a)].body, d.parts[size_t(b)].body};
        if (std::find(reported.begin(), reported.end(), bodies) != reported.end()) continue;
        reported.push_back(bodies);
        report.inCollision = true;
        report.pairs.emplace_back(d.world.bodies()[size_t(bodies.first)].name, d.world.bodies()[size_t(bodies.second)].name);
    }
    return report;
}

}  // namespace sinergia::collision
