#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/collision/collision_context.h"
#include "core/common/error.h"
#include "core/geometry/pose.h"
#include "core/scene/scene_links.h"
#include "core/scene/scene_loader.h"

#include <cmath>
#include <sstream>

namespace sinergia::cli {
namespace {

nlohmann::json poseJson(const Eigen::Isometry3d& pose)
{
    Eigen::Quaterniond q(pose.linear());
    if (q.w() < 0) q.coeffs() *= -1.0;
    return {{"position", toJson(pose.translation())},
            {"quaternion", {q.w(), q.x(), q.y(), q.z()}},
            {"rpy", toJson(geometry::rpyFromRotation(pose.linear()))}};
}

Eigen::VectorXd referenceConfiguration(const scene::Scene& scene, const CliArgs& cli)
{
    if (auto text = cli.option("config")) return scene.parseConfiguration(*text, "--config");
    return scene::defaultIkReference(scene);
}

Eigen::Isometry3d parsePose(const CliArgs& cli)
{
    const std::vector<double> v = cli.numbers("pose");
    if (v.size() != 7) throw InputError("", 0, "--pose", "expected x,y,z,qw,qx,qy,qz (7 numbers)");
    for (double x : v)
        if (!(std::abs(x) <= 1e6)) throw InputError("", 0, "--pose", "values must be finite and within +-1e6");
    Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3) throw InputError("", 0, "--pose", "the quaternion is not unit");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    pose.linear() = q.normalized().toRotationMatrix();
    return pose;
}

}  // namespace

int runFk(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"config", "link"}, {}, {}, 1, 1, "sinergia-cli fk SCENE --config NAME|q --link ROBOT/LINK"});
    auto scene = scene::loadScene(cli.positionals()[0]);
    const Eigen::VectorXd q = scene->parseConfiguration(cli.required("config"), "--config");
    const scene::LinkRef ref = scene::findLink(*scene, cli.required("link"), "--link");
    printJson({{"link", cli.required("link")}, {"pose", poseJson(scene::linkPose(*scene, q, ref))}});
    return kExitSuccess;
}

int runIk(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"config", "link", "pose"}, {}, {}, 1, 1,
                       "sinergia-cli ik SCENE --link ROBOT/LINK --pose x,y,z,qw,qx,qy,qz [--config NAME|q]"});
    auto scene = scene::loadScene(cli.positionals()[0]);
    const scene::LinkRef ref = scene::findLink(*scene, cli.required("link"), "--link");
    cli.required("pose");
    const Eigen::Isometry3d target = parsePose(cli);
    const scene::LinkIkSolutions ik = scene::solveLinkIk(*scene, ref, target, referenceConfiguration(*scene, cli));
    const auto& robot = scene->robots()[ref.robot];

    collision::CollisionWorld world(scene);
    collision::CollisionContext context(world);
    nlohmann::json solutions = nlohmann::json::array();
    for (const auto& q : ik.configs) {
        const Eigen::VectorXd robotQ = q.segment(robot.dofOffset, robot.model->dofCount());
        const collision::CollisionReport report = context.check(q);
        nlohmann::json pairs = nlohmann::json::array();
        for (const auto& [a, b] : report.pairs) pairs.push_back({a, b});
        solutions.push_back({{"robot_joints", toJson(robotQ)}, {"config", toJson(q)},
                             {"collision_free", !report.inCollision}, {"collisions", pairs}});
    }
    printJson({{"link", cli.required("link")}, {"method", ik.method}, {"solutions", solutions}});
    return ik.configs.empty() ? kExitFailed : kExitSuccess;
}

}  // namespace sinergia::cli
