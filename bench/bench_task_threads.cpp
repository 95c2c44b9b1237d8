// Task plans (seed 001, §III-B: one planner instance per query, the first to solve wins) on one
// thread and on two: the median wall time of each task and planner in the full joint space,
// their ratio (one thread / two: above 1, the second thread pays), and whether the two runs of
// each seed found the same winner, path length and counts (they should: the instances run in
// rounds and the first to solve in query order wins, for any number of threads).
// Run: build/bench/bench_task_threads [seeds = 20] [time-limit-s = 10]

#include "core/common/statistics.h"
#include "core/planning/planner_registry.h"
#include "core/planning/scene_task_plan.h"
#include "core/scene/scene_loader.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace sinergia;

int main(int argc, char** argv)
{
    const int seeds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
    const double timeLimit = argc > 2 ? std::atof(argv[2]) : 10.0;
    auto scene = scene::loadScene(SINERGIA_SOURCE_DIR "/scenes/dual_arm/scene.yaml");
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    const std::vector<std::string> tasks = {"assembly", "pouring", "box", "bottle"};
    const std::vector<std::string> planners = {"RRTConnect", "RRT", "KPIECE1", "BiTRRT"};
    std::printf("bench_task_threads: dual_arm, full joint space, 100 queries sampled, 10 planned, %d seeds, time limit %.1f s\n",
                seeds, timeLimit);
    std::printf("%-10s %-11s %9s %12s %12s %8s %9s\n", "task", "planner", "solved", "1 thread ms", "2 threads ms", "ratio",
                "same");
    std::vector<double> ratios;
    int same = 0, compared = 0;
    for (const std::string& task : tasks)
        for (const std::string& planner : planners) {
            std::vector<double> times[2];
            int solved = 0, rowSame = 0;
            for (int seed = 1; seed <= seeds; ++seed) {
                planning::TaskQueryOptions queries;
                queries.seed = static_cast<std::uint32_t>(seed);
                planning::TaskPlanResult result[2];
                for (int t = 0; t < 2; ++t) {
                    planning::TaskPlanRequest request;
                    request.plan.planner = planner;
                    request.plan.seed = static_cast<std::uint32_t>(seed);
                    request.plan.timeLimit = timeLimit;
                    request.threads = t + 1;
                    const auto plan = planning::planSceneTask(*scene, task, nullptr, 0, queries, request, registry);
                    if (!plan.result) continue;
                    result[t] = *plan.result;
                    times[t].push_back(result[t].result.metrics.timeSeconds * 1e3);
                }
                solved += result[0].result.status == planning::PlanStatus::Exact;
                ++compared;
                const bool alike = result[0].winner == result[1].winner && result[0].result.status == result[1].result.status &&
                        result[0].result.metrics.lengthRad == result[1].result.metrics.lengthRad &&
                        result[0].totalCollisionChecks == result[1].totalCollisionChecks &&
                        result[0].totalIterations == result[1].totalIterations;
                same += alike;
                rowSame += alike;
            }
            const double one = median(times[0]), two = median(times[1]);
            const double ratio = two > 0 ? one / two : 0.0;
            ratios.push_back(ratio);
            std::printf("%-10s %-11s %5d/%-3d %12.2f %12.2f %8.2f %5d/%-3d\n", task.c_str(), planner.c_str(), solved, seeds, one,
                        two, ratio, rowSame, seeds);
        }
    std::printf("\nmedian ratio over the rows %.2f; the same result on one and two threads in %d of %d runs\n", median(ratios),
                same, compared);
    return 0;
}
