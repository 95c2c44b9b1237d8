#include "core/model/robot_model.h"

#include <algorithm>
#include <cassert>

namespace sinergia::model {

const char* jointTypeName(JointType type)
{
    switch (type) {
    case JointType::Fixed: return "fixed";
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
    }
    return "unknown";
}

RobotModel::RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints)
    : m_name(std::move(name)), m_links(std::move(links)), m_joints(std::move(joints))
{
    for (size_t j = 0; j < m_joints.size(); ++j) {
        assert(m_joints[j].parentLink < m_joints[j].childLink && "links must be parents first");
        if (m_joints[j].type != JointType::Fixed) {
            m_joints[j].dofIndex = static_cast<int>(m_dofJoints.size());
            m_dofJoints.push_back(static_cast<int>(j));
        }
    }
}

std::vector<std::string> RobotModel::dofNames() const
{
    std::vector<std::string> names;
    for (int j : m_dofJoints) names.push_back(m_joints[j].name);
    return names;
}

int RobotModel::linkIndex(const std::string& name) const
{
    for (size_t i = 0; i < m_links.size(); ++i)
        if (m_links[i].name == name) return static_cast<int>(i);
    return -1;
}

int RobotModel::jointIndex(const std::string& name) const
{
    for (size_t i = 0; i < m_joints.size(); ++i)
        if (m_joints[i].name == name) return static_cast<int>(i);
    return -1;
}

std::vector<int> RobotModel::chainToLink(int link) const
{
    std::vector<int> chain;
    while (link >= 0 && m_links[link].parentJoint >= 0) {
        int joint = m_links[link].parentJoint;
        chain.push_back(joint);
        link = m_joints[joint].parentLink;
    }
    std::reverse(chain.begin(), chain.end());
    return chain;
}

}  // namespace sinergia::model
