#include "core/sim/execution_check.h"

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/model/kinematics.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>
#include <memory>

namespace sinergia::sim {
namespace {

constexpr double kPhysicsStep = 0.008;            ///< [s] at most (125 Hz, the exports' default period)
constexpr long long kMaxPhysicsSteps = 2'000'000;  ///< over the trajectory and the settling
constexpr double kLimitTolerance = 1e-6;          ///< [rad] as the scene reader's

btTransform toBullet(const Eigen::Isometry3d& pose)
{
    const Eigen::Matrix3d& r = pose.linear();
    return btTransform(btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                       btVector3(pose.translation().x(), pose.translation().y(), pose.translation().z()));
}

std::unique_ptr<btCollisionShape> primitive(const geometry::Shape& s)
{
    std::unique_ptr<btCollisionShape> shape;
    switch (s.kind) {
    case geometry::ShapeKind::Box: shape = std::make_unique<btBoxShape>(btVector3(s.size.x() / 2, s.size.y() / 2, s.size.z() / 2)); break;
    case geometry::ShapeKind::Cylinder: shape = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, s.length / 2)); break;
    case geometry::ShapeKind::Sphere: shape = std::make_unique<btSphereShape>(s.radius); break;
    case geometry::ShapeKind::Capsule: shape = std::make_unique<btCapsuleShapeZ>(s.radius, s.length); break;
    case geometry::ShapeKind::Mesh:
        throw InputError(s.meshPath, 0, "", "the execution check handles primitive shapes only (mesh bodies are not simulated)");
    }
    if (s.kind == geometry::ShapeKind::Box || s.kind == geometry::ShapeKind::Cylinder) shape->setMargin(0.001);
    return shape;
}

struct Deepest : btCollisionWorld::ContactResultCallback {
    double depth = 0.0;
    btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int, const btCollisionObjectWrapper*, int,
                             int) override
    {
        depth = std::max(depth, -double(point.getDistance()));
        return 0;
    }
};

}  // namespace

ExecutionReport checkExecution(const collision::CollisionWorld& world, const trajectory::Trajectory& trajectory,
                               const ExecutionOptions& options)
{
    const auto& scene = world.scene();
    if (trajectory.jointNames != scene.jointNames()) throw InputError("", 0, "joint_names", "the trajectory's joints are not the scene's");
    if (trajectory.times.size() < 2) throw InputError("", 0, "time_from_start", "a trajectory of at least 2 samples is needed");
    // the physics runs at a fixed step over the trajectory's own times, the links driven to its
    // positions interpolated between the samples: sparse or irregular samples are replayed as
    // long as they last, and what happens between two samples is seen
    std::vector<double> intervals;
    for (size_t i = 1; i < trajectory.times.size(); ++i) intervals.push_back(trajectory.times[i] - trajectory.times[i - 1]);
    if (!(*std::min_element(intervals.begin(), intervals.end()) >= limits::kMinTrajectoryPeriod * (1.0 - 1e-6)))
        throw InputError("", 0, "time_from_start", "times must increase by at least 1e-4 s");
    // the samples' own period (a short last step does not set it)
    std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
    const double step = std::min(kPhysicsStep, intervals[intervals.size() / 2]);
    const double duration = trajectory.duration();
    if (!(duration / step + options.settleSeconds / step <= double(kMaxPhysicsSteps)))
        throw InputError("", 0, "time_from_start",
                         "more than " + std::to_string(kMaxPhysicsSteps) + " physics steps of " + formatNumber(step) + " s (the limit)");

    // the Bullet world and what it holds; the bodies leave the world before anything is freed,
    // also when a shape cannot be built halfway
    struct PhysicsWorld {
        btDefaultCollisionConfiguration configuration;
        btCollisionDispatcher dispatcher{&configuration};
        btDbvtBroadphase broadphase;
        btSequentialImpulseConstraintSolver solver;
        btDiscreteDynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &configuration};
        std::vector<std::unique_ptr<btCollisionShape>> shapes;
        std::vector<std::unique_ptr<btCompoundShape>> compounds;
        std::vector<std::unique_ptr<btDefaultMotionState>> states;
        std::vector<std::unique_ptr<btRigidBody>> bodies;
        ~PhysicsWorld()
        {
            for (auto& b : bodies)
                if (b && b->isInWorld()) dynamics.removeRigidBody(b.get());
        }
    } physics;
    physics.bodies.resize(world.bodies().size());
    auto& dispatcher = physics.dispatcher;
    auto& dynamics = physics.dynamics;
    auto& shapes = physics.shapes;
    auto& compounds = physics.compounds;
    auto& states = physics.states;
    auto& bodies = physics.bodies;
    dynamics.setGravity(btVector3(0, 0, -9.81));
    std::vector<Eigen::Vector3d> startPositions(world.bodies().size());

    // one compound body per collision body: links kinematic, obstacles static, objects dynamic
    std::vector<std::vector<Eigen::Isometry3d>> poses(scene.robots().size());
    for (size_t r = 0; r < scene.robots().size(); ++r)
        model::computeLinkPoses(*scene.robots()[r].model, scene.robots()[r].base,
                                trajectory.positions.front().data() + scene.robots()[r].dofOffset, poses[r]);
    size_t objectIndex = 0;
    for (size_t b = 0; b < world.bodies().size(); ++b) {
        const auto& body = world.bodies()[b];
        auto compound = std::make_unique<btCompoundShape>();
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        bool dynamic = false;
        if (body.robot >= 0) {
            const auto& link = scene.robots()[size_t(body.robot)].model->links()[size_t(body.link)];
            for (const auto& placed : link.collisions) {
                shapes.push_back(primitive(placed.shape));
                compound->addChildShape(toBullet(placed.origin), shapes.back().get());
            }
            pose = poses[size_t(body.robot)][size_t(body.link)];
        } else {
            // environment bodies keep their world pose in the body transform
            const bool isObject = b >= world.bodies().size() - scene.objects().size();
            const scene::SceneBody& source = isObject ? scene.objects()[objectIndex++] : scene.obstacles()[b - (world.bodies().size() - scene.objects().size() - scene.obstacles().size())];
            shapes.push_back(primitive(source.shape.shape));
            compound->addChildShape(btTransform::getIdentity(), shapes.back().get());
            pose = source.shape.origin;
            dynamic = isObject;
        }
        const double mass = dynamic ? options.objectMass : 0.0;
        btVector3 inertia(0, 0, 0);
        if (dynamic) compound->calculateLocalInertia(mass, inertia);
        states.push_back(std::make_unique<btDefaultMotionState>(toBullet(pose)));
        btRigidBody::btRigidBodyConstructionInfo info(mass, states.back().get(), compound.get(), inertia);
        info.m_friction = 0.8;
        bodies[b] = std::make_unique<btRigidBody>(info);
        bodies[b]->setUserIndex(int(b));
        if (body.robot >= 0) {
            bodies[b]->setCollisionFlags(bodies[b]->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
            bodies[b]->setActivationState(DISABLE_DEACTIVATION);
        }
        startPositions[b] = pose.translation();
        dynamics.addRigidBody(bodies[b].get());
        compounds.push_back(std::move(compound));
    }

    ExecutionReport report;
    // what is commanded: the stated derivatives, and the motion between samples itself
    const Eigen::VectorXd lower = scene.lowerLimits(), upper = scene.upperLimits(), velocityLimits = scene.velocityLimits();
    const std::vector<std::string> names = scene.jointNames();
    // per joint: where it first passed a limit, and the value furthest past one (with that limit)
    auto noteLimit = [&](std::vector<LimitViolation>& list, int joint, double time, double value, double limit) {
        for (auto& v : list)
            if (v.joint == names[size_t(joint)]) {
                if (std::abs(value - limit) > std::abs(v.value - v.limit)) {
                    v.value = value;
                    v.limit = limit;
                }
                return;
            }
        list.push_back({names[size_t(joint)], time, value, limit});
    };
    auto noteVelocity = [&](size_t i, const Eigen::VectorXd& velocity) {
        for (Eigen::Index j = 0; j < velocity.size(); ++j) {
            const double v = std::abs(velocity[j]);
            if (velocityLimits[j] > 0 && v > velocityLimits[j] * (1.0 + 1e-6)) noteLimit(report.overVelocity, int(j), trajectory.times[i], v, velocityLimits[j]);
        }
    };
    Eigen::VectorXd previousVelocity = Eigen::VectorXd::Zero(lower.size());
    for (size_t i = 0; i < trajectory.times.size(); ++i) {
        const Eigen::VectorXd& q = trajectory.positions[i];
        report.peakVelocity = std::max(report.peakVelocity, trajectory.velocities[i].cwiseAbs().maxCoeff());
        report.peakAcceleration = std::max(report.peakAcceleration, trajectory.accelerations[i].cwiseAbs().maxCoeff());
        for (Eigen::Index j = 0; j < q.size(); ++j) {
            if (q[j] < lower[j] - kLimitTolerance) noteLimit(report.outsideLimits, int(j), trajectory.times[i], q[j], lower[j]);
            if (q[j] > upper[j] + kLimitTolerance) noteLimit(report.outsideLimits, int(j), trajectory.times[i], q[j], upper[j]);
        }
        noteVelocity(i, trajectory.velocities[i]);
        if (i == 0) continue;
        const double dt = trajectory.times[i] - trajectory.times[i - 1];
        const Eigen::VectorXd velocity = (q - trajectory.positions[i - 1]) / dt;
        report.peakVelocity = std::max(report.peakVelocity, velocity.cwiseAbs().maxCoeff());
        if (i > 1) report.peakAcceleration = std::max(report.peakAcceleration, ((velocity - previousVelocity) / dt).cwiseAbs().maxCoeff());
        previousVelocity = velocity;
        noteVelocity(i, velocity);
    }
    auto planned = [&](const collision::CollisionBody& a, const collision::CollisionBody& b) {
        const auto isPlannedObject = [&](const collision::CollisionBody& x) {
            return std::find(options.plannedObjects.begin(), options.plannedObjects.end(), x.name) != options.plannedObjects.end();
        };
        return (a.robot >= 0 && isPlannedObject(b)) || (b.robot >= 0 && isPlannedObject(a));
    };
    std::map<std::pair<int, int>, size_t> seen;
    auto record = [&](int a, int b, double depth, double time) {
        const auto key = std::minmax(a, b);
        auto found = seen.find(key);
        if (found == seen.end()) {
            seen[key] = report.contacts.size();
            report.contacts.push_back({world.bodies()[size_t(a)].name, world.bodies()[size_t(b)].name, time, depth});
        } else {
            report.contacts[found->second].depth = std::max(report.contacts[found->second].depth, depth);
        }
    };
    // Bullet makes no contacts between kinematic and static bodies: those checked pairs
    // (robot-environment, robot-robot) are tested directly every step
    std::vector<std::pair<int, int>> driven;
    for (size_t a = 0; a < world.bodies().size(); ++a)
        for (size_t b = a + 1; b < world.bodies().size(); ++b) {
            const bool dynamicA = bodies[a]->getInvMass() > 0, dynamicB = bodies[b]->getInvMass() > 0;
            if (dynamicA || dynamicB || !world.checked(int(a), int(b))) continue;
            if (world.bodies()[a].robot < 0 && world.bodies()[b].robot < 0) continue;
            driven.emplace_back(int(a), int(b));
        }
    const size_t steps = size_t(std::ceil((duration + options.settleSeconds) / step - 1e-9)) + 1;
    size_t sample = 0;  // the samples bracketing the time: sample, sample + 1
    Eigen::VectorXd q(lower.size());
    for (size_t k = 0; k < steps; ++k) {
        const double time = std::min(double(k) * step, duration + options.settleSeconds);
        while (sample + 2 < trajectory.times.size() && trajectory.times[sample + 1] <= time) ++sample;
        const double t0 = trajectory.times[sample], t1 = trajectory.times[sample + 1];
        const double u = std::clamp((time - t0) / (t1 - t0), 0.0, 1.0);
        q = trajectory.positions[sample] + u * (trajectory.positions[sample + 1] - trajectory.positions[sample]);
        // drive the links
        for (size_t r = 0; r < scene.robots().size(); ++r)
            model::computeLinkPoses(*scene.robots()[r].model, scene.robots()[r].base, q.data() + scene.robots()[r].dofOffset, poses[r]);
        for (size_t b = 0; b < world.bodies().size(); ++b) {
            const auto& body = world.bodies()[b];
            if (body.robot < 0) continue;
            const btTransform t = toBullet(poses[size_t(body.robot)][size_t(body.link)]);
            bodies[b]->getMotionState()->setWorldTransform(t);
            bodies[b]->setWorldTransform(t);
        }
        dynamics.stepSimulation(btScalar(step), 10, btScalar(1.0 / 480.0));
        for (const auto& [a, b] : driven) {
            const auto& A = world.bodies()[size_t(a)];
            const auto& B = world.bodies()[size_t(b)];
            if (planned(A, B)) continue;
            Deepest deepest;
            dynamics.contactPairTest(bodies[size_t(a)].get(), bodies[size_t(b)].get(), deepest);
            if (deepest.depth > options.contactTolerance) record(a, b, deepest.depth, time);
        }
        // contacts between checked pairs that the plan did not ask for
        for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
            const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
            const int a = manifold->getBody0()->getUserIndex(), b = manifold->getBody1()->getUserIndex();
            if (a < 0 || b < 0 || !world.checked(a, b)) continue;
            const auto& A = world.bodies()[size_t(a)];
            const auto& B = world.bodies()[size_t(b)];
            if ((A.robot < 0 && B.robot < 0) || planned(A, B)) continue;  // objects on the table are physics, not plan
            double depth = 0.0;
            for (int c = 0; c < manifold->getNumContacts(); ++c) depth = std::max(depth, -double(manifold->getContactPoint(c).getDistance()));
            if (depth <= options.contactTolerance) continue;
            record(a, b, depth, time);
        }
    }
    report.simulatedSeconds = duration + options.settleSeconds;
    for (size_t b = 0; b < world.bodies().size(); ++b) {
        if (world.bodies()[b].robot >= 0 || bodies[b]->getInvMass() == 0) continue;
        const btVector3 p = bodies[b]->getWorldTransform().getOrigin();
        const Eigen::Vector3d now(p.x(), p.y(), p.z());
        const double moved = (now - startPositions[b]).norm();
        const bool fell = startPositions[b].z() - now.z() > 0.05;
        if (moved > options.moveTolerance || fell) report.movedObjects.push_back({world.bodies()[b].name, moved, fell});
    }
    return report;
}

}  // namespace sinergia::sim
