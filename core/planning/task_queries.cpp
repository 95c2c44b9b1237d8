#include "core/planning/task_queries.h"

#include "core/collision/collision_context.h"
#include "core/common/error.h"
#include "core/demos/hand_chains.h"
#include "core/planning/path_validator.h"
#include "core/synergy/subspace.h"

#include <algorithm>
#include <random>

namespace sinergia::planning {
namespace {

/// The collision-free combination of both hands' IK solutions for the hand poses, nearest
/// to B_q (with a box) or to `reference`; false when there is none.
bool bestConfiguration(const scene::Scene& scene, const demos::HandChains& chains, collision::CollisionContext& context,
                       const std::array<Eigen::Isometry3d, 2>& hands, const Eigen::VectorXd& reference,
                       const synergy::SubspaceBox* box, Eigen::VectorXd& best, double& bestScore)
{
    std::array<std::vector<model::Ur5Joints>, 2> solutions;
    for (int h = 0; h < 2; ++h) {
        const auto& robot = scene.robots()[size_t(chains.robot(h))];
        const auto& arm = chains.arm(h);
        model::Ur5Joints ref;
        for (int i = 0; i < 6; ++i) ref[size_t(i)] = reference[robot.dofOffset + arm.dofIndices()[size_t(i)]];
        solutions[size_t(h)] = arm.solve(robot.base.inverse() * hands[size_t(h)], ref);
        if (solutions[size_t(h)].empty()) return false;
    }
    bool found = false;
    bestScore = std::numeric_limits<double>::infinity();
    for (const auto& left : solutions[0]) {
        for (const auto& right : solutions[1]) {
            Eigen::VectorXd q = reference;
            for (int h = 0; h < 2; ++h) {
                const auto& robot = scene.robots()[size_t(chains.robot(h))];
                const auto& s = h == 0 ? left : right;
                for (int i = 0; i < 6; ++i) q[robot.dofOffset + chains.arm(h).dofIndices()[size_t(i)]] = s[size_t(i)];
            }
            const double score = box ? box->project(q).distance : (q - reference).norm();
            if (score >= bestScore || !scene.withinLimits(q) || context.inCollision(q)) continue;
            best = q;
            bestScore = score;
            found = true;
        }
    }
    return found;
}

bool segmentFree(const collision::CollisionWorld& world, const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
    JointPath path;
    path.jointNames = world.scene().jointNames();
    path.waypoints = {a, b};
    return validatePath(world, path, world.scene().motionResolution()).valid;
}

}  // namespace

TaskQuerySet sampleTaskQueries(const collision::CollisionWorld& world, const scene::TaskDefinition& task,
                               const synergy::SubspaceBox* box, const TaskQueryOptions& options)
{
    if (task.freeMovement) throw InputError("", 0, "--task", "'" + task.name + "' is free movement: it has no goal to plan to");
    if (options.sampled < 1 || options.selected < 1) throw InputError("", 0, "--queries", "need at least one query");
    const scene::Scene& scene = world.scene();
    const demos::HandChains chains(scene);
    collision::CollisionContext context(world);
    const Eigen::VectorXd startReference = *scene.namedConfiguration(task.startConfiguration);
    const Eigen::VectorXd goalReference = *scene.namedConfiguration(task.goalConfiguration);
    std::array<Eigen::Isometry3d, 2> startHands, goalHands;
    for (int h = 0; h < 2; ++h) {
        startHands[size_t(h)] = chains.handPose(h, startReference);
        goalHands[size_t(h)] = chains.handPose(h, goalReference);
    }

    TaskQuerySet set;
    std::mt19937 rng(options.seed);
    std::vector<TaskQuery> kept;
    for (int i = 0; i < options.sampled; ++i) {
        ++set.sampled;
        std::array<Eigen::Isometry3d, 2> start, goal;
        for (int h = 0; h < 2; ++h) {
            start[size_t(h)] = demos::perturbPose(startHands[size_t(h)], task.startArea[size_t(h)], task.rotationSpread, rng);
            goal[size_t(h)] = demos::perturbPose(goalHands[size_t(h)], task.goalArea[size_t(h)], task.rotationSpread, rng);
        }
        TaskQuery query;
        query.index = i;
        double ds = 0.0, dg = 0.0;
        if (!bestConfiguration(scene, chains, context, start, startReference, box, query.start, ds) ||
            !bestConfiguration(scene, chains, context, goal, goalReference, box, query.goal, dg))
            continue;
        ++set.valid;
        if (box) {
            const synergy::SubspaceProjection ps = box->project(query.start), pg = box->project(query.goal);
            query.startProjected = ps.point;
            query.goalProjected = pg.point;
            query.zStart = ps.z;
            query.zGoal = pg.z;
            query.distance = ps.distance + pg.distance;
            set.meanDistance += query.distance;
            if (query.distance > options.maxDistance) {
                ++set.tooFar;
                continue;
            }
            if (!scene.withinLimits(ps.point) || !scene.withinLimits(pg.point) || context.inCollision(ps.point) ||
                context.inCollision(pg.point)) {
                ++set.projectionInCollision;
                continue;
            }
            if (!segmentFree(world, query.start, ps.point) || !segmentFree(world, pg.point, query.goal)) {
                ++set.segmentInCollision;
                continue;
            }
        } else {
            query.startProjected = query.zStart = query.start;
            query.goalProjected = query.zGoal = query.goal;
        }
        ++set.kept;
        kept.push_back(std::move(query));
    }
    if (set.valid > 0) set.meanDistance /= set.valid;
    if (box)
        std::stable_sort(kept.begin(), kept.end(), [](const TaskQuery& a, const TaskQuery& b) { return a.distance < b.distance; });
    if (int(kept.size()) > options.selected) kept.resize(size_t(options.selected));
    set.queries = std::move(kept);
    return set;
}

}  // namespace sinergia::planning
