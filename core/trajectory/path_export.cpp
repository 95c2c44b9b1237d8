#include "core/trajectory/path_export.h"

#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/planning/path_validator.h"
#include "core/scene/scene.h"
#include "core/trajectory/scene_limits.h"
#include "core/trajectory/time_optimal.h"

#include <algorithm>
#include <limits>
#include <optional>

namespace sinergia::trajectory {
namespace {
constexpr double kLimitTolerance = 1e-6;  ///< [rad] past a limit that is rounding, as the scene reader's
}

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
    // a waypoint outside the limits is not moved into them without a word (validate refuses it too)
    for (size_t w = 0; w < file.path.waypoints.size(); ++w)
        for (Eigen::Index j = 0; j < limits.lower.size(); ++j) {
            const double q = file.path.waypoints[w][j];
            if (q < limits.lower[j] - kLimitTolerance || q > limits.upper[j] + kLimitTolerance)
                throw InputError(source, 0, "waypoints[" + std::to_string(w) + "]",
                                 "joint '" + scene.jointNames()[size_t(j)] + "' = " + formatNumber(q) + " is outside its limits [" +
                                     formatNumber(limits.lower[j]) + ", " + formatNumber(limits.upper[j]) + "]");
        }
    std::vector<std::string> defaulted;  // joints whose URDF gives no velocity limit: 1 rad/s
    for (Eigen::Index j = 0; j < scene.velocityLimits().size(); ++j)
        if (!(scene.velocityLimits()[j] > 0)) defaulted.push_back(scene.jointNames()[size_t(j)]);
    const std::string taskName = file.metadata.value("task", std::string());
    const scene::TaskDefinition* task = taskName.empty() ? nullptr : scene.task(taskName);
    if (!taskName.empty() && !task) throw InputError(source, 0, "metadata.task", "names task '" + taskName + "', which the scene has not");

    // time-optimal along the blended path, or trapezoids on request; trapezoids too when they
    // are faster (the integration keeps a margin under the limits) or the blends cannot be timed
    std::optional<Trajectory> trapezoids;
    try {
        trapezoids = timeWithTrapezoids(file.path, limits, options.period);
    } catch (const InputError&) {
        if (!options.timeOptimal) throw;  // too long to sample: the blends' timing may still fit
    }
    Trajectory t;
    if (!options.timeOptimal) {
        t = std::move(*trapezoids);
    } else {
        Trajectory optimal = timeParameterise(file.path, limits, options.period, options.maxDeviation);
        if (!trapezoids || optimal.duration() <= trapezoids->duration()) {
            t = std::move(optimal);
        } else {
            t = std::move(*trapezoids);
            t.method += " (faster here than the time-optimal timing through blends, " + formatNumber(optimal.duration()) + " s)";
        }
    }

    // the samples stay on the path: check them at the scene's resolution
    planning::JointPath sampled;
    sampled.jointNames = t.jointNames;
    sampled.waypoints = t.positions;
    const collision::CollisionWorld world(task ? scene.forTask(*task) : scene.shared_from_this());
    const planning::PathValidation validation = planning::validatePath(world, sampled, scene.motionResolution());
    nlohmann::json report = {{"out", out},
                             {"format", format},
                             {"samples", t.times.size()},
                             {"duration_s", t.duration()},
                             {"period_s", options.period},
                             {"method", t.method},
                             {"velocity_limit_ratio", velocityLimitRatio(t, limits)},
                             {"acceleration_limit_ratio", accelerationLimitRatio(t, limits)},
                             {"collision_free", validation.valid},
                             {"default_velocity_limit_joints", defaulted},
                             {"status", status},
                             {"timed", true},
                             {"written", validation.valid}};
    if (!validation.valid) {
        // a controller file that collides is not written; the state found is on the segment
        // after `sample`, at its fraction
        const size_t sample = std::min(size_t(std::max(0, validation.firstInvalidSegment)), t.times.size() - 1);
        const double fraction = validation.firstInvalidFraction;
        const double time = sample + 1 < t.times.size() ? t.times[sample] + fraction * (t.times[sample + 1] - t.times[sample]) : t.times[sample];
        report["collision"] = {{"sample", fraction > 0.5 ? sample + 1 : sample}, {"time_s", time}, {"reason", validation.reason}};
        return report;
    }

    ExportInfo info;
    info.source = source;
    info.planner = file.metadata.value("planner", std::string("unknown"));
    info.seed = file.metadata.contains("seed") ? file.metadata["seed"].dump() : "unknown";
    info.limits = "URDF velocities x " + std::to_string(options.velocityScale) + ", acceleration " +
                  std::to_string(options.acceleration) + " rad/s^2 x " + std::to_string(options.accelerationScale);
    if (format == "json") writeTrajectoryJson(out, t, info);
    else if (format == "csv") writeTrajectoryCsv(out, t, options.derivatives);
    else if (format == "ros-yaml") writeRosJointTrajectoryYaml(out, t, options.arm);
    else {
        // movej: the path's waypoints, at the arm's slowest scaled limits
        UrScriptOptions script = options.urscript;
        const std::vector<int> arm = urArmJoints(t, options.arm);
        script.speed = script.acceleration = std::numeric_limits<double>::infinity();
        for (int j : arm) {
            script.speed = std::min(script.speed, limits.velocity[j]);
            script.acceleration = std::min(script.acceleration, limits.acceleration[j]);
        }
        // where this arm does not move (the other one does), no move: a blend needs travel
        for (const Eigen::VectorXd& q : cleanPath(file.path, limits).waypoints) {
            const bool moves = script.targets.empty() ||
                               std::any_of(arm.begin(), arm.end(), [&](int j) { return std::abs(q[j] - script.targets.back()[j]) > 1e-6; });
            if (moves) script.targets.push_back(q);
            else script.targets.back() = q;
        }
        writeUrScript(out, t, options.arm, info, script);
    }
    return report;
}

}  // namespace sinergia::trajectory
