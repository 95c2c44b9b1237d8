#include "core/motion/arm_display_scene.h"

#include "core/model/robot_model.h"
#include "core/scene/scene.h"

#include <cassert>
#include <cmath>

namespace sinergia::motion {
namespace {

// link radii [m]: a person-sized arm drawn with capsules
constexpr double kShoulderRadius = 0.042;
constexpr double kJointRadius = 0.034;
constexpr double kLinkRadius = 0.028;
constexpr double kHandRadius = 0.022;

// the translation of a modified-DH row (independent of theta): RotX(alpha) * (a, 0, d) read as in arm_model.cpp
Eigen::Vector3d rowTranslation(const DhRow& row)
{
    return {row.a, -std::sin(row.alpha) * row.d, std::cos(row.alpha) * row.d};
}

// joint frame of a row: RotX(alpha) TransX(a) RotZ(offset) TransZ(d); the joint turns about its z after it
Eigen::Isometry3d rowOrigin(const DhRow& row)
{
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.rotate(Eigen::AngleAxisd(row.alpha, Eigen::Vector3d::UnitX()));
    t.translate(Eigen::Vector3d(row.a, 0.0, 0.0));
    t.rotate(Eigen::AngleAxisd(row.offset, Eigen::Vector3d::UnitZ()));
    t.translate(Eigen::Vector3d(0.0, 0.0, row.d));
    return t;
}

geometry::PlacedShape sphere(double radius, const Eigen::Vector3d& at, const Eigen::Vector4f& rgba)
{
    geometry::PlacedShape s;
    s.shape.kind = geometry::ShapeKind::Sphere;
    s.shape.radius = radius;
    s.origin = Eigen::Isometry3d::Identity();
    s.origin.translation() = at;
    s.rgba = rgba;
    return s;
}

// a capsule from the frame's origin to `to` (in that frame)
geometry::PlacedShape capsule(double radius, const Eigen::Vector3d& to, const Eigen::Vector4f& rgba)
{
    geometry::PlacedShape s;
    s.shape.kind = geometry::ShapeKind::Capsule;
    s.shape.radius = radius;
    s.shape.length = to.norm();
    s.origin = Eigen::Isometry3d::Identity();
    s.origin.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), to.normalized()).toRotationMatrix();
    s.origin.translation() = 0.5 * to;
    s.rgba = rgba;
    return s;
}

geometry::PlacedShape box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, const Eigen::Vector4f& rgba)
{
    geometry::PlacedShape s;
    s.shape.kind = geometry::ShapeKind::Box;
    s.shape.size = size;
    s.origin = Eigen::Isometry3d::Identity();
    s.origin.translation() = centre;
    s.rgba = rgba;
    return s;
}

}  // namespace

std::vector<double> ArmDisplayScene::configuration(const std::vector<ArmVector>& postures) const
{
    assert(postures.size() == placements.size());
    std::vector<double> q;
    q.reserve(postures.size() * size_t(kArmDof));
    for (const auto& p : postures) q.insert(q.end(), p.data(), p.data() + kArmDof);
    return q;
}

Eigen::Vector3d ArmDisplayScene::toWorld(size_t arm, const Eigen::Vector3d& point) const { return placements.at(arm) * point; }

std::shared_ptr<const model::RobotModel> armRobotModel(const ArmModel& arm, const Eigen::Vector4f& rgba)
{
    std::vector<model::Link> links(kArmDof + 2);
    std::vector<model::Joint> joints;
    for (int i = 0; i <= kArmDof; ++i) links[size_t(i)].name = "frame" + std::to_string(i);
    links[kArmDof + 1].name = "hand";
    for (int i = 0; i < kArmDof; ++i) {
        model::Joint j;
        j.name = arm.joints()[size_t(i)].name;
        j.type = model::JointType::Revolute;
        j.parentLink = i;
        j.childLink = i + 1;
        j.origin = rowOrigin(arm.rows()[size_t(i)]);
        j.limits.lower = arm.joints()[size_t(i)].lower;
        j.limits.upper = arm.joints()[size_t(i)].upper;
        joints.push_back(j);
        links[size_t(i + 1)].parentJoint = i;
    }
    model::Joint tool;
    tool.name = "tool";
    tool.parentLink = kArmDof;
    tool.childLink = kArmDof + 1;
    tool.origin = rowOrigin(arm.toolRow());
    joints.push_back(tool);
    links[kArmDof + 1].parentJoint = kArmDof;

    // geometry: each link carries the segment to the next frame's origin (a row's translation
    // does not depend on its joint), spheres where segments meet
    const Eigen::Vector4f joint(0.75f * rgba[0], 0.75f * rgba[1], 0.75f * rgba[2], rgba[3]);
    auto addShape = [&](int link, const geometry::PlacedShape& s) {
        links[size_t(link)].visuals.push_back(s);
        links[size_t(link)].collisions.push_back(s);
    };
    addShape(1, sphere(kShoulderRadius, Eigen::Vector3d::Zero(), joint));
    for (int i = 1; i <= kArmDof; ++i) {
        const DhRow& next = i < kArmDof ? arm.rows()[size_t(i)] : arm.toolRow();
        const Eigen::Vector3d to = rowTranslation(next);
        if (to.norm() < 1e-6) continue;
        const bool hand = i == kArmDof;
        addShape(i, capsule(hand ? kHandRadius : kLinkRadius, to, rgba));
        if (!hand) addShape(i, sphere(kJointRadius, to, joint));
    }
    addShape(kArmDof + 1, sphere(0.6 * kHandRadius, Eigen::Vector3d::Zero(), joint));
    return std::make_shared<const model::RobotModel>(arm.name(), std::move(links), std::move(joints));
}

ArmDisplayScene makeArmDisplayScene(const ArmScene& arm, const std::vector<ArmDisplayArm>& arms, const ArmDisplayOptions& o)
{
    assert(!arms.empty());
    ArmDisplayScene display;
    scene::Scene::Description d;
    d.name = arm.name + " (display)";
    d.sourcePath = arm.path;
    const double n = double(arms.size());
    const Eigen::Vector4f torsoColour(0.86f, 0.87f, 0.90f, 1.0f);
    for (size_t i = 0; i < arms.size(); ++i) {
        Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
        placement.translation() << 0.0, ((n - 1.0) / 2.0 - double(i)) * o.spacing, o.shoulderHeight;
        display.placements.push_back(placement);
        scene::SceneRobot robot;
        robot.name = arms[i].name;
        robot.model = armRobotModel(arm.model, arms[i].rgba);
        robot.base = placement * arm.model.base();
        d.robots.push_back(std::move(robot));
        // the torso the right arm hangs from: a column on the arm's left, from the floor to the shoulder
        scene::SceneBody torso;
        torso.name = arms[i].name + "_torso";
        const double width = 0.16, depth = 0.14, height = o.shoulderHeight + 0.06;
        torso.shape = box({depth, width, height},
                          placement * Eigen::Vector3d(-0.01, kShoulderRadius + width / 2.0 + 0.005, -o.shoulderHeight + height / 2.0),
                          torsoColour);
        d.obstacles.push_back(std::move(torso));
    }
    // one wall before all the arms: the plane x = wall distance is its near face
    scene::SceneBody wall;
    wall.name = "wall";
    const Eigen::Vector3d size(arm.wallSize.x(), arm.wallSize.y() + (n - 1.0) * o.spacing, arm.wallSize.z());
    wall.shape = box(size,
                     Eigen::Vector3d(arm.circle.wallDistance + size.x() / 2.0, 0.0 + arm.circle.centre.y(),
                                     o.shoulderHeight + arm.circle.centre.z()),
                     Eigen::Vector4f(0.93f, 0.89f, 0.80f, 1.0f));
    d.obstacles.push_back(std::move(wall));
    display.scene = std::make_shared<const scene::Scene>(std::move(d));
    return display;
}

}  // namespace sinergia::motion
