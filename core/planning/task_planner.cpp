#include "core/planning/task_planner.h"

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/memory.h"
#include "core/planning/planner_instance.h"
#include "core/planning/planning_space.h"
#include "core/scene/scene.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <time.h>

namespace sinergia::planning {
namespace {

/// [s] CPU time of the calling thread.
double threadCpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

TaskPlanResult planTask(const collision::CollisionWorld& world, const PlanningSpace& space, const PlannerRegistry& registry,
                        const TaskQuerySet& queries, const TaskPlanRequest& request, const StopToken& stop)
{
    if (queries.queries.empty()) throw InputError("", 0, "queries", "no task query to plan (none was collision-free near the subspace)");
    if (!(request.plan.timeLimit > 0.0)) throw InputError("", 0, "time-limit", "must be positive");
    const int n = static_cast<int>(queries.queries.size());
    TaskPlanResult out;
    out.dimension = space.dimension();
    out.threads = std::clamp(request.threads > 0 ? request.threads : int(std::max(1u, std::thread::hardware_concurrency())), 1, n);

    // one seeded instance per query, built in order, from the parameters resolved once
    const ResolvedPlanner planner = registry.resolve(request.plan.planner, request.plan.params);
    std::vector<std::unique_ptr<PlannerInstance>> instances;
    for (int i = 0; i < n; ++i) {
        PlanRequest r = request.plan;
        r.seed = request.plan.seed * 1000003u + static_cast<std::uint32_t>(i) * 7919u + 1u;
        instances.push_back(std::make_unique<PlannerInstance>(world, space, planner, queries.queries[size_t(i)].zStart,
                                                              queries.queries[size_t(i)].zGoal, r));
    }

    // round robin per worker; the first solution stops everyone
    StopSource solvedSource;
    const StopToken solved = solvedSource.token();
    const StopToken limited = stop.withTimeLimit(request.plan.timeLimit);
    std::atomic<int> winner{-1};
    for (auto& instance : instances)
        instance->setAbort([solved, limited] { return solved.stopRequested() || limited.stopRequested(); });
    std::vector<double> cpu(size_t(out.threads), 0.0);
    resetPeakResidentMemory();
    // the clock starts once every worker has its collision context (not planning: set-up)
    std::atomic<int> ready{0};
    auto prepared = [&](int worker) {
        instances[size_t(worker)]->prepareThread();
        ready.fetch_add(1);
        while (ready.load() < out.threads) std::this_thread::yield();
    };
    std::chrono::steady_clock::time_point begin;
    // progress: totals over the instances (their counters are atomic), from worker 0 only
    std::chrono::steady_clock::time_point lastReport;
    auto report = [&] {
        const auto now = std::chrono::steady_clock::now();
        if (now - lastReport < std::chrono::milliseconds(100)) return;
        lastReport = now;
        PlanProgress p;
        p.elapsedSeconds = std::chrono::duration<double>(now - begin).count();
        for (const auto& instance : instances) {
            p.iterations += instance->iterations();
            p.collisionChecks += instance->collisionChecks();
        }
        request.progress(p);
    };
    auto work = [&](int worker) {
        prepared(worker);
        if (worker == 0) lastReport = begin = std::chrono::steady_clock::now();
        const double cpuBegin = threadCpuSeconds();
        std::vector<std::uint64_t> target(size_t(n), 0);
        while (!solved.stopRequested() && !limited.stopRequested()) {
            for (int i = worker; i < n && !solved.stopRequested() && !limited.stopRequested(); i += out.threads) {
                PlannerInstance& instance = *instances[size_t(i)];
                target[size_t(i)] = instance.iterations() + request.slice;
                const std::uint64_t goal = target[size_t(i)];
                const PlanStatus status = instance.run([&] {
                    return instance.iterations() >= goal || solved.stopRequested() || limited.stopRequested();
                });
                if (status == PlanStatus::Exact) {
                    int none = -1;
                    if (winner.compare_exchange_strong(none, i)) solvedSource.requestStop();
                }
                if (worker == 0 && request.progress) report();
            }
        }
        cpu[size_t(worker)] = threadCpuSeconds() - cpuBegin;
    };
    std::vector<std::thread> workers;
    for (int w = 1; w < out.threads; ++w) workers.emplace_back(work, w);
    work(0);
    for (auto& t : workers) t.join();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    for (double c : cpu) out.cpuSeconds += c;

    for (const auto& instance : instances) {
        out.totalIterations += instance->iterations();
        out.totalCollisionChecks += instance->collisionChecks();
    }
    out.winner = winner.load();
    PlanStatus status = PlanStatus::Timeout;
    if (out.winner >= 0) status = PlanStatus::Exact;
    else if (stop.reason() == StopReason::Cancelled) status = PlanStatus::Cancelled;
    const int reported = out.winner >= 0 ? out.winner : 0;
    out.result = instances[size_t(reported)]->result(status, stop);
    out.result.metrics.timeSeconds = out.planningSeconds = seconds;
    out.planningCpuSeconds = out.cpuSeconds;
    out.pmds = space.isSubspace() ? space.dimension() : 0;
    if (status != PlanStatus::Exact) {
        out.result.path = {};
        out.result.metrics.lengthRad = 0.0;
        return out;
    }

    // c_s -> c'_s -> path in the space -> c'_g -> c_g
    const TaskQuery& query = queries.queries[size_t(out.winner)];

    const JointPath inner = out.result.path;
    JointPath full;
    full.jointNames = world.scene().jointNames();
    auto append = [&full](const Eigen::VectorXd& q) {
        if (full.waypoints.empty() || (full.waypoints.back() - q).cwiseAbs().maxCoeff() > 1e-12) full.waypoints.push_back(q);
    };
    append(query.start);
    for (const auto& q : inner.waypoints) append(q);
    append(query.goal);
    out.result.path = full;
    out.result.metrics.lengthRad = full.lengthL1();
    const double innerLength = inner.lengthL1();
    out.pathInSubspace = !space.isSubspace() || full.lengthL1() <= 0 ? 0.0 : 100.0 * innerLength / full.lengthL1();
    // the connecting segments, checked and counted as part of the run (see TaskPlanResult);
    // the full space has none
    if (query.start != query.startProjected || query.goal != query.goalProjected) {
        collision::CollisionContext context(world);
        const double cpuBegin = threadCpuSeconds();
        const auto connectBegin = std::chrono::steady_clock::now();
        const double resolution = world.scene().motionResolution();
        const bool connected = segmentFree(world, context, query.start, query.startProjected, resolution, out.connectChecks) &&
                               segmentFree(world, context, query.goalProjected, query.goal, resolution, out.connectChecks);
        out.connectSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - connectBegin).count();
        out.cpuSeconds += threadCpuSeconds() - cpuBegin;
        out.result.metrics.timeSeconds += out.connectSeconds;
        out.result.metrics.collisionChecks += out.connectChecks;
        out.totalCollisionChecks += out.connectChecks;
        if (!connected) out.result.message = "a connecting segment collides";
    }
    out.validation = validatePath(world, full, world.scene().motionResolution());
    return out;
}

}  // namespace sinergia::planning
