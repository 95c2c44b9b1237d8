#include "core/experiments/plan_query.h"

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/planning/path_validator.h"
#include "core/planning/plan_report.h"
#include "core/planning/planner_registry.h"
#include "core/planning/planning_space.h"
#include "core/planning/sector_space.h"
#include "core/planning/synergy_field.h"
#include "core/planning/synergy_space.h"
#include "core/scene/scene.h"

#include <functional>
#include <memory>

namespace sinergia::experiments {
namespace {

/// The outcome of a plan made directly (not through task queries): its status, metrics and path.
void adoptDirect(PlanOutcome& out, planning::PlanResult result)
{
    out.status = result.status;
    out.message = result.message;
    out.motionResolution = result.motionResolution;
    out.usedParams = result.usedParams;
    out.metrics.update(planning::metricsJson(result));
    out.path = result.path;
    out.direct = std::move(result);
}

using planning::PlanStatus;

nlohmann::json queriesJson(const planning::TaskQuerySet& queries)
{
    return {{"queries_sampled", queries.sampled},
            {"queries_valid", queries.valid},
            {"queries_kept", queries.kept},
            {"queries_planned", queries.queries.size()},
            {"queries_rejected",
             {{"too_far", queries.tooFar},
              {"projection_in_collision", queries.projectionInCollision},
              {"segment_in_collision", queries.segmentInCollision}}},
            {"mean_distance_to_subspace", queries.meanDistance}};
}

/// The outcome of a run of the parallel task planner.
void takeTaskResult(PlanOutcome& out, planning::TaskPlanResult result)
{
    out.status = result.result.status;
    out.message = result.result.message;
    out.motionResolution = result.result.motionResolution;
    out.usedParams = result.result.usedParams;
    out.metrics.update(planning::taskPlanJson(result));
    if (result.result.solved() && !result.validation.valid) {
        out.status = PlanStatus::InvalidPath;
        out.message = result.validation.reason;
        out.metrics["invalid_reason"] = result.validation.reason;
    }
    out.path = result.result.path;
    out.task = std::move(result);
}

/// Why `q` cannot be joined to its projection onto B_q, or "".
std::string whyNotJoined(const collision::CollisionWorld& world, collision::CollisionContext& context, const scene::Scene& scene,
                         const Eigen::VectorXd& q, const Eigen::VectorXd& projected, bool fromQ, const std::string& onto = "B_q")
{
    if (!scene.withinLimits(q)) return "is outside the joint limits";
    if (context.inCollision(q)) return "is in collision";
    if (!scene.withinLimits(projected)) return "projects onto " + onto + " outside the joint limits";
    if (context.inCollision(projected)) return "projects onto " + onto + " in collision";
    std::uint64_t checks = 0;
    const bool free = fromQ ? planning::segmentFree(world, context, q, projected, scene.motionResolution(), checks)
                            : planning::segmentFree(world, context, projected, q, scene.motionResolution(), checks);
    return free ? "" : "cannot be joined to its projection onto " + onto + " (the segment collides)";
}

/// Plans `member` (its start, goal and their projections set) as a task query of one member.
void planMember(PlanOutcome& out, const collision::CollisionWorld& world, const planning::PlanningSpace& space,
                const planning::PlannerRegistry& registry, planning::TaskQuery member, const PlanQuery& query, const StopToken& stop);

planning::TaskPlanRequest taskRequest(const PlanQuery& query)
{
    planning::TaskPlanRequest request;
    request.plan = query.plan;
    request.threads = query.threads;
    request.progress = query.progress;
    return request;
}

/// An end of a point-to-point run moved onto the space: the configuration, the space's
/// coordinates of it and how far it moved [rad].
struct Projected {
    Eigen::VectorXd point, z;
    double distance = 0.0;
};

/// Point to point in a subspace or steering space: from the start's projection to the goal's,
/// joined to them by straight segments, as a task query of one member. An end that is invalid, or
/// whose projection cannot be joined to it, makes the run invalid_start / invalid_goal; with
/// `rootUnjoined` (a space whose coordinates are the configuration) such an end that is valid
/// itself roots its tree instead (metrics start_snapped, goal_snapped).
void planBetweenProjections(PlanOutcome& out, const collision::CollisionWorld& world, const planning::PlanningSpace& space,
                            const planning::PlannerRegistry& registry, const PlanQuery& query, const StopToken& stop,
                            const std::function<Projected(const Eigen::VectorXd&)>& project, const std::string& onto, bool rootUnjoined)
{
    const scene::Scene& scene = world.scene();
    out.space = space.kind();
    out.motionResolution = scene.motionResolution();
    registry.resolve(query.plan.planner, query.plan.params);  // bad input before any check
    collision::CollisionContext context(world);
    planning::TaskQuery member;
    member.start = query.start;
    member.goal = query.goal;
    for (int end = 0; end < 2; ++end) {
        const Eigen::VectorXd& q = end == 0 ? query.start : query.goal;
        Projected p = project(q);
        std::string why = whyNotJoined(world, context, scene, q, p.point, end == 0, onto);
        const bool valid = scene.withinLimits(q) && !context.inCollision(q);
        if (rootUnjoined) out.metrics[end == 0 ? "start_snapped" : "goal_snapped"] = why.empty();
        if (!why.empty() && rootUnjoined && valid) {
            p = {q, q, 0.0};
            why.clear();
        }
        if (!why.empty()) {
            out.status = end == 0 ? PlanStatus::InvalidStart : PlanStatus::InvalidGoal;
            out.message = std::string(end == 0 ? "start " : "goal ") + why;
            return;
        }
        (end == 0 ? member.startProjected : member.goalProjected) = p.point;
        (end == 0 ? member.zStart : member.zGoal) = p.z;
        member.distance += p.distance;
    }
    planMember(out, world, space, registry, member, query, stop);
}

/// Point to point in the sector synergy space (SEED_SPECS S5.6): from the start with its arms
/// on its sector's B_p to the goal's likewise. A start or goal that cannot be snapped to its
/// sector's B_p (its projection or the straight segment collides: a grasp 5 mm from its object)
/// roots its tree itself; the trees' other states are all projected.
void planInSectors(PlanOutcome& out, const collision::CollisionWorld& world, const planning::PlannerRegistry& registry,
                   const PlanQuery& query, const StopToken& stop)
{
    const planning::SectorSpace space(world.scene(), *query.sectors, query.sectorDraw, query.sectorKernelWidth);
    planBetweenProjections(out, world, space, registry, query, stop, [&space](const Eigen::VectorXd& q) {
        const Eigen::VectorXd p = space.projected(q);
        return Projected{p, p, (q - p).norm()};
    }, "its sector's B_p", true);
    if (out.queries && !out.queries->queries.empty()) {
        out.metrics["start_sector"] = space.sector(out.queries->queries.front().startProjected);
        out.metrics["goal_sector"] = space.sector(out.queries->queries.front().goalProjected);
    }
}

void planMember(PlanOutcome& out, const collision::CollisionWorld& world, const planning::PlanningSpace& space,
                const planning::PlannerRegistry& registry, planning::TaskQuery member, const PlanQuery& query, const StopToken& stop)
{
    planning::TaskQuerySet queries;
    queries.sampled = queries.valid = queries.kept = 1;
    queries.meanDistance = member.distance;
    queries.queries.push_back(std::move(member));
    takeTaskResult(out, planning::planTask(world, space, registry, queries, taskRequest(query), stop));
    out.queries = std::move(queries);
}

void planPointToPoint(PlanOutcome& out, const scene::Scene& scene, const planning::PlannerRegistry& registry,
                      const PlanQuery& query, const StopToken& stop)
{
    for (const auto* q : {&query.start, &query.goal})
        if (q->size() != scene.dofCount())
            throw InputError("", 0, q == &query.start ? "start" : "goal",
                             "has " + std::to_string(q->size()) + " values; the scene has " + std::to_string(scene.dofCount()) + " joints");
    const collision::CollisionWorld world(scene.shared_from_this());
    if (query.sectors) {
        planInSectors(out, world, registry, query, stop);
        return;
    }
    if (!query.basis) {
        const planning::JointSpace space(scene);
        out.space = space.kind();
        adoptDirect(out, planning::planMotion(world, space, registry, query.start, query.goal, query.plan, stop, query.progress));
        return;
    }
    // in B_q: one query whose members are the start and the goal themselves
    const planning::SynergySpace space(scene, *query.basis, query.pmds);
    planBetweenProjections(out, world, space, registry, query, stop, [&space](const Eigen::VectorXd& q) {
        const synergy::SubspaceProjection p = space.box().project(q);
        return Projected{p.point, p.z, p.distance};
    }, "B_q", false);
}

void planMultiGoal(PlanOutcome& out, const scene::Scene& scene, const planning::PlannerRegistry& registry, const PlanQuery& query,
                   const StopToken& stop)
{
    if (query.start.size() != scene.dofCount())
        throw InputError("", 0, "start", "has " + std::to_string(query.start.size()) + " values; the scene has " +
                                             std::to_string(scene.dofCount()) + " joints");
    if (query.goals.empty()) throw InputError("", 0, "goals", "a multi-goal query needs at least one goal");
    for (size_t k = 0; k < query.goals.size(); ++k)
        if (query.goals[k].size() != scene.dofCount())
            throw InputError("", 0, "goals[" + std::to_string(k) + "]", "has " + std::to_string(query.goals[k].size()) + " values");
    const collision::CollisionWorld world(scene.shared_from_this());
    const planning::JointSpace space(scene);
    out.space = space.kind();
    planning::PlanResult result =
        planning::planMotionToGoals(world, space, registry, query.start, query.goals, query.plan, stop, query.progress);
    out.metrics["goals"] = query.goals.size();
    out.metrics["goal_index"] = result.goalIndex;
    adoptDirect(out, std::move(result));
}

const scene::TaskDefinition& findTask(const scene::Scene& scene, const std::string& name)
{
    if (const scene::TaskDefinition* task = scene.task(name)) return *task;
    std::string known;
    for (const auto& t : scene.tasks()) known += (known.empty() ? "" : ", ") + t.name;
    throw InputError("", 0, "task", "no task '" + name + "' in the scene (tasks: " + (known.empty() ? "none" : known) + ")");
}

void planTaskQueries(PlanOutcome& out, const scene::Scene& scene, const planning::PlannerRegistry& registry,
                     const PlanQuery& query, const StopToken& stop)
{
    const scene::TaskDefinition& task = findTask(scene, query.task);
    registry.resolve(query.plan.planner, query.plan.params);  // bad input before the queries are sampled
    const collision::CollisionWorld world(scene.forTask(task));
    std::unique_ptr<planning::SynergySpace> subspace, chooser;
    if (query.basis) subspace = std::make_unique<planning::SynergySpace>(scene, *query.basis, query.pmds);
    else if (query.queryBasis) chooser = std::make_unique<planning::SynergySpace>(scene, *query.queryBasis);
    const planning::JointSpace joints(scene);
    const planning::PlanningSpace& space = subspace ? static_cast<const planning::PlanningSpace&>(*subspace) : joints;
    out.space = space.kind();
    out.motionResolution = scene.motionResolution();
    planning::TaskQueryOptions options = query.queries;
    options.seed = query.plan.seed;
    const synergy::SubspaceBox* box = subspace ? &subspace->box() : chooser ? &chooser->box() : nullptr;
    planning::TaskQuerySet queries = planning::sampleTaskQueries(world, task, box, options, stop);
    if (!subspace)
        for (auto& q : queries.queries) {  // the full space plans from c_s to c_g themselves
            q.startProjected = q.zStart = q.start;
            q.goalProjected = q.zGoal = q.goal;
        }
    out.metrics.update(queriesJson(queries));
    if (queries.queries.empty() || stop.stopRequested()) {
        out.status = stop.stopRequested() ? PlanStatus::Cancelled : PlanStatus::NoQuery;
        out.message = stop.stopRequested() ? "cancelled while sampling the task queries"
                                           : "no sampled query was collision-free (with its projections) near the subspace";
        out.queries = std::move(queries);
        return;
    }
    takeTaskResult(out, planning::planTask(world, space, registry, queries, taskRequest(query), stop));
    out.queries = std::move(queries);
}

void planNewTaskQuery(PlanOutcome& out, const scene::Scene& scene, const planning::PlannerRegistry& registry,
                      const PlanQuery& query, const StopToken& stop)
{
    const scene::TaskDefinition& task = findTask(scene, query.task);
    if (!query.free) throw InputError("", 0, "free", "the new-task procedure needs a Free-movement basis");
    if (query.library.empty()) throw InputError("", 0, "library", "the new-task procedure needs demonstrated bases to choose from");
    registry.resolve(query.plan.planner, query.plan.params);
    std::vector<std::string> names;
    for (const auto& b : query.library) names.push_back(b.name);
    NewTaskRequest request;
    request.plan = taskRequest(query);
    request.queries = query.queries;
    request.queries.seed = query.plan.seed;
    NewTaskResult result = planNewTask(scene, task, registry, *query.free, query.freeName, query.library, names, request, stop);
    const bool chosen = !result.chosen.empty();
    takeTaskResult(out, chosen ? result.withChosen : result.withFree);
    out.space = "synergy subspace";
    if (stop.stopRequested() && !out.solved()) out.status = PlanStatus::Cancelled;
    out.metrics["chosen_basis"] = result.chosen;
    out.metrics["with_free"] = planning::taskPlanJson(result.withFree);
    out.metrics["with_free"]["queries_kept"] = result.queriesFree;
    if (chosen) out.metrics["queries_kept"] = result.queriesChosen;
    nlohmann::json ranking = nlohmann::json::array();
    for (const auto& r : result.ranking) ranking.push_back({{"basis", r.name}, {"likeness", r.likeness}, {"log_likeness", r.logLikeness}});
    out.metrics["ranking"] = ranking;
    out.message = chosen ? "most alike: " + result.chosen : "the Free-movement plan did not succeed; no basis chosen";
    out.newTask = std::move(result);
}

}  // namespace

PlanOutcome runPlanQuery(const scene::Scene& scene, const planning::PlannerRegistry& registry, const PlanQuery& query,
                         const StopToken& stop)
{
    if (!(query.plan.timeLimit > 0.0)) throw InputError("", 0, "time-limit", "must be positive");
    if (query.motionResolution < 0.0) throw InputError("", 0, "resolution", "must be positive");
    const std::shared_ptr<const scene::Scene> checked =
        query.motionResolution > 0.0 ? scene.withMotionResolution(query.motionResolution) : scene.shared_from_this();
    // the FOS planners follow the partition Q_P is measured against, unless told another
    PlanQuery run = query;
    if (!run.plan.synergyField && run.partition)
        run.plan.synergyField = std::shared_ptr<const synergy::VelocityPartition>(std::shared_ptr<void>(), run.partition);  // borrowed
    PlanOutcome out;
    switch (run.kind) {
    case PlanQuery::Kind::PointToPoint: planPointToPoint(out, *checked, registry, run, stop); break;
    case PlanQuery::Kind::Task: planTaskQueries(out, *checked, registry, run, stop); break;
    case PlanQuery::Kind::NewTask: planNewTaskQuery(out, *checked, registry, run, stop); break;
    case PlanQuery::Kind::MultiGoal: planMultiGoal(out, *checked, registry, run, stop); break;
    }
    out.metrics["space"] = out.space;
    out.metrics["motion_resolution"] = out.motionResolution;
    out.metrics["motion_order"] = planning::motionCheckOrderName(query.plan.motionOrder);
    out.metrics["metric"] = planning::jointMetricName(query.plan.metric);
    if (out.status != PlanStatus::Exact && out.status != PlanStatus::Approximate) out.path = {};
    if (out.solved() && out.path.waypoints.size() >= 2) out.metrics["path_collision_checks"] = out.path.checkedStates(out.motionResolution);
    if (query.partition && out.solved() && out.path.waypoints.size() >= 2 && out.path.lengthL1() > 0) {
        out.humanLikeness = synergy::humanLikeness(*query.partition, out.path.waypoints, out.path.jointNames);
        out.metrics["human_likeness"] = out.humanLikeness->index;
        // what FOSRRTstar minimises, for every planner (in joint space, at the motion resolution)
        const planning::JointSpace joints(*checked);
        const planning::SynergyField field(*query.partition, joints, checked->jointNames());
        out.metrics["upstream_criterion"] = planning::upstreamCriterion(field, out.path.waypoints, checked->motionResolution());
    }
    return out;
}

}  // namespace sinergia::experiments
