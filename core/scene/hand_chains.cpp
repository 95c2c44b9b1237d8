#include "core/scene/hand_chains.h"

#include "core/common/error.h"
#include "core/model/kinematics.h"

namespace sinergia::scene {

HandChains::HandChains(const Scene& scene, const std::string& link) : m_scene(scene), m_link(link)
{
    const char* names[2] = {"left", "right"};
    for (int h = 0; h < 2; ++h) {
        m_robots[size_t(h)] = scene.robotIndex(names[h]);
        if (m_robots[size_t(h)] < 0)
            throw InputError(scene.sourcePath(), 0, "robots",
                             std::string("demonstrations need robots named 'left' and 'right'; no '") + names[h] + "'");
        const auto& model = *scene.robots()[size_t(m_robots[size_t(h)])].model;
        m_arms[size_t(h)] = std::make_unique<model::Ur5Arm>(model, model.links()[0].name, link);
    }
}

Eigen::Isometry3d HandChains::handPose(int hand, const Eigen::VectorXd& q) const
{
    const auto& robot = m_scene.robots()[size_t(m_robots[size_t(hand)])];
    const Eigen::VectorXd robotQ = q.segment(robot.dofOffset, robot.model->dofCount());
    return model::linkPose(*robot.model, robot.base, robotQ, m_arms[size_t(hand)]->tipLink());
}

Eigen::Isometry3d perturbPose(const Eigen::Isometry3d& pose, const Eigen::Vector3d& area, double spread, std::mt19937& rng)
{
    std::uniform_real_distribution<double> unit(-0.5, 0.5);
    Eigen::Isometry3d out = pose;
    out.translation() += Eigen::Vector3d(area.x() * unit(rng), area.y() * unit(rng), area.z() * unit(rng));
    out.linear() = Eigen::AngleAxisd(spread * unit(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose.linear();
    return out;
}

}  // namespace sinergia::scene
