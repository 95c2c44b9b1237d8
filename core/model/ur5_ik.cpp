#include "core/model/ur5_ik.h"

#include "core/common/error.h"
#include "core/model/kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace sinergia::model {
namespace {

constexpr double kAlpha[6] = {M_PI / 2, 0.0, 0.0, M_PI / 2, -M_PI / 2, 0.0};

// standard DH: Rz(theta) Tz(d) Tx(a) Rx(alpha)
Eigen::Isometry3d dhTransform(double theta, double d, double a, double alpha)
{
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    const double ct = std::cos(theta), st = std::sin(theta);
    const double ca = std::cos(alpha), sa = std::sin(alpha);
    t.linear() << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca;
    t.translation() << a * ct, a * st, d;
    return t;
}

void dhRow(const Ur5Dh& dh, int i, double& d, double& a)
{
    const double ds[6] = {dh.d1, 0.0, 0.0, dh.d4, dh.d5, dh.d6};
    const double as[6] = {0.0, dh.a2, dh.a3, 0.0, 0.0, 0.0};
    d = ds[i];
    a = as[i];
}

Eigen::Isometry3d dhLink(const Ur5Dh& dh, int i, double theta)
{
    double d = 0.0, a = 0.0;
    dhRow(dh, i, d, a);
    return dhTransform(theta, d, a, kAlpha[i]);
}

double wrapPi(double angle)
{
    angle = std::remainder(angle, 2.0 * M_PI);
    return angle <= -M_PI ? angle + 2.0 * M_PI : angle;
}

bool posesMatch(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tolerance)
{
    if ((a.translation() - b.translation()).norm() > tolerance) return false;
    Eigen::AngleAxisd error(a.linear().transpose() * b.linear());
    return std::abs(error.angle()) <= tolerance;
}

}  // namespace

Eigen::Isometry3d ur5ForwardDh(const Ur5Joints& q, const Ur5Dh& dh)
{
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 6; ++i) t = t * dhLink(dh, i, q[i]);
    return t;
}

// Closed form after Hawkins, "Analytic inverse kinematics for the Universal Robots UR-5/UR-10
// arms" (2013), written for the standard DH frames above.
std::vector<Ur5Joints> ur5InverseKinematics(const Eigen::Isometry3d& target, const Ur5Dh& dh,
                                            double tolerance)
{
    std::vector<Ur5Joints> solutions;
    const Eigen::Matrix3d& r = target.linear();
    const Eigen::Vector3d p06 = target.translation();
    const Eigen::Vector3d p05 = p06 - dh.d6 * r.col(2);

    // shoulder pan: the wrist centre lies d4 off the arm plane
    const double radius = std::hypot(p05.x(), p05.y());
    if (radius < std::abs(dh.d4)) return solutions;
    const double phi = std::atan2(p05.y(), p05.x());
    const double offset = std::asin(std::clamp(dh.d4 / radius, -1.0, 1.0));
    const double q1Candidates[2] = {phi + offset, phi + M_PI - offset};

    for (double q1 : q1Candidates) {
        const double s1 = std::sin(q1), c1 = std::cos(q1);
        // wrist 2 from the tool axis's component along joint 2's axis
        const double c5 = (p06.x() * s1 - p06.y() * c1 - dh.d4) / dh.d6;
        if (std::abs(c5) > 1.0 + 1e-9) continue;
        const double q5Base = std::acos(std::clamp(c5, -1.0, 1.0));
        for (double q5 : {q5Base, -q5Base}) {
            const double s5 = std::sin(q5);
            // wrist 3 from the base axes seen in the tool frame
            double q6 = 0.0;
            if (std::abs(s5) > 1e-10) {
                q6 = std::atan2((-r(0, 1) * s1 + r(1, 1) * c1) / s5, (r(0, 0) * s1 - r(1, 0) * c1) / s5);
            }
            // planar 2R problem for shoulder lift and elbow, in frame 1
            const Eigen::Isometry3d t01 = dhLink(dh, 0, q1);
            const Eigen::Isometry3d t45 = dhLink(dh, 4, q5);
            const Eigen::Isometry3d t56 = dhLink(dh, 5, q6);
            const Eigen::Isometry3d t14 = t01.inverse() * target * (t45 * t56).inverse();
            const double px = t14.translation().x(), py = t14.translation().y();
            const double c3 = (px * px + py * py - dh.a2 * dh.a2 - dh.a3 * dh.a3) / (2.0 * dh.a2 * dh.a3);
            if (std::abs(c3) > 1.0 + 1e-9) continue;
            const double q3Base = std::acos(std::clamp(c3, -1.0, 1.0));
            for (double q3 : {q3Base, -q3Base}) {
                const double q2 = std::atan2(py, px) -
                                  std::atan2(dh.a3 * std::sin(q3), dh.a2 + dh.a3 * std::cos(q3));
                const Eigen::Isometry3d t13 = dhLink(dh, 1, q2) * dhLink(dh, 2, q3);
                const Eigen::Isometry3d t34 = t13.inverse() * t14;
                const double q4 = std::atan2(t34.linear()(1, 0), t34.linear()(0, 0));
                Ur5Joints q = {wrapPi(q1), wrapPi(q2), wrapPi(q3), wrapPi(q4), wrapPi(q5), wrapPi(q6)};
                if (!posesMatch(ur5ForwardDh(q, dh), target, tolerance)) continue;
                bool duplicate = false;
                for (const auto& s : solutions) {
                    double diff = 0.0;
                    for (int i = 0; i < 6; ++i) diff = std::max(diff, std::abs(wrapPi(s[i] - q[i])));
                    duplicate = duplicate || diff < 1e-9;
                }
                if (!duplicate) solutions.push_back(q);
                if (std::abs(q3Base) < 1e-12) break;  // elbow stretched: one solution
            }
        }
    }
    return solutions;
}

bool wrapIntoLimits(double& value, double lower, double upper, double reference)
{
    const double twoPi = 2.0 * M_PI;
    double best = 0.0;
    bool found = false;
    // candidates value + k*2pi within the limits, closest to the reference
    const double kMin = std::ceil((lower - value) / twoPi - 1e-12);
    const double kMax = std::floor((upper - value) / twoPi + 1e-12);
    for (double k = kMin; k <= kMax; k += 1.0) {
        double candidate = value + k * twoPi;
        if (!found || std::abs(candidate - reference) < std::abs(best - reference)) {
            best = candidate;
            found = true;
        }
    }
    if (found) value = std::clamp(best, lower, upper);
    return found;
}

Ur5Arm::Ur5Arm(const RobotModel& model, const std::string& baseLink, const std::string& tipLink)
    : m_model(model), m_baseLink(model.linkIndex(baseLink)), m_tipLink(model.linkIndex(tipLink))
{
    const std::string where = "robot " + model.name();
    if (m_baseLink < 0) throw InputError("", 0, where, "no link named '" + baseLink + "'");
    if (m_tipLink < 0) throw InputError("", 0, where, "no link named '" + tipLink + "'");
    std::vector<int> baseChain = model.chainToLink(m_baseLink);
    std::vector<int> tipChain = model.chainToLink(m_tipLink);
    if (tipChain.size() < baseChain.size() ||
        !std::equal(baseChain.begin(), baseChain.end(), tipChain.begin()))
        throw InputError("", 0, where, "'" + baseLink + "' is not an ancestor of '" + tipLink + "'");

    // the six movable joints between base and tip
    std::vector<int> movable;
    for (size_t i = baseChain.size(); i < tipChain.size(); ++i)
        if (model.joints()[tipChain[i]].type != JointType::Fixed) movable.push_back(tipChain[i]);
    if (movable.size() != 6)
        throw InputError("", 0, where, "a UR5 chain needs 6 movable joints between '" + baseLink +
                                           "' and '" + tipLink + "', found " + std::to_string(movable.size()));
    for (int i = 0; i < 6; ++i) m_dofs[i] = model.joints()[movable[i]].dofIndex;

    // DH base frame: on joint 1's axis, d1 below joint 1's frame
    const Ur5Dh dh;
    const Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.dofCount());
    const Eigen::Isometry3d worldBase = linkPose(model, base, q, m_baseLink);
    const Joint& first = model.joints()[movable[0]];
    Eigen::Isometry3d joint1 = linkPose(model, base, q, first.parentLink) * first.origin;
    if ((first.axis - Eigen::Vector3d::UnitZ()).norm() > 1e-9)
        throw InputError("", 0, where, "joint '" + first.name + "' must turn about its frame's z axis");
    m_baseCorrection = worldBase.inverse() * joint1 * Eigen::Translation3d(0.0, 0.0, -dh.d1);
    const Eigen::Isometry3d tipAtZero = worldBase.inverse() * linkPose(model, base, q, m_tipLink);
    m_tipCorrection = ur5ForwardDh({0, 0, 0, 0, 0, 0}, dh).inverse() * m_baseCorrection.inverse() * tipAtZero;

    // check the kinematics on random configurations
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    for (int trial = 0; trial < 20; ++trial) {
        Ur5Joints dhq;
        for (int i = 0; i < 6; ++i) q[m_dofs[i]] = dhq[i] = angle(rng);
        Eigen::Isometry3d modelTip = linkPose(model, base, q, m_baseLink).inverse() *
                                     linkPose(model, base, q, m_tipLink);
        Eigen::Isometry3d dhTip = m_baseCorrection * ur5ForwardDh(dhq, dh) * m_tipCorrection;
        if (!posesMatch(modelTip, dhTip, 1e-6))
            throw InputError("", 0, where, "the chain '" + baseLink + "' -> '" + tipLink +
                                               "' does not follow the UR5 DH kinematics");
    }
}

std::vector<Ur5Joints> Ur5Arm::solve(const Eigen::Isometry3d& baseToTip, const Ur5Joints& reference) const
{
    const Eigen::Isometry3d dhTarget = m_baseCorrection.inverse() * baseToTip * m_tipCorrection.inverse();
    std::vector<Ur5Joints> within;
    for (Ur5Joints q : ur5InverseKinematics(dhTarget)) {
        bool ok = true;
        for (int i = 0; i < 6 && ok; ++i) {
            const auto& limits = m_model.joints()[m_model.dofJoint(m_dofs[i])].limits;
            ok = wrapIntoLimits(q[i], limits.lower, limits.upper, reference[i]);
        }
        if (ok) within.push_back(q);
    }
    return within;
}

std::vector<Ur5Joints> Ur5Arm::solveUnlimited(const Eigen::Isometry3d& baseToTip, const Ur5Joints& reference) const
{
    const Eigen::Isometry3d dhTarget = m_baseCorrection.inverse() * baseToTip * m_tipCorrection.inverse();
    std::vector<Ur5Joints> out = ur5InverseKinematics(dhTarget);
    for (Ur5Joints& q : out)
        for (int i = 0; i < 6; ++i) q[size_t(i)] = reference[size_t(i)] + std::remainder(q[size_t(i)] - reference[size_t(i)], 2.0 * M_PI);
    return out;
}

double largestJointStep(const Ur5Joints& a, const Ur5Joints& b)
{
    double largest = 0.0;
    for (size_t i = 0; i < 6; ++i) largest = std::max(largest, std::abs(a[i] - b[i]));
    return largest;
}

const Ur5Joints* nearestSolution(const std::vector<Ur5Joints>& solutions, const Ur5Joints& reference)
{
    const Ur5Joints* best = nullptr;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (const Ur5Joints& s : solutions) {
        double d = 0.0;
        for (size_t i = 0; i < 6; ++i) d += (s[i] - reference[i]) * (s[i] - reference[i]);
        if (d < bestDistance) {
            bestDistance = d;
            best = &s;
        }
    }
    return best;
}

}  // namespace sinergia::model
