#include "core/model/kinematics.h"

#include <cassert>

namespace sinergia::model {

Eigen::Isometry3d jointMotion(const Joint& joint, double value)
{
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    switch (joint.type) {
    case JointType::Revolute:
    case JointType::Continuous:
        motion.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
        break;
    case JointType::Prismatic:
        motion.translation() = value * joint.axis;
        break;
    case JointType::Fixed:
        break;
    }
    return motion;
}

void computeLinkPoses(const RobotModel& model, const Eigen::Isometry3d& base, const double* q,
                      std::vector<Eigen::Isometry3d>& poses)
{
    const auto& links = model.links();
    const auto& joints = model.joints();
    poses.resize(links.size());
    poses[0] = base;
    // links are stored parents first, so one pass suffices
    for (size_t i = 1; i < links.size(); ++i) {
        const Joint& joint = joints[links[i].parentJoint];
        assert(joint.parentLink < static_cast<int>(i));
        const double value = joint.dofIndex >= 0 ? q[joint.dofIndex] : 0.0;
        poses[i] = poses[joint.parentLink] * joint.origin * jointMotion(joint, value);
    }
}

Eigen::Isometry3d linkPose(const RobotModel& model, const Eigen::Isometry3d& base,
                           const Eigen::VectorXd& q, int link)
{
    std::vector<Eigen::Isometry3d> poses;
    computeLinkPoses(model, base, q.data(), poses);
    return poses.at(link);
}

}  // namespace sinergia::model
