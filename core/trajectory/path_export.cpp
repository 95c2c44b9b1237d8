#include "core/trajectory/path_export.h"

#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/planning/path_validator.h"
#include "core/scene/scene.h"
#include "core/trajectory/scene_limits.h"
#include "core/trajectory/time_optimal.h"

namespace sinergia::trajectory {

nlohmann::json exportPath(const planning::PathFile& file, const scene::Scene* scenePtr, const std::string& source,
                          const std::string& out, const PathExportOptions& options)
{
    const std::string& format = options.format;
    if (format != "csv" && format != "json" && format != "ros-yaml" && format != "urscript")
        throw InputError("", 0, "format", "unknown format '" + format + "' (csv, json, ros-yaml, urscript)");
    if (file.path.waypoints.empty()) throw InputError(source, 0, "waypoints", "the path has no waypoints");
    const std::string status = file.metadata.value("status", std::string("unknown"));
    if (status == "approximate" && !options.allowApproximate)
        throw InputError(source, 0, "metadata.status",
                         "the path is approximate (it does not reach the goal); pass --allow-approximate to export it anyway");

    // untimed path exports, as planned
    const bool timed = options.timed || format == "ros-yaml" || format == "urscript";
    if (!timed) {
        if (format == "csv") planning::writePathCsv(out, file.path);
        else planning::writePathJson(out, file);
        return {{"out", out}, {"format", format}, {"waypoints", file.path.waypoints.size()},
                {"joints", file.path.jointNames.size()}, {"status", status}, {"timed", false}};
    }
    if (!scenePtr) throw InputError("", 0, "scene", "a timed export needs the scene the path was planned in, for its limits");
    const scene::Scene& scene = *scenePtr;
    if (scene.jointNames() != file.path.jointNames) throw InputError(source, 0, "joint_names", "the path's joints are not the scene's");
    if (format == "urscript" && options.arm.empty())
        throw InputError("", 0, "arm", "URScript is per arm: name the robot (e.g. --arm left)");
    const JointLimits limits = sceneJointLimits(scene, options.velocityScale, options.acceleration, options.accelerationScale);
    // time-optimal along the blended path (trapezoids when it cannot), or trapezoids on request
    const Trajectory t = options.timeOptimal ? timeParameterise(file.path, limits, options.period, options.maxDeviation)
                                             : timeWithTrapezoids(file.path, limits, options.period);

    // the samples stay on the path: check them at the scene's resolution
    planning::JointPath sampled;
    sampled.jointNames = t.jointNames;
    sampled.waypoints = t.positions;
    const std::string taskName = file.metadata.value("task", std::string());
    const scene::TaskDefinition* task = taskName.empty() ? nullptr : scene.task(taskName);
    const collision::CollisionWorld world(task ? scene.forTask(*task) : scene.shared_from_this());
    const planning::PathValidation validation = planning::validatePath(world, sampled, scene.motionResolution());

    ExportInfo info;
    info.source = source;
    info.planner = file.metadata.value("planner", std::string("unknown"));
    info.seed = file.metadata.contains("seed") ? file.metadata["seed"].dump() : "unknown";
    info.limits = "URDF velocities x " + std::to_string(options.velocityScale) + ", acceleration " +
                  std::to_string(options.acceleration) + " rad/s^2 x " + std::to_string(options.accelerationScale);
    if (format == "json") writeTrajectoryJson(out, t, info);
    else if (format == "csv") writeTrajectoryCsv(out, t, options.derivatives);
    else if (format == "ros-yaml") writeRosJointTrajectoryYaml(out, t, options.arm);
    else writeUrScript(out, t, options.arm, info, options.urscript);
    return {{"out", out},
            {"format", format},
            {"samples", t.times.size()},
            {"duration_s", t.duration()},
            {"period_s", options.period},
            {"method", t.method},
            {"velocity_limit_ratio", velocityLimitRatio(t, limits)},
            {"acceleration_limit_ratio", accelerationLimitRatio(t, limits)},
            {"collision_free", validation.valid},
            {"status", status},
            {"timed", true}};
}

}  // namespace sinergia::trajectory
