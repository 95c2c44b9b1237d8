// A batch of seeded dual-arm queries with RRTConnect in the full joint space: medians per
// query of planning time, collision checks, tree nodes and path length, and the share of
// planning time per collision check, next to the cost of one isolated check measured here
// (their ratio is the share of planning time spent checking).
// Run: build/bench/bench_planning [runs-per-query = 10] [time-limit-s = 10]

#include "core/collision/collision_context.h"
#include "core/planning/motion_planner.h"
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

double median(std::vector<double> values)
{
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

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
    std::printf("%-32s %8s %12s %12s %10s %12s %10s %12s\n", "query", "success", "median_ms", "median_chk",
                "med_nodes", "med_len_rad", "valid_%", "us_per_check");
    std::vector<double> allTimes;
    for (const auto& [start, goal] : queries) {
        std::vector<double> times, checks, nodes, lengths, valid;
        int solved = 0;
        for (int seed = 1; seed <= runs; ++seed) {
            planning::PlanRequest request;
            request.seed = static_cast<std::uint32_t>(seed);
            request.timeLimit = timeLimit;
            const auto result = planning::planMotion(world, space, registry, *scene->namedConfiguration(start),
                                                     *scene->namedConfiguration(goal), request);
            times.push_back(result.metrics.timeSeconds);
            checks.push_back(double(result.metrics.collisionChecks));
            nodes.push_back(double(result.metrics.treeNodes));
            valid.push_back(result.metrics.validSegments);
            if (result.solved()) {
                ++solved;
                lengths.push_back(result.metrics.lengthRad);
            }
        }
        allTimes.insert(allTimes.end(), times.begin(), times.end());
        const double perCheck = median(checks) > 0 ? median(times) / median(checks) : 0.0;
        std::printf("%-32s %7.0f%% %12.2f %12.0f %10.0f %12.2f %10.1f %12.2f\n", (start + " -> " + goal).c_str(),
                    100.0 * solved / runs, median(times) * 1e3, median(checks), median(nodes), median(lengths),
                    median(valid), perCheck * 1e6);
    }
    std::printf("\nmedian over all runs: %.2f ms\n", median(allTimes) * 1e3);
    return 0;
}
