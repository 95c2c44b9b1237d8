#include "core/planning/path_validator.h"

#include "core/collision/collision_context.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/scene/scene.h"

#include <algorithm>
#include <cmath>

namespace sinergia::planning {

PathValidation validatePath(const collision::CollisionWorld& world, const JointPath& path, double resolution)
{
    const auto& scene = world.scene();
    if (path.jointNames != scene.jointNames())
        throw InputError("", 0, "joint_names", "the path's joints are not the scene's (" +
                                                   std::to_string(path.jointNames.size()) + " vs " +
                                                   std::to_string(scene.dofCount()) + " joints, or another order)");
    if (!(resolution >= limits::kMinMotionResolution))
        throw InputError("", 0, "resolution", "must be at least " + std::to_string(limits::kMinMotionResolution) + " rad");
    PathValidation result;
    if (path.waypoints.empty()) {
        result.reason = "the path has no waypoints";
        return result;
    }
    // the whole path's checks bounded before any is made: a long path at a fine resolution
    // would take hours
    double total = 0.0;
    for (size_t s = 0; s + 1 < path.waypoints.size(); ++s)
        total += double(std::min(motionSteps((path.waypoints[s + 1] - path.waypoints[s]).cwiseAbs().maxCoeff(), resolution),
                                 limits::kMaxMotionSteps + 1));
    if (total > double(limits::kMaxPathCheckStates))
        throw InputError("", 0, "resolution",
                         "checking the path every " + formatNumber(resolution) + " rad takes " + formatNumber(total) +
                             " states, more than the limit of " + std::to_string(limits::kMaxPathCheckStates) +
                             ": give a coarser resolution");
    collision::CollisionContext context(world);
    auto outsideLimits = [&](const Eigen::VectorXd& q) -> std::string {
        for (int i = 0; i < scene.dofCount(); ++i)
            if (q[i] < scene.lowerLimits()[i] - 1e-9 || q[i] > scene.upperLimits()[i] + 1e-9)
                return "joint " + scene.jointNames()[size_t(i)] + " outside its limits";
        return {};
    };
    auto check = [&](const Eigen::VectorXd& q) -> std::string {
        ++result.checkedStates;
        if (std::string why = outsideLimits(q); !why.empty()) return why;
        collision::CollisionReport report = context.check(q);
        if (report.inCollision) return "collision " + report.pairs.front().first + " - " + report.pairs.front().second;
        return {};
    };
    if (std::string why = check(path.waypoints.front()); !why.empty()) {
        result.firstInvalidSegment = 0;
        result.reason = "first waypoint: " + why;
        return result;
    }
    for (size_t s = 0; s + 1 < path.waypoints.size(); ++s) {
        const Eigen::VectorXd& a = path.waypoints[s];
        const Eigen::VectorXd& b = path.waypoints[s + 1];
        // a waypoint outside the limits says so, before its segment is found too long to check
        if (std::string why = outsideLimits(b); !why.empty()) {
            result.firstInvalidSegment = static_cast<int>(s);
            result.firstInvalidFraction = 1.0;
            result.reason = "waypoint " + std::to_string(s + 1) + ": " + why;
            return result;
        }
        const long long steps = motionSteps((b - a).cwiseAbs().maxCoeff(), resolution);
        if (steps > limits::kMaxMotionSteps) {
            // never report a segment free that was not checked at the resolution
            result.firstInvalidSegment = static_cast<int>(s);
            result.reason = "segment needs more than " + std::to_string(limits::kMaxMotionSteps) +
                            " checked states at this resolution (the limit): not checked, so not valid";
            return result;
        }
        for (long long i = 1; i <= steps; ++i) {
            const double t = static_cast<double>(i) / double(steps);
            if (std::string why = check(a + t * (b - a)); !why.empty()) {
                result.firstInvalidSegment = static_cast<int>(s);
                result.firstInvalidFraction = t;
                result.reason = why;
                return result;
            }
        }
    }
    result.valid = true;
    return result;
}

bool segmentFree(const collision::CollisionWorld& world, collision::CollisionContext& context, const Eigen::VectorXd& a,
                 const Eigen::VectorXd& b, double resolution, std::uint64_t& checks)
{
    const auto& scene = world.scene();
    const double largest = (b - a).cwiseAbs().maxCoeff();
    if (largest <= 1e-12) return true;  // no motion
    const long long steps = motionSteps(largest, resolution);
    if (steps > limits::kMaxMotionSteps) return false;  // too long to check: not free
    for (long long i = 1; i <= steps; ++i) {
        const Eigen::VectorXd q = a + (static_cast<double>(i) / double(steps)) * (b - a);
        ++checks;
        if (!scene.withinLimits(q) || context.inCollision(q)) return false;
    }
    return true;
}

}  // namespace sinergia::planning
