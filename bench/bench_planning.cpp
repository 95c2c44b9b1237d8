// A batch of seeded dual-arm queries with RRTConnect in the full joint space: medians per
// query of planning time, collision checks, tree nodes and path length, and the share of
// planning time per collision check, next to the cost of one isolated check measured here
// (their ratio is the share of planning time spent checking); and the same runs with motions
// checked in order along them, the baseline of the default halving order (in-order / halving).
// Run: build/bench/bench_planning [runs-per-query = 10] [time-limit-s = 10]

#include "core/collision/collision_context.h"
#include "core/planning/motion_planner.h"
#include "core/common/statistics.h"
#include "core/planning/planner_registry.h"
#include "core/planning/planning_space.h"
#include "core/scene/scene_loader.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {
using namespace sinergia;

/// Mean cost of one collision check [s] over the configurations a planner visits: the
/// named ones, repeated.
double checkCost(const collision::CollisionWorld& world)
{
    collision::CollisionContext context(world);
    const auto& named = world.scene().namedConfigurations();
    const int repeats = 2000;
    const auto begin = std::chrono::steady_clock::now();
    int colliding = 0;
    for (int r = 0; r < repeats; ++r) colliding += context.inCollision(named[r % named.size()].second);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return seconds / repeats + 0.0 * colliding;
}

}  // namespace

int main(int argc, char** argv)
{
    const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
    const double timeLimit = argc > 2 ? std::atof(argv[2]) : 10.0;
    auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml");
    collision::CollisionWorld world(scene);
    planning::JointSpace space(*scene);
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    const std::vector<std::pair<std::string, std::string>> queries = {
        {"home", "assembly_goal"}, {"assembly_start", "assembly_goal"}, {"pouring_start", "pouring_goal"},
        {"box_start", "box_goal"}, {"bottle_start", "bottle_goal"},     {"free_start", "free_goal"}};

    const double cost = checkCost(world);
#ifdef NDEBUG
    const char* build = "Release";
#else
    const char* build = "Debug (figures not representative)";
#endif
    std::printf("bench_planning: RRTConnect, dual_arm, %d seeded runs per query, time limit %.1f s, %s build\n", runs,
                timeLimit, build);
    std::printf("one collision check: %.2f us (mean over the named configurations)\n\n", cost * 1e6);
    std::printf("%-32s %8s %12s %12s %10s %12s %10s %12s %14s %10s %10s\n", "query", "success", "median_ms", "median_chk",
                "med_nodes", "med_len_rad", "valid_%", "us_per_check", "in_order_chk", "chk_ratio", "ms_ratio");
    struct Figures {
        std::vector<double> times, checks, nodes, lengths, valid;
        int solved = 0;
    };
    // the same runs with the motions' states checked in order along them: the baseline of the
    // halving order (the same plans; the ratios are in-order / halving)
    auto runQuery = [&](const std::string& start, const std::string& goal, planning::MotionCheckOrder order) {
        Figures f;
        for (int seed = 1; seed <= runs; ++seed) {
            planning::PlanRequest request;
            request.seed = static_cast<std::uint32_t>(seed);
            request.timeLimit = timeLimit;
            request.motionOrder = order;
            const auto result = planning::planMotion(world, space, registry, *scene->namedConfiguration(start),
                                                     *scene->namedConfiguration(goal), request);
            f.times.push_back(result.metrics.timeSeconds);
            f.checks.push_back(double(result.metrics.collisionChecks));
            f.nodes.push_back(double(result.metrics.treeNodes));
            f.valid.push_back(result.metrics.validSegments);
            if (result.solved()) {
                ++f.solved;
                f.lengths.push_back(result.metrics.lengthRad);
            }
        }
        return f;
    };
    std::vector<double> allTimes, allInOrder;
    for (const auto& [start, goal] : queries) {
        const Figures f = runQuery(start, goal, planning::MotionCheckOrder::Halving);
        const Figures base = runQuery(start, goal, planning::MotionCheckOrder::InOrder);
        allTimes.insert(allTimes.end(), f.times.begin(), f.times.end());
        allInOrder.insert(allInOrder.end(), base.times.begin(), base.times.end());
        const double perCheck = median(f.checks) > 0 ? median(f.times) / median(f.checks) : 0.0;
        std::printf("%-32s %7.0f%% %12.2f %12.0f %10.0f %12.2f %10.1f %12.2f %14.0f %10.2f %10.2f\n", (start + " -> " + goal).c_str(),
                    100.0 * f.solved / runs, median(f.times) * 1e3, median(f.checks), median(f.nodes), median(f.lengths),
                    median(f.valid), perCheck * 1e6, median(base.checks), median(base.checks) / std::max(1.0, median(f.checks)),
                    median(base.times) / std::max(1e-12, median(f.times)));
    }
    std::printf("\nmedian over all runs: %.2f ms (motions checked in order: %.2f ms, %.2fx)\n", median(allTimes) * 1e3,
                median(allInOrder) * 1e3, median(allInOrder) / std::max(1e-12, median(allTimes)));
    return 0;
}
