#include "core/planning/plan_report.h"

#include "core/planning/motion_planner.h"
#include "core/planning/task_planner.h"

namespace sinergia::planning {

nlohmann::json metricsJson(const PlanResult& result)
{
    const auto& m = result.metrics;
    return {{"time_s", m.timeSeconds},
            {"iterations", m.iterations},
            {"tree_nodes", m.treeNodes},
            {"collision_checks", m.collisionChecks},
            {"motion_checks", m.motionChecks},
            {"valid_segments", m.validSegments},
            {"refused_ends", m.refusedEnds},
            {"valid_motions", m.validMotions},
            {"region_change_motions", m.regionChangeMotions},
            {"region_change_valid_motions", m.regionChangeValidMotions},
            {"region_change_collision_checks", m.regionChangeChecks},
            {"length_rad", m.lengthRad},
            {"peak_memory_mb", m.peakMemoryMb},
            {"simplify_time_s", m.simplifySeconds},
            {"simplify_collision_checks", m.simplifyChecks},
            {"length_before_simplify_rad", m.lengthBeforeSimplifyRad}};
}

nlohmann::json taskPlanJson(const TaskPlanResult& result)
{
    nlohmann::json json = metricsJson(result.result);
    json["status"] = planStatusName(result.result.status);
    json["dimension"] = result.dimension;
    json["pmds"] = result.pmds;
    json["path_in_subspace"] = result.pathInSubspace;
    json["winner"] = result.winner;
    json["threads"] = result.threads;
    json["total_collision_checks"] = result.totalCollisionChecks;
    json["total_iterations"] = result.totalIterations;
    json["planning_time_s"] = result.planningSeconds;
    json["connect_time_s"] = result.connectSeconds;
    json["connect_collision_checks"] = result.connectChecks;
    json["waypoints"] = result.result.path.waypoints.size();
    if (result.result.solved()) json["valid"] = result.validation.valid;
    return json;
}

}  // namespace sinergia::planning
