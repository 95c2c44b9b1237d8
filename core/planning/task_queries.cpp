#include "core/planning/task_queries.h"

#include "core/collision/collision_context.h"
#include "core/common/error.h"
#include "core/scene/hand_chains.h"
#include "core/planning/path_validator.h"
#include "core/synergy/subspace.h"

#include <algorithm>
#include <random>

namespace sinergia::planning {
namespace {

/// A collision-free combination of both hands' IK solutions and its score: its distance to
/// B_q (with a box) or to `reference`.
struct Candidate {
    Eigen::VectorXd q;
    double score = 0.0;
};

/// Every collision-free combination of both hands' IK solutions for the hand poses, nearest
/// to B_q (with a box) or to `reference` first; empty when there is none.
std::vector<Candidate> configurations(const scene::Scene& scene, const scene::HandChains& chains,
                                      collision::CollisionContext& context, const std::array<Eigen::Isometry3d, 2>& hands,
                                      const Eigen::VectorXd& reference, const synergy::SubspaceBox* box)
{
    std::array<std::vector<model::Ur5Joints>, 2> solutions;
    for (int h = 0; h < 2; ++h) {
        const auto& robot = scene.robots()[size_t(chains.robot(h))];
        const auto& arm = chains.arm(h);
        model::Ur5Joints ref;
        for (int i = 0; i < 6; ++i) ref[size_t(i)] = reference[robot.dofOffset + arm.dofIndices()[size_t(i)]];
        solutions[size_t(h)] = arm.solve(robot.base.inverse() * hands[size_t(h)], ref);
        if (solutions[size_t(h)].empty()) return {};
    }
    std::vector<Candidate> out;
    for (const auto& left : solutions[0]) {
        for (const auto& right : solutions[1]) {
            Eigen::VectorXd q = reference;
            for (int h = 0; h < 2; ++h) {
                const auto& robot = scene.robots()[size_t(chains.robot(h))];
                const auto& s = h == 0 ? left : right;
                for (int i = 0; i < 6; ++i) q[robot.dofOffset + chains.arm(h).dofIndices()[size_t(i)]] = s[size_t(i)];
            }
            if (!scene.withinLimits(q) || context.inCollision(q)) continue;
            const double score = box ? box->project(q).distance : (q - reference).norm();
            out.push_back({std::move(q), score});
        }
    }
    std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
    return out;
}

}  // namespace

TaskQuerySet sampleTaskQueries(const collision::CollisionWorld& world, const scene::TaskDefinition& task,
                               const synergy::SubspaceBox* box, const TaskQueryOptions& options, const StopToken& stop)
{
    if (task.freeMovement) throw InputError("", 0, "--task", "'" + task.name + "' is free movement: it has no goal to plan to");
    if (options.sampled < 1 || options.selected < 1) throw InputError("", 0, "--queries", "need at least one query");
    const scene::Scene& scene = world.scene();
    const scene::HandChains chains(scene);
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
    for (int i = 0; i < options.sampled && !stop.stopRequested(); ++i) {
        if (options.progress && i > 0) options.progress(i, options.sampled);
        ++set.sampled;
        std::array<Eigen::Isometry3d, 2> start, goal;
        for (int h = 0; h < 2; ++h) {
            start[size_t(h)] = scene::perturbPose(startHands[size_t(h)], task.startArea[size_t(h)], task.rotationSpread, rng);
            goal[size_t(h)] = scene::perturbPose(goalHands[size_t(h)], task.goalArea[size_t(h)], task.rotationSpread, rng);
        }
        TaskQuery query;
        query.index = i;
        const std::vector<Candidate> starts = configurations(scene, chains, context, start, startReference, box);
        const std::vector<Candidate> goals = configurations(scene, chains, context, goal, goalReference, box);
        if (starts.empty() || goals.empty()) continue;
        ++set.valid;
        if (!box) {
            // full space: the combination nearest the task's named configuration
            query.start = starts.front().q;
            query.goal = goals.front().q;
            query.startProjected = query.zStart = query.start;
            query.goalProjected = query.zGoal = query.goal;
        } else {
            // c_s and c_g are any members of the task's start and goal sets (every IK
            // combination): take the one nearest B_q whose projection and connecting segment
            // are free, and count the query by the first check its best candidate fails
            set.meanDistance += starts.front().score + goals.front().score;
            enum class Fail { None, Projection, Segment };
            auto firstUsable = [&](const std::vector<Candidate>& candidates, bool isStart, Fail& fail,
                                   synergy::SubspaceProjection& projection) -> const Candidate* {
                fail = Fail::Projection;
                for (const auto& c : candidates) {
                    const synergy::SubspaceProjection p = box->project(c.q);
                    if (!scene.withinLimits(p.point) || context.inCollision(p.point)) continue;
                    const double resolution = scene.motionResolution();
                    std::uint64_t checks = 0;
                    if (isStart ? !segmentFree(world, context, c.q, p.point, resolution, checks)
                                : !segmentFree(world, context, p.point, c.q, resolution, checks)) {
                        fail = Fail::Segment;
                        continue;
                    }
                    fail = Fail::None;
                    projection = p;
                    return &c;
                }
                return nullptr;
            };
            Fail startFail = Fail::None, goalFail = Fail::None;
            synergy::SubspaceProjection ps, pg;
            const Candidate* s = firstUsable(starts, true, startFail, ps);
            const Candidate* g = s ? firstUsable(goals, false, goalFail, pg) : nullptr;
            if (!s || !g) {
                const Fail fail = !s ? startFail : goalFail;
                ++(fail == Fail::Segment ? set.segmentInCollision : set.projectionInCollision);
                continue;
            }
            query.start = s->q;
            query.goal = g->q;
            query.startProjected = ps.point;
            query.goalProjected = pg.point;
            query.zStart = ps.z;
            query.zGoal = pg.z;
            query.distance = ps.distance + pg.distance;
            if (query.distance > options.maxDistance) {
                ++set.tooFar;
                continue;
            }
        }
        ++set.kept;
        kept.push_back(std::move(query));
    }
    if (set.valid > 0) set.meanDistance /= set.valid;
    if (box)
        std::stable_sort(kept.begin(), kept.end(), [](const TaskQuery& a, const TaskQuery& b) { return a.distance < b.distance; });
    if (int(kept.size()) > options.selected) kept.resize(size_t(options.selected));
    set.queries = std::move(kept);
    if (options.progress) options.progress(set.sampled, options.sampled);
    return set;
}

}  // namespace sinergia::planning
