// Kautham's own demo problems (../shared/data/kautham), each query planned as Kautham would
// plan it (its planner, parameters and controls; `plan PROBLEM.xml --query N`) with 20 seeds:
// median planning time, collision checks and time per check; and Sinergia's motion-check step
// beside Kautham's (OMPL's longest valid segment), so densities can be compared. Each query
// runs twice: at Kautham's step as the largest joint change (at most OMPL's states per segment)
// and at step / sqrt(dof) (at least OMPL's states on every segment: its Euclidean step).
// Run: build/bench/bench_kautham [seeds = 20] [problem name filter]

#include "core/common/statistics.h"
#include "core/experiments/plan_query.h"
#include "core/interop/kautham_import.h"
#include "core/planning/planner_registry.h"
#include "core/scene/kautham_problem.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <tuple>
#include <vector>

int main(int argc, char** argv)
{
    using namespace sinergia;
    const int seeds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
    const std::string only = argc > 2 ? argv[2] : "";
    const std::string root = SINERGIA_SOURCE_DIR "/../shared/data/kautham/demos/OMPL_geo_demos";
    const std::vector<std::string> problems = {"UR5/ur5_table.xml",          "Synergies/artificialRRT.xml",
                                               "Synergies/artificialRRTStar.xml", "Synergies/artificialVFRRT.xml",
                                               "Synergies/ellipseRRTStar.xml", "Synergies/ellipseVFRRT.xml"};
    if (!std::filesystem::exists(root)) {
        std::fprintf(stderr, "bench_kautham: %s not found (../shared beside the clone)\n", root.c_str());
        return 2;
    }
    const auto registry = planning::PlannerRegistry::withOmplPlanners();
#ifdef NDEBUG
    const char* build = "Release";
#else
    const char* build = "Debug (figures not representative)";
#endif
    std::printf("bench_kautham: Kautham's demo problems, %d seeds per query, %s build\n", seeds, build);
    std::printf("%-34s %-26s %5s %8s %10s %10s %9s %11s %11s\n", "problem/query", "planner", "dof", "solved", "median_ms",
                "median_chk", "us/check", "step_kautham", "step_here");
    for (const auto& name : problems) {
        if (name.find(only) == std::string::npos) continue;
        const interop::KauthamPlan plan = interop::prepareKauthamPlan(scene::readKauthamProblem(root + "/" + name), registry);
        for (int q = 1; q <= plan.queryCount; ++q) {
            for (const bool denser : {false, true}) {
                const double resolution = plan.scene->motionResolution() / (denser ? std::sqrt(double(plan.scene->dofCount())) : 1.0);
                std::vector<double> times, checks, perCheck;
                int solved = 0;
                for (int seed = 1; seed <= seeds; ++seed) {
                    experiments::PlanQuery query;
                    std::tie(query.start, query.goal) = plan.query(q);
                    query.plan = plan.settings.plan;
                    query.plan.seed = std::uint32_t(seed);
                    query.basis = plan.basis ? &*plan.basis : nullptr;
                    query.motionResolution = resolution;
                    const auto outcome = experiments::runPlanQuery(*plan.scene, registry, query);
                    solved += outcome.solved();
                    const double t = outcome.metrics.value("time_s", 0.0);
                    const double c = outcome.metrics.value("collision_checks", 0.0);
                    times.push_back(t * 1e3);
                    checks.push_back(c);
                    if (c > 0) perCheck.push_back(t / c * 1e6);
                }
                std::printf("%-34s %-26s %5d %5d/%-2d %10.2f %10.0f %9.2f %11.4g %11.4g\n",
                            (name + " #" + std::to_string(q) + (denser ? " dense" : "")).c_str(), plan.settings.mapping.c_str(),
                            plan.scene->dofCount(), solved, seeds, median(times), median(checks), median(perCheck),
                            plan.kauthamMotionStep, resolution);
            }
        }
    }
    return 0;
}
