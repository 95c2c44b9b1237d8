#include "core/motion/arm_model.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace sinergia::motion {
namespace {

// modified DH: RotX(alpha) * TransX(a) * RotZ(theta) * TransZ(d)
Eigen::Isometry3d dhTransform(const DhRow& row, double theta)
{
    const double ca = std::cos(row.alpha), sa = std::sin(row.alpha);
    const double ct = std::cos(theta), st = std::sin(theta);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() << ct, -st, 0.0, st * ca, ct * ca, -sa, st * sa, ct * sa, ca;
    t.translation() << row.a, -sa * row.d, ca * row.d;
    return t;
}

}  // namespace

ArmModel::ArmModel(std::string name, const Eigen::Isometry3d& base, std::array<DhRow, kArmDof> rows, DhRow tool,
                   std::array<ArmJoint, kArmDof> joints, std::array<double, 3> linkMasses)
    : m_name(std::move(name)), m_base(base), m_rows(rows), m_tool(tool), m_joints(std::move(joints)), m_masses(linkMasses)
{
}

std::vector<std::string> ArmModel::jointNames() const
{
    std::vector<std::string> names;
    for (const auto& j : m_joints) names.push_back(j.name);
    return names;
}

ArmVector ArmModel::lower() const
{
    ArmVector v;
    for (int i = 0; i < kArmDof; ++i) v[i] = m_joints[size_t(i)].lower;
    return v;
}

ArmVector ArmModel::upper() const
{
    ArmVector v;
    for (int i = 0; i < kArmDof; ++i) v[i] = m_joints[size_t(i)].upper;
    return v;
}

ArmVector ArmModel::ranges() const { return upper() - lower(); }

ArmVector ArmModel::clamped(const ArmVector& q) const { return q.cwiseMax(lower()).cwiseMin(upper()); }

bool ArmModel::withinLimits(const ArmVector& q, double tolerance) const
{
    return ((q - lower()).array() >= -tolerance).all() && ((upper() - q).array() >= -tolerance).all();
}

ArmFrames ArmModel::frames(const ArmVector& q) const
{
    ArmFrames f;
    f.frames[0] = m_base;
    for (int i = 0; i < kArmDof; ++i)
        f.frames[size_t(i + 1)] = f.frames[size_t(i)] * dhTransform(m_rows[size_t(i)], q[i] + m_rows[size_t(i)].offset);
    f.frames[kArmDof + 1] = f.frames[kArmDof] * dhTransform(m_tool, m_tool.offset);
    return f;
}

Eigen::Isometry3d ArmModel::toolPose(const ArmVector& q) const { return frames(q).tool(); }

PointJacobian ArmModel::pointJacobian(const ArmFrames& f, const Eigen::Vector3d& point, int link) const
{
    assert(link >= 1 && link <= kArmDof);
    PointJacobian j = PointJacobian::Zero();
    for (int i = 0; i < link; ++i) {
        const Eigen::Isometry3d& frame = f.frames[size_t(i + 1)];
        j.col(i) = frame.linear().col(2).cross(point - frame.translation());
    }
    return j;
}

ArmJacobian ArmModel::jacobian(const ArmFrames& f) const
{
    ArmJacobian j;
    const Eigen::Vector3d tip = f.tool().translation();
    for (int i = 0; i < kArmDof; ++i) {
        const Eigen::Isometry3d& frame = f.frames[size_t(i + 1)];
        const Eigen::Vector3d axis = frame.linear().col(2);
        j.block<3, 1>(0, i) = axis.cross(tip - frame.translation());
        j.block<3, 1>(3, i) = axis;
    }
    return j;
}

ArmModel pepperRightArm()
{
    constexpr double kPi = 3.14159265358979323846;
    // DH frame 0 in the shoulder frame (torso axes): x0 = -x, y0 = z, z0 = y (the pitch axis)
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.linear() << -1, 0, 0, 0, 0, 1, 0, 1, 0;
    const std::array<DhRow, kArmDof> rows = {{{0.0, 0.0, 0.0, 0.0},
                                              {-kPi / 2, 0.0, 0.0, -kPi / 2},
                                              {kPi / 2, 0.0, 0.1812, kPi},
                                              {kPi / 2, 0.0, 0.0, 0.0},
                                              {-kPi / 2, 0.0, 0.15, 0.0}}};
    const DhRow tool{0.0, 0.0, 0.025, 0.0};
    const std::array<ArmJoint, kArmDof> joints = {{{"RShoulderPitch", -2.08567, 2.08567},
                                                   {"RShoulderRoll", -1.56207, -0.00872665},
                                                   {"RElbowYaw", -2.08567, 2.08567},
                                                   {"RElbowRoll", 0.00872665, 1.56207},
                                                   {"RWristYaw", -1.82387, 1.82387}}};
    return ArmModel("pepper_right_arm", base, rows, tool, joints, {0.30, 0.20, 0.15});
}

Eigen::Vector3d rotationError(const Eigen::Matrix3d& current, const Eigen::Matrix3d& target)
{
    const Eigen::AngleAxisd r(target * current.transpose());
    return r.angle() * r.axis();
}

double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
    return std::acos(std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0));
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r)
{
    const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    if (std::abs(std::cos(pitch)) < 1e-9) return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};
    return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy)
{
    return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

}  // namespace sinergia::motion
