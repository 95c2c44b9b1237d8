#include "core/model/dls_ik.h"

#include "core/model/kinematics.h"

#include <algorithm>
#include <cassert>
#include <vector>

namespace sinergia::model {
namespace {

Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d& current, const Eigen::Isometry3d& target)
{
    Eigen::Matrix<double, 6, 1> error;
    error.head<3>() = target.translation() - current.translation();
    Eigen::AngleAxisd rotation(target.linear() * current.linear().transpose());
    error.tail<3>() = rotation.angle() * rotation.axis();
    return error;
}

}  // namespace

DlsIkResult solveDlsIk(const RobotModel& model, const Eigen::Isometry3d& base, int tipLink,
                       const Eigen::Isometry3d& target, const Eigen::VectorXd& start,
                       const DlsIkOptions& options)
{
    assert(start.size() == model.dofCount());
    std::vector<int> chain;
    for (int joint : model.chainToLink(tipLink))
        if (model.joints()[joint].type != JointType::Fixed) chain.push_back(joint);

    DlsIkResult result;
    result.q = start;
    std::vector<Eigen::Isometry3d> poses;
    Eigen::MatrixXd jacobian(6, chain.size());
    for (result.iterations = 0; result.iterations <= options.maxIterations; ++result.iterations) {
        computeLinkPoses(model, base, result.q.data(), poses);
        const Eigen::Isometry3d& tip = poses[tipLink];
        const Eigen::Matrix<double, 6, 1> error = poseError(tip, target);
        result.positionError = error.head<3>().norm();
        result.orientationError = error.tail<3>().norm();
        if (result.positionError <= options.positionTolerance &&
            result.orientationError <= options.orientationTolerance) {
            result.converged = true;
            break;
        }
        // a link no joint moves (the root) is where it is
        if (result.iterations == options.maxIterations || chain.empty()) break;

        // geometric Jacobian of the tip
        for (size_t c = 0; c < chain.size(); ++c) {
            const Joint& joint = model.joints()[chain[c]];
            const Eigen::Isometry3d frame = poses[joint.parentLink] * joint.origin;
            const Eigen::Vector3d axis = frame.linear() * joint.axis;
            if (joint.type == JointType::Prismatic) {
                jacobian.col(c) << axis, Eigen::Vector3d::Zero();
            } else {
                jacobian.col(c) << axis.cross(tip.translation() - frame.translation()), axis;
            }
        }
        const double lambda2 = options.damping * options.damping;
        const Eigen::Matrix<double, 6, 6> jjt = jacobian * jacobian.transpose() +
                                                 lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
        Eigen::VectorXd step = jacobian.transpose() * jjt.ldlt().solve(error);
        const double largest = step.cwiseAbs().maxCoeff();
        if (largest > options.maxStep) step *= options.maxStep / largest;
        for (size_t c = 0; c < chain.size(); ++c) {
            const Joint& joint = model.joints()[chain[c]];
            double& value = result.q[joint.dofIndex];
            value = std::clamp(value + step[c], joint.limits.lower, joint.limits.upper);
        }
    }
    return result;
}

}  // namespace sinergia::model
