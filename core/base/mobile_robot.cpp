#include "core/base/mobile_robot.h"

#include "core/common/error.h"
#include "core/model/kinematics.h"

#include <cmath>

namespace sinergia::base {
namespace {

const char* kSides[2] = {"left", "right"};

/// [m] the UR5's shoulder offset: the upper arm runs this far from the DH plane along the elbow's axis.
constexpr double kElbowOffset = 0.13585;

}  // namespace

double wrapAngle(double angle)
{
    double w = std::fmod(angle + M_PI, 2.0 * M_PI);
    if (w <= 0) w += 2.0 * M_PI;
    return w - M_PI;
}

MobileDualArm::MobileDualArm(const scene::Scene& scene) : m_scene(scene)
{
    for (size_t r = 0; r < scene.robots().size() && m_robot < 0; ++r) {
        const auto& model = *scene.robots()[r].model;
        if (model.jointIndex("base_x") >= 0 && model.jointIndex("base_y") >= 0 && model.jointIndex("base_yaw") >= 0)
            m_robot = static_cast<int>(r);
    }
    if (m_robot < 0)
        throw InputError(scene.sourcePath(), 0, "robots",
                         "no mobile robot: none has the joints base_x, base_y and base_yaw (scenes/robots/mobile_dual_ur5.urdf)");
    const scene::SceneRobot& robot = scene.robots()[size_t(m_robot)];
    const model::RobotModel& model = *robot.model;
    const char* names[3] = {"base_x", "base_y", "base_yaw"};
    const model::JointType types[3] = {model::JointType::Prismatic, model::JointType::Prismatic, model::JointType::Revolute};
    const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
    for (int i = 0; i < 3; ++i) {
        const model::Joint& joint = model.joints()[size_t(model.jointIndex(names[i]))];
        if (joint.type != types[i] || (joint.axis - axes[i]).norm() > 1e-9 || !joint.origin.isApprox(Eigen::Isometry3d::Identity()))
            throw InputError(robot.urdfPath, 0, std::string("joint ") + names[i],
                             "the base must be planar: base_x and base_y prismatic along x and y, base_yaw revolute about z, at the origin");
        m_baseDofs[size_t(i)] = robot.dofOffset + joint.dofIndex;
    }
    const int baseLink = model.linkIndex("base_link");
    if (baseLink < 0 || model.links()[size_t(baseLink)].parentJoint != model.jointIndex("base_yaw"))
        throw InputError(robot.urdfPath, 0, "base_link", "base_yaw must move the link base_link");
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.dofCount());
    std::vector<Eigen::Isometry3d> poses;
    model::computeLinkPoses(model, Eigen::Isometry3d::Identity(), zero.data(), poses);
    for (int side = 0; side < 2; ++side) {
        const std::string prefix = std::string(kSides[side]) + "_";
        m_arms[size_t(side)] = std::make_unique<model::Ur5Arm>(model, prefix + "base_link", prefix + "tool0");
        const auto& arm = *m_arms[size_t(side)];
        for (int j = 0; j < 6; ++j) m_armDofs[size_t(6 * side + j)] = robot.dofOffset + arm.dofIndices()[size_t(j)];
        m_armMount[size_t(side)] = poses[size_t(baseLink)].inverse() * poses[size_t(arm.baseLink())];
        m_forearm[size_t(side)] = model.linkIndex(prefix + "forearm_link");
        m_tool[size_t(side)] = arm.tipLink();
        if (m_forearm[size_t(side)] < 0) throw InputError(robot.urdfPath, 0, prefix + "forearm_link", "missing link");
    }
    model::Ur5Joints zeroArm{};
    m_upperArm = (elbowInArmBase(0, zeroArm) - chainPose(0, model.linkIndex("left_shoulder_link"), zeroArm).translation()).norm();
    m_shoulderMid = 0.5 * (shoulder(BasePose{}, 0) + shoulder(BasePose{}, 1));
    m_shoulderMid = robot.base.inverse() * m_shoulderMid;
}

MobileDualArm::~MobileDualArm() = default;

std::vector<std::string> MobileDualArm::baseJointNames() const
{
    std::vector<std::string> out;
    for (int d : m_baseDofs) out.push_back(m_scene.jointNames()[size_t(d)]);
    return out;
}

std::vector<std::string> MobileDualArm::armJointNames() const
{
    std::vector<std::string> out;
    for (int d : m_armDofs) out.push_back(m_scene.jointNames()[size_t(d)]);
    return out;
}

BasePose MobileDualArm::basePose(const Eigen::VectorXd& q) const { return {q[m_baseDofs[0]], q[m_baseDofs[1]], q[m_baseDofs[2]]}; }

void MobileDualArm::setBasePose(Eigen::VectorXd& q, const BasePose& pose) const
{
    q[m_baseDofs[0]] = pose.x;
    q[m_baseDofs[1]] = pose.y;
    q[m_baseDofs[2]] = pose.yaw;
}

model::Ur5Joints MobileDualArm::armJoints(const Eigen::VectorXd& q, int side) const
{
    model::Ur5Joints j;
    for (int i = 0; i < 6; ++i) j[size_t(i)] = q[m_armDofs[size_t(6 * side + i)]];
    return j;
}

void MobileDualArm::setArmJoints(Eigen::VectorXd& q, int side, const model::Ur5Joints& joints) const
{
    for (int i = 0; i < 6; ++i) q[m_armDofs[size_t(6 * side + i)]] = joints[size_t(i)];
}

Eigen::Isometry3d MobileDualArm::baseFrame(const BasePose& pose) const
{
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(pose.x, pose.y, 0.0);
    t.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return m_scene.robots()[size_t(m_robot)].base * t;
}

Eigen::Isometry3d MobileDualArm::armBase(const BasePose& pose, int side) const { return baseFrame(pose) * m_armMount[size_t(side)]; }

Eigen::Isometry3d MobileDualArm::chainPose(int side, int untilLink, const model::Ur5Joints& joints) const
{
    // arm base link <- untilLink, along the chain, with the arm's joints
    const model::RobotModel& model = *m_scene.robots()[size_t(m_robot)].model;
    const auto& arm = *m_arms[size_t(side)];
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    bool inside = false;
    for (int j : model.chainToLink(untilLink)) {
        const model::Joint& joint = model.joints()[size_t(j)];
        if (!inside) {
            inside = joint.childLink == arm.baseLink();
            continue;
        }
        double value = 0.0;
        for (int i = 0; i < 6; ++i)
            if (arm.dofIndices()[size_t(i)] == joint.dofIndex) value = joints[size_t(i)];
        t = t * joint.origin * model::jointMotion(joint, value);
    }
    return t;
}

Eigen::Vector3d MobileDualArm::shoulder(const BasePose& pose, int side) const
{
    const model::RobotModel& model = *m_scene.robots()[size_t(m_robot)].model;
    const int link = model.linkIndex(std::string(kSides[side]) + "_shoulder_link");
    return armBase(pose, side) * chainPose(side, link, model::Ur5Joints{}).translation();
}

Eigen::Vector3d MobileDualArm::elbowInArmBase(int side, const model::Ur5Joints& joints) const
{
    // on the elbow's axis at the upper arm's offset from the DH plane (where the bundled UR5 draws
    // its elbow): the DH frame's origin alone is the same point for both shoulder branches
    return chainPose(side, m_forearm[size_t(side)], joints) * Eigen::Vector3d(0.0, 0.0, kElbowOffset);
}

Eigen::Vector3d MobileDualArm::elbow(const BasePose& pose, int side, const model::Ur5Joints& joints) const
{
    return armBase(pose, side) * elbowInArmBase(side, joints);
}

Eigen::Isometry3d MobileDualArm::wrist(const BasePose& pose, int side, const model::Ur5Joints& joints) const
{
    return armBase(pose, side) * chainPose(side, m_tool[size_t(side)], joints);
}

std::optional<model::Ur5Joints> MobileDualArm::solveWithElbow(const BasePose& pose, int side, const Eigen::Isometry3d& wrist,
                                                             const Eigen::Vector3d& elbowTarget, const model::Ur5Joints& reference) const
{
    const Eigen::Isometry3d base = armBase(pose, side);
    const std::vector<model::Ur5Joints> solutions = arm(side).solve(base.inverse() * wrist, reference);
    if (solutions.empty()) return std::nullopt;
    const Eigen::Vector3d target = base.inverse() * elbowTarget;
    std::vector<double> distance;
    double nearest = 1e300;
    for (const auto& s : solutions) {
        distance.push_back((elbowInArmBase(side, s) - target).norm());
        nearest = std::min(nearest, distance.back());
    }
    const model::Ur5Joints* best = nullptr;
    double bestStep = 1e300;
    for (size_t i = 0; i < solutions.size(); ++i) {
        if (distance[i] > nearest + 0.01) continue;
        double d = 0.0;
        for (int j = 0; j < 6; ++j) d += std::pow(solutions[i][size_t(j)] - reference[size_t(j)], 2);
        if (d < bestStep) {
            bestStep = d;
            best = &solutions[i];
        }
    }
    return *best;
}

}  // namespace sinergia::base
