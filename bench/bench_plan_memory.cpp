// Does memory stay flat over many plans in one process? The single-arm query (start -> goal,
// RRTConnect, seeded) planned N times (1000 by default) with simplification, as a long GUI
// session or a bench does; prints the resident set size after the first 10 plans and at the
// end, and every 100 plans.
// Run: build/bench/bench_plan_memory [plans = 1000] [SCENE START GOAL]

#include "core/collision/collision_world.h"
#include "core/planning/motion_planner.h"
#include "core/planning/planner_registry.h"
#include "core/planning/planning_space.h"
#include "core/scene/scene_loader.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace {

/// Current resident set size [MiB] (VmRSS).
double residentMegabytes()
{
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmRSS:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
    return 0.0;
}

}  // namespace

int main(int argc, char** argv)
{
    using namespace sinergia;
    const int plans = argc > 1 ? std::max(20, std::atoi(argv[1])) : 1000;
    const auto scene = scene::loadScene(argc > 4 ? argv[2] : SINERGIA_SOURCE_DIR "/scenes/single_arm/scene.yaml");
    const collision::CollisionWorld world(scene);
    const planning::JointSpace space(*scene);
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    const Eigen::VectorXd start = scene->parseConfiguration(argc > 4 ? argv[3] : "start", "START");
    const Eigen::VectorXd goal = scene->parseConfiguration(argc > 4 ? argv[4] : "goal", "GOAL");
    double first = 0.0;
    int solved = 0;
    for (int i = 1; i <= plans; ++i) {
        planning::PlanRequest request;
        request.seed = std::uint32_t(i);
        request.timeLimit = 5.0;
        request.simplify = true;
        solved += planning::planMotion(world, space, registry, start, goal, request).solved();
        if (i == 10) first = residentMegabytes();
        if (i % 100 == 0) std::printf("after %4d plans: RSS %.1f MiB\n", i, residentMegabytes());
    }
    const double last = residentMegabytes();
    std::printf("%d plans (%d solved): RSS %.1f MiB after 10, %.1f MiB after %d (%+.1f MiB)\n", plans, solved, first, last, plans,
                last - first);
    return 0;
}
