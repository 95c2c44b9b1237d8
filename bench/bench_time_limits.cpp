// Do time limits hold? Every registry planner on a query it cannot solve (point robots whose
// goals lie behind a wall), so that each run lasts its whole time limit: the wall clock of
// planMotion against the limit, per planner, in a 3-D and a 12-D space and with a fine motion
// resolution (long motion checks). The issue's criterion: at most 10% + 50 ms over the limit.
// "solve" is the planner's own time (PlannerInstance::run); the rest is reading its trees
// (getPlannerData) and freeing them.
// Run: build/bench/bench_time_limits [time-limit-s = 1] [runs = 2] [settings = 3]

#include "core/collision/collision_world.h"
#include "core/planning/motion_planner.h"
#include "core/planning/planner_registry.h"
#include "core/planning/planning_space.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/velocity_partition.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {
using namespace sinergia;
namespace fs = std::filesystem;

/// A point robot: three prismatic joints (x, y, z in [-1, 1] m) carrying a small sphere.
const char* kPointRobot = R"(<?xml version="1.0"?>
<robot name="point">
  <link name="base"/>
  <link name="lx"/>
  <link name="ly"/>
  <link name="body"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="x" type="prismatic"><parent link="base"/><child link="lx"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="y" type="prismatic"><parent link="lx"/><child link="ly"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="z" type="prismatic"><parent link="ly"/><child link="body"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>
)";

/// `robots` point robots 5 m apart along y, each with a wall at x = 0 between its start
/// (x = -0.5) and goal (x = +0.5): no path exists.
std::string writeScene(const fs::path& folder, int robots, double resolution)
{
    fs::create_directories(folder);
    std::ofstream(folder / "point.urdf") << kPointRobot;
    std::ofstream scene(folder / ("walls-" + std::to_string(robots) + "-" + std::to_string(resolution) + ".yaml"));
    scene << "scene: walls\nmotion_resolution: " << resolution << "\nrobots:\n";
    for (int r = 0; r < robots; ++r) scene << "  - {name: p" << r << ", urdf: point.urdf, base: {position: [0, " << 5 * r << ", 0]}}\n";
    scene << "obstacles:\n  - {name: wall, shape: box, size: [0.02, " << 5 * robots + 4 << ", 4], pose: {position: [0, "
          << 2.5 * (robots - 1) << ", 0]}}\nconfigurations:\n  start: [";
    for (int r = 0; r < robots; ++r) scene << (r ? ", " : "") << "-0.5, 0, 0";
    scene << "]\n  goal: [";
    for (int r = 0; r < robots; ++r) scene << (r ? ", " : "") << "0.5, 0, 0";
    scene << "]\n";
    return (folder / ("walls-" + std::to_string(robots) + "-" + std::to_string(resolution) + ".yaml")).string();
}

}  // namespace

int main(int argc, char** argv)
{
    const double limit = argc > 1 ? std::atof(argv[1]) : 1.0;
    const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 2;
    const fs::path folder = fs::temp_directory_path() / ("sinergia-bench-time-" + std::to_string(::getpid()));
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
    struct Setting {
        const char* name;
        int robots;
        double resolution;
    };
    const Setting all[] = {{"3-D", 1, 0.02}, {"12-D", 4, 0.02}, {"12-D fine (1e-4)", 4, 1e-4}};
    const std::vector<Setting> settings(all, all + (argc > 3 ? std::max(1, std::min(3, std::atoi(argv[3]))) : 3));
    std::printf("time limit %.3f s, %d runs per planner and space; overshoot = wall clock of planMotion / limit - 1\n", limit, runs);
    std::printf("%-12s %-18s %10s %10s %8s %10s %10s\n", "planner", "space", "worst [s]", "overshoot", "holds", "solve [s]", "nodes");
    int failures = 0;
    for (const Setting& setting : settings) {
        const auto scene = scene::loadScene(writeScene(folder, setting.robots, setting.resolution));
        const collision::CollisionWorld world(scene);
        const planning::JointSpace space(*scene);
        const Eigen::VectorXd start = *scene->namedConfiguration("start"), goal = *scene->namedConfiguration("goal");
        for (const auto& name : registry.names()) {
            double worst = 0.0, solve = 0.0;
            std::uint64_t nodes = 0;
            for (int run = 0; run < runs; ++run) {
                planning::PlanRequest request;
                request.planner = name;
                request.seed = std::uint32_t(run + 1);
                request.timeLimit = limit;
                if (registry.find(name)->field != planning::PlannerInfo::Field::None)  // a field along start -> goal
                    request.synergyField = std::make_shared<const synergy::VelocityPartition>(
                        synergy::uniformPartition(scene->jointNames(), scene->lowerLimits(), scene->upperLimits(), goal - start));
                const auto begin = std::chrono::steady_clock::now();
                const planning::PlanResult result = planning::planMotion(world, space, registry, start, goal, request);
                const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
                if (wall > worst) {
                    worst = wall;
                    solve = result.metrics.timeSeconds;
                    nodes = result.metrics.treeNodes;
                }
                if (result.solved()) std::printf("  %s solved an unsolvable query?\n", name.c_str());
            }
            const bool holds = worst <= 1.1 * limit + 0.05;
            failures += !holds;
            std::printf("%-12s %-18s %10.3f %9.1f%% %8s %10.3f %10llu\n", name.c_str(), setting.name, worst,
                        100.0 * (worst / limit - 1.0), holds ? "yes" : "NO", solve, static_cast<unsigned long long>(nodes));
            std::fflush(stdout);
        }
    }
    std::error_code ignored;
    fs::remove_all(folder, ignored);
    std::printf("%d planner/space pairs over 10%% + 50 ms\n", failures);
    return failures == 0 ? 0 : 1;
}
