#include "core/hands/allegro_hand.h"

#include "core/common/error.h"
#include "core/model/kinematics.h"

#include <algorithm>

namespace sinergia::hands {

const std::vector<std::string>& allegroJointNames()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (int j = 0; j < kHandJoints; ++j) n.push_back("joint_" + std::to_string(j) + ".0");
        return n;
    }();
    return names;
}

const char* digitName(int digit)
{
    static const char* names[] = {"index", "middle", "ring", "thumb"};
    return digit >= 0 && digit < kDigits ? names[digit] : "unknown";
}

AllegroHand::AllegroHand(const model::RobotModel& model, const std::string& palmLink) : m_model(model)
{
    m_palm = model.linkIndex(palmLink);
    if (m_palm < 0) throw InputError(model.name(), 0, "link " + palmLink, "the robot has no Allegro palm link");
    for (int j = 0; j < kHandJoints; ++j) {
        const std::string& name = allegroJointNames()[size_t(j)];
        const int joint = model.jointIndex(name);
        if (joint < 0 || model.joints()[size_t(joint)].dofIndex < 0)
            throw InputError(model.name(), 0, "joint " + name, "the robot has no movable Allegro joint of this name");
        m_joints[size_t(j)] = joint;
        m_dofs[size_t(j)] = model.joints()[size_t(joint)].dofIndex;
        m_lower[j] = model.joints()[size_t(joint)].limits.lower;
        m_upper[j] = model.joints()[size_t(joint)].limits.upper;
    }
    for (int d = 0; d < kDigits; ++d) {
        const std::string tip = "link_" + std::to_string(4 * d + 3) + ".0_tip";
        m_tips[size_t(d)] = model.linkIndex(tip);
        if (m_tips[size_t(d)] < 0) throw InputError(model.name(), 0, "link " + tip, "the robot has no Allegro fingertip frame");
        // the chain from the palm to the tip
        Chain chain;
        for (int link = m_tips[size_t(d)]; link != m_palm;) {
            const int joint = model.links()[size_t(link)].parentJoint;
            if (joint < 0) throw InputError(model.name(), 0, "link " + tip, "the fingertip does not hang from " + palmLink);
            chain.joints.push_back(joint);
            const auto at = std::find(m_joints.begin(), m_joints.end(), joint);
            chain.handIndex.push_back(at == m_joints.end() ? -1 : int(at - m_joints.begin()));
            link = model.joints()[size_t(joint)].parentLink;
        }
        std::reverse(chain.joints.begin(), chain.joints.end());
        std::reverse(chain.handIndex.begin(), chain.handIndex.end());
        m_chains[size_t(d)] = std::move(chain);
    }
}

HandVector AllegroHand::clamp(const HandVector& h) const { return h.cwiseMax(m_lower).cwiseMin(m_upper); }

std::array<Eigen::Isometry3d, kDigits> AllegroHand::fingertipFrames(const HandVector& h) const
{
    std::array<Eigen::Isometry3d, kDigits> frames;
    for (int d = 0; d < kDigits; ++d) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        const Chain& chain = m_chains[size_t(d)];
        for (size_t k = 0; k < chain.joints.size(); ++k) {
            const model::Joint& joint = m_model.joints()[size_t(chain.joints[k])];
            pose = pose * joint.origin * model::jointMotion(joint, chain.handIndex[k] >= 0 ? h[chain.handIndex[k]] : 0.0);
        }
        frames[size_t(d)] = pose;
    }
    return frames;
}

std::array<Eigen::Vector3d, kDigits> AllegroHand::fingertips(const HandVector& h) const
{
    const auto frames = fingertipFrames(h);
    std::array<Eigen::Vector3d, kDigits> tips;
    for (int d = 0; d < kDigits; ++d) tips[size_t(d)] = frames[size_t(d)].translation();
    return tips;
}

Eigen::Vector3d AllegroHand::axisInPalm(const HandVector& h, int j) const
{
    const int digit = j / 4;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    const Chain& chain = m_chains[size_t(digit)];
    for (size_t k = 0; k < chain.joints.size(); ++k) {
        const model::Joint& joint = m_model.joints()[size_t(chain.joints[k])];
        pose = pose * joint.origin;
        if (chain.handIndex[k] == j) return (pose.linear() * joint.axis).normalized();
        pose = pose * model::jointMotion(joint, chain.handIndex[k] >= 0 ? h[chain.handIndex[k]] : 0.0);
    }
    return Eigen::Vector3d::Zero();
}

HandVector AllegroHand::fromRobot(const Eigen::VectorXd& q) const
{
    HandVector h;
    for (int j = 0; j < kHandJoints; ++j) h[j] = q[m_dofs[size_t(j)]];
    return h;
}

void AllegroHand::toRobot(const HandVector& h, Eigen::VectorXd& q) const
{
    for (int j = 0; j < kHandJoints; ++j) q[m_dofs[size_t(j)]] = h[j];
}

}  // namespace sinergia::hands
