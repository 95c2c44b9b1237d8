#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/planning/path_io.h"
#include "core/planning/path_validator.h"
#include "core/scene/scene_loader.h"
#include "core/trajectory/exporters.h"
#include "core/trajectory/kautham_controls.h"
#include "core/trajectory/time_optimal.h"
#include "core/synergy/synergy_basis.h"

#include <iostream>
#include <memory>

namespace sinergia::cli {
namespace {

/// Limits of the scene's joints: URDF velocities x vel-scale, acceleration limit x acc-scale.
trajectory::JointLimits limitsOf(const scene::Scene& scene, double velocityScale, double acceleration, double accelerationScale)
{
    trajectory::JointLimits limits;
    limits.lower = scene.lowerLimits();
    limits.upper = scene.upperLimits();
    limits.velocity = scene.velocityLimits() * velocityScale;
    for (Eigen::Index j = 0; j < limits.velocity.size(); ++j)
        if (!(limits.velocity[j] > 0)) limits.velocity[j] = 1.0 * velocityScale;  // URDF without a velocity limit
    limits.acceleration = Eigen::VectorXd::Constant(scene.dofCount(), acceleration * accelerationScale);
    return limits;
}

}  // namespace

int runExport(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"format", "out", "arm", "period", "vel-scale", "acc-scale", "acc-limit", "scene", "lookahead", "gain", "blend", "method",
                        "max-deviation"},
                       {},
                       {"allow-approximate", "movej", "derivatives"},
                       1,
                       1,
                       "sinergia-cli export path.json --format csv|json|ros-yaml|urscript --out FILE [--period S] [--arm NAME] "
                       "[--vel-scale F] [--acc-scale F] [--acc-limit RAD/S2] [--method optimal|trapezoid] [--max-deviation RAD] "
                       "[--scene SCENE] [--movej] [--lookahead S] [--gain G] [--blend M] [--derivatives] [--allow-approximate]"});
    const std::string input = cli.positionals()[0];
    const std::string format = cli.required("format");
    const std::string out = cli.required("out");
    if (format != "csv" && format != "json" && format != "ros-yaml" && format != "urscript")
        throw InputError("", 0, "--format", "unknown format '" + format + "' (csv, json, ros-yaml, urscript)");
    const std::string method = cli.option("method").value_or("optimal");
    if (method != "optimal" && method != "trapezoid")
        throw InputError("", 0, "--method", "unknown timing '" + method + "' (optimal, trapezoid)");
    const planning::PathFile file = planning::readPathJson(input);
    if (file.path.waypoints.empty()) throw InputError(input, 0, "waypoints", "the path has no waypoints");
    const std::string status = file.metadata.value("status", std::string("unknown"));
    if (status == "approximate" && !cli.flag("allow-approximate"))
        throw InputError(input, 0, "metadata.status",
                         "the path is approximate (it does not reach the goal); pass --allow-approximate to export it anyway");

    // untimed path exports, as planned
    const bool timed = format == "ros-yaml" || format == "urscript" || cli.option("period");
    if (!timed) {
        if (format == "csv") planning::writePathCsv(out, file.path);
        else planning::writePathJson(out, file);
        printJson({{"out", out}, {"format", format}, {"waypoints", file.path.waypoints.size()},
                   {"joints", file.path.jointNames.size()}, {"status", status}, {"timed", false}});
        return kExitSuccess;
    }

    // timed: limits from the scene the path was planned in
    const std::string scenePath = cli.option("scene").value_or(file.metadata.value("scene", std::string()));
    if (scenePath.empty()) throw InputError("", 0, "--scene", "the path names no scene: give --scene for the joint limits");
    auto scene = scene::loadScene(scenePath);
    if (scene->jointNames() != file.path.jointNames) throw InputError(input, 0, "joint_names", "the path's joints are not the scene's");
    const double velocityScale = cli.number("vel-scale", 1.0, 1e-3, 1.0);
    const double accelerationScale = cli.number("acc-scale", 1.0, 1e-3, 1.0);
    const double acceleration = cli.number("acc-limit", 2.0, 1e-3, 1000.0);
    const trajectory::JointLimits limits = limitsOf(*scene, velocityScale, acceleration, accelerationScale);
    const double period = cli.number("period", 0.008, 1e-4, 10.0);
    // time-optimal along the blended path (trapezoids when it cannot), or trapezoids on request
    const double maxDeviation = cli.number("max-deviation", 0.05, 1e-4, 1.0);
    const trajectory::Trajectory t = method == "optimal" ? trajectory::timeParameterise(file.path, limits, period, maxDeviation)
                                                         : trajectory::timeWithTrapezoids(file.path, limits, period);

    // the samples stay on the path: check them at the scene's resolution
    planning::JointPath sampled;
    sampled.jointNames = t.jointNames;
    sampled.waypoints = t.positions;
    const std::string taskName = file.metadata.value("task", std::string());
    const scene::TaskDefinition* task = taskName.empty() ? nullptr : scene->task(taskName);
    collision::CollisionWorld world(task ? scene->forTask(*task) : scene);
    const planning::PathValidation validation = planning::validatePath(world, sampled, scene->motionResolution());

    trajectory::ExportInfo info;
    info.source = input;
    info.planner = file.metadata.value("planner", std::string("unknown"));
    info.seed = file.metadata.contains("seed") ? file.metadata["seed"].dump() : "unknown";
    info.limits = "URDF velocities x " + std::to_string(velocityScale) + ", acceleration " + std::to_string(acceleration) +
                  " rad/s^2 x " + std::to_string(accelerationScale);
    const std::string arm = cli.option("arm").value_or("");
    if (format == "json") trajectory::writeTrajectoryJson(out, t, info);
    else if (format == "csv") trajectory::writeTrajectoryCsv(out, t, cli.flag("derivatives"));
    else if (format == "ros-yaml") trajectory::writeRosJointTrajectoryYaml(out, t, arm);
    else {
        if (arm.empty()) throw InputError("", 0, "--arm", "URScript is per arm: name the robot (e.g. --arm left)");
        trajectory::UrScriptOptions options;
        options.servo = !cli.flag("movej");
        options.lookahead = cli.number("lookahead", 0.1, 0.0, 1.0);
        options.gain = cli.number("gain", 300.0, 0.0, 10000.0);
        options.blend = cli.number("blend", 0.01, 0.0, 1.0);
        trajectory::writeUrScript(out, t, arm, info, options);
    }
    printJson({{"out", out}, {"format", format}, {"samples", t.times.size()}, {"duration_s", t.duration()}, {"period_s", period},
               {"method", t.method}, {"velocity_limit_ratio", trajectory::velocityLimitRatio(t, limits)},
               {"acceleration_limit_ratio", trajectory::accelerationLimitRatio(t, limits)},
               {"collision_free", validation.valid}, {"status", status}, {"timed", true}});
    return validation.valid ? kExitSuccess : kExitFailed;
}

}  // namespace sinergia::cli

namespace sinergia::cli {

int runExportBasis(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"format", "scene", "out"}, {}, {}, 1, 1,
                       "sinergia-cli export-basis basis.json --format cntr --scene SCENE --out FILE.cntr"});
    const std::string format = cli.required("format");
    if (format != "cntr") throw InputError("", 0, "--format", "unknown format '" + format + "' (cntr)");
    const synergy::SynergyBasis basis = synergy::readBasisJson(cli.positionals()[0]);
    auto scene = scene::loadScene(cli.required("scene"));
    const std::string out = cli.required("out");
    trajectory::writeKauthamControls(out, basis, *scene);
    printJson({{"out", out}, {"format", format}, {"controls", basis.q}, {"dofs", basis.dimension()}});
    return kExitSuccess;
}

}  // namespace sinergia::cli
