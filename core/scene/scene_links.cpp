#include "core/scene/scene_links.h"

#include "core/common/error.h"
#include "core/model/dls_ik.h"
#include "core/model/kinematics.h"
#include "core/model/ur5_ik.h"

namespace sinergia::scene {

LinkRef findLink(const Scene& scene, const std::string& qualified, const std::string& field)
{
    const auto slash = qualified.find('/');
    if (slash == std::string::npos) throw InputError("", 0, field, "expected ROBOT/LINK, got '" + qualified + "'");
    LinkRef ref;
    ref.robot = scene.robotIndex(qualified.substr(0, slash));
    if (ref.robot < 0) throw InputError("", 0, field, "no robot '" + qualified.substr(0, slash) + "'");
    ref.link = scene.robots()[ref.robot].model->linkIndex(qualified.substr(slash + 1));
    if (ref.link < 0) throw InputError("", 0, field, "robot has no link '" + qualified.substr(slash + 1) + "'");
    return ref;
}

Eigen::Isometry3d linkPose(const Scene& scene, const Eigen::VectorXd& q, const LinkRef& ref)
{
    const auto& robot = scene.robots()[ref.robot];
    const Eigen::VectorXd robotQ = q.segment(robot.dofOffset, robot.model->dofCount());
    return model::linkPose(*robot.model, robot.base, robotQ, ref.link);
}

Eigen::VectorXd defaultIkReference(const Scene& scene)
{
    if (!scene.namedConfigurations().empty()) return scene.namedConfigurations().front().second;
    return (scene.lowerLimits() + scene.upperLimits()) / 2.0;
}

LinkIkSolutions solveLinkIk(const Scene& scene, const LinkRef& ref, const Eigen::Isometry3d& target,
                            const Eigen::VectorXd& reference)
{
    const auto& robot = scene.robots()[ref.robot];
    const auto& model = *robot.model;
    const Eigen::VectorXd robotRef = reference.segment(robot.dofOffset, model.dofCount());

    // robot configurations: all UR5 analytic solutions, or one DLS solution
    std::vector<Eigen::VectorXd> robotSolutions;
    LinkIkSolutions result;
    try {
        model::Ur5Arm arm(model, model.links()[0].name, model.links()[ref.link].name);
        result.method = "ur5-analytic";
        model::Ur5Joints armRef;
        for (int i = 0; i < 6; ++i) armRef[i] = robotRef[arm.dofIndices()[i]];
        for (const auto& s : arm.solve(robot.base.inverse() * target, armRef)) {
            Eigen::VectorXd q = robotRef;
            for (int i = 0; i < 6; ++i) q[arm.dofIndices()[i]] = s[i];
            robotSolutions.push_back(q);
        }
    } catch (const InputError&) {
        result.method = "damped-least-squares";
        const model::DlsIkResult dls = model::solveDlsIk(model, robot.base, ref.link, target, robotRef);
        if (dls.converged) robotSolutions.push_back(dls.q);
    }

    // back into scene configurations
    for (const auto& robotQ : robotSolutions) {
        Eigen::VectorXd q = reference;
        q.segment(robot.dofOffset, model.dofCount()) = robotQ;
        result.configs.push_back(q);
    }
    return result;
}

}  // namespace sinergia::scene
