#include "core/model/model_edit.h"

#include "core/model/kinematics.h"

#include <cmath>
#include <stdexcept>

namespace sinergia::model {
namespace {

void scaleShape(geometry::PlacedShape& placed, double factor)
{
    placed.origin.translation() *= factor;
    auto& s = placed.shape;
    s.size *= factor;
    s.radius *= factor;
    s.length *= factor;
    s.meshScale *= factor;
}

}  // namespace

std::shared_ptr<const RobotModel> withBaseJoints(const RobotModel& model, const std::vector<BaseAxis>& axes)
{
    const int k = static_cast<int>(axes.size());
    std::vector<Link> links;
    std::vector<Joint> joints;
    const std::string root = model.links().front().name;
    for (int i = 0; i < k; ++i) {
        const BaseAxis& a = axes[i];
        if (model.jointIndex(a.name) >= 0) throw std::invalid_argument("the robot already has a joint named '" + a.name + "'");
        if (a.type != JointType::Prismatic && a.type != JointType::Revolute)
            throw std::invalid_argument("base joint '" + a.name + "' must be prismatic or revolute");
        if (!(std::isfinite(a.lower) && std::isfinite(a.upper) && a.lower <= a.upper))
            throw std::invalid_argument("base joint '" + a.name + "' has no range [lower <= upper]");
        Link link;
        link.name = root + "_base_" + a.name;
        link.parentJoint = i == 0 ? -1 : i - 1;
        links.push_back(link);
    }
    // joint i carries link i + 1 (the last carries the robot's root)
    joints.assign(k, Joint{});
    for (int i = 0; i < k; ++i) {
        Joint& j = joints[i];
        j.name = axes[i].name;
        j.type = axes[i].type;
        j.parentLink = i;
        j.childLink = i + 1;
        j.axis = axes[i].axis.normalized();
        j.limits.lower = axes[i].lower;
        j.limits.upper = axes[i].upper;
    }
    for (Link link : model.links()) {
        link.parentJoint = link.parentJoint < 0 ? (k > 0 ? k - 1 : -1) : link.parentJoint + k;
        links.push_back(std::move(link));
    }
    for (Joint joint : model.joints()) {
        joint.parentLink += k;
        joint.childLink += k;
        joint.dofIndex = -1;
        joints.push_back(std::move(joint));
    }
    return std::make_shared<const RobotModel>(model.name(), std::move(links), std::move(joints));
}

std::shared_ptr<const RobotModel> withLockedJoints(const RobotModel& model,
                                                   const std::vector<std::pair<std::string, double>>& locked)
{
    std::vector<Joint> joints = model.joints();
    for (const auto& [name, value] : locked) {
        const int j = model.jointIndex(name);
        if (j < 0) throw std::invalid_argument("no joint named '" + name + "'");
        Joint& joint = joints[j];
        if (joint.type == JointType::Fixed) throw std::invalid_argument("joint '" + name + "' is fixed or locked twice");
        const bool bounded = joint.type != JointType::Continuous;
        if (!std::isfinite(value) || (bounded && (value < joint.limits.lower - 1e-9 || value > joint.limits.upper + 1e-9)))
            throw std::invalid_argument("joint '" + name + "' locked at " + std::to_string(value) + ", outside its limits [" +
                                        std::to_string(joint.limits.lower) + ", " + std::to_string(joint.limits.upper) + "]");
        joint.origin = joint.origin * jointMotion(joint, value);
        joint.type = JointType::Fixed;
        joint.dofIndex = -1;
    }
    for (Joint& joint : joints) joint.dofIndex = -1;
    return std::make_shared<const RobotModel>(model.name(), model.links(), std::move(joints));
}

std::shared_ptr<const RobotModel> scaled(const RobotModel& model, double factor)
{
    if (!(factor >= 1e-6 && factor <= 1e6)) throw std::invalid_argument("scale must be in [1e-6, 1e6]");
    std::vector<Link> links = model.links();
    for (Link& link : links) {
        for (auto& s : link.visuals) scaleShape(s, factor);
        for (auto& s : link.collisions) scaleShape(s, factor);
    }
    std::vector<Joint> joints = model.joints();
    for (Joint& joint : joints) {
        joint.origin.translation() *= factor;
        if (joint.type == JointType::Prismatic) {
            joint.limits.lower *= factor;
            joint.limits.upper *= factor;
        }
        joint.dofIndex = -1;
    }
    return std::make_shared<const RobotModel>(model.name(), std::move(links), std::move(joints));
}

std::shared_ptr<const RobotModel> applyEdits(const RobotModel& model, const RobotEdits& edits)
{
    auto edited = std::make_shared<const RobotModel>(model);
    if (edits.scale != 1.0) edited = scaled(*edited, edits.scale);
    if (!edits.baseJoints.empty()) edited = withBaseJoints(*edited, edits.baseJoints);
    if (!edits.locked.empty()) edited = withLockedJoints(*edited, edits.locked);
    return edited;
}

}  // namespace sinergia::model
