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
#include <condition_variable>
#include <limits>
#include <memory>
#include <mutex>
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

/// Where the workers meet at the end of each round: the last to arrive decides, once for all of
/// them, whether another round runs (so that no worker can read a later stop than another).
class RoundBarrier {
public:
    explicit RoundBarrier(int workers) : workers_(workers) {}

    template <class Decide>
    bool arrive(Decide decide)
    {
        std::unique_lock<std::mutex> lock(mutex_);
        const std::uint64_t round = round_;
        if (++arrived_ == workers_) {
            arrived_ = 0;
            another_ = decide();
            ++round_;
            lock.unlock();
            met_.notify_all();
            return another_;
        }
        met_.wait(lock, [&] { return round_ != round; });
        return another_;
    }

private:
    const int workers_;
    int arrived_ = 0;
    std::uint64_t round_ = 0;
    bool another_ = true;
    std::mutex mutex_;
    std::condition_variable met_;
};

/// One instance's samples and checks at the first stop check of each sample count it reached:
/// where the clock of samples would have stopped it, however far it ran on its thread.
class Ledger {
public:
    void note(std::uint64_t samples, std::uint64_t checks)
    {
        if (m_entries.empty() || samples > m_entries.back().first) m_entries.emplace_back(samples, checks);
    }
    /// Forgets what lies before `samples` (no later stop can fall there).
    void forgetBefore(std::uint64_t samples)
    {
        const auto keep = std::lower_bound(m_entries.begin(), m_entries.end(), std::make_pair(samples, std::uint64_t(0)));
        m_entries.erase(m_entries.begin(), keep);
    }
    /// The counts at the first stop check with at least `samples` samples, or `now` if there was none.
    std::pair<std::uint64_t, std::uint64_t> at(std::uint64_t samples, std::pair<std::uint64_t, std::uint64_t> now) const
    {
        const auto it = std::lower_bound(m_entries.begin(), m_entries.end(), std::make_pair(samples, std::uint64_t(0)));
        return it == m_entries.end() ? now : *it;
    }

private:
    std::vector<std::pair<std::uint64_t, std::uint64_t>> m_entries;
};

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
        r.seed = taskInstanceSeed(request.plan.seed, i);
        instances.push_back(std::make_unique<PlannerInstance>(world, space, planner, queries.queries[size_t(i)].zStart,
                                                              queries.queries[size_t(i)].zGoal, r));
    }

    // The instances race on a clock of samples: the winner is the instance that solves in the
    // fewest samples (the first in query order among equals), as if every instance drew one
    // sample per tick. They run in rounds up to a horizon of samples (1, 2, 4, ... `slice`, then
    // `slice` or an eighth more a round, whichever is more; a single query `slice` at a time),
    // and the workers meet at each round's end (no instance gets more than a round ahead of
    // another); once an instance has solved, one that could no longer beat it stops. The
    // winner, its path and the counts are then the same for any number of threads (a run that
    // ends at its time limit excepted).
    const std::uint64_t none = std::numeric_limits<std::uint64_t>::max();
    auto key = [n](int i, std::uint64_t samples) { return samples * std::uint64_t(n) + std::uint64_t(i); };
    std::atomic<std::uint64_t> best{none};  // key of the best solution so far
    const StopToken limited = stop.withTimeLimit(request.plan.timeLimit);
    // inside long motion checks only the deadline and cancel stop an instance, so that what an
    // instance has done up to any of its stop checks never depends on the other threads
    for (auto& instance : instances) instance->setAbort([limited] { return limited.stopRequested(); });
    auto solvedAt = [&](int i, std::uint64_t samples) {
        std::uint64_t seen = best.load();
        while (key(i, samples) < seen && !best.compare_exchange_weak(seen, key(i, samples))) {
        }
    };
    RoundBarrier barrier(out.threads);
    const std::uint64_t slice = std::max<std::uint64_t>(1, request.slice);
    // this round's, the same for every worker; a planner restarts its solve at each round (OMPL's
    // RRTConnect grows its start tree first again), so a single query, which races no one, runs
    // in rounds of `slice` from the start, as it always has
    std::uint64_t horizon = n == 1 ? slice : 1;
    std::uint64_t previousHorizon = 0;
    std::vector<char> started(static_cast<size_t>(n), 0);
    std::vector<Ledger> ledgers(static_cast<size_t>(n));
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
        bool another = true;  // every worker goes through the first round, so that all meet at its end
        while (another) {
            const std::uint64_t goal = horizon, previous = previousHorizon;
            for (int i = worker; i < n && !limited.stopRequested(); i += out.threads) {
                PlannerInstance& instance = *instances[size_t(i)];
                Ledger& ledger = ledgers[size_t(i)];
                ledger.forgetBefore(previous);
                // an instance stops at its first stop check at which solving could no longer
                // make it the winner; one that never ran still does what comes before its
                // first check (its start and goal), as it would on one thread
                const std::uint64_t drawn = instance.iterations();
                if (started[size_t(i)] && (drawn >= goal || key(i, drawn) > best.load())) continue;
                started[size_t(i)] = 1;
                const PlanStatus status = instance.run([&] {
                    const std::uint64_t now = instance.iterations();
                    ledger.note(now, instance.collisionChecks());
                    return now >= goal || key(i, now) > best.load() || limited.stopRequested();
                });
                if (status == PlanStatus::Exact) solvedAt(i, instance.iterations());
                if (worker == 0 && request.progress) report();
            }
            another = barrier.arrive([&] {
                previousHorizon = horizon;
                horizon = horizon < slice ? std::min(2 * horizon, slice) : horizon + (n == 1 ? slice : std::max(slice, horizon / 8));
                return best.load() == none && !limited.stopRequested();
            });
        }
        cpu[size_t(worker)] = threadCpuSeconds() - cpuBegin;
    };
    std::vector<std::thread> workers;
    for (int w = 1; w < out.threads; ++w) workers.emplace_back(work, w);
    work(0);
    for (auto& t : workers) t.join();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    for (double c : cpu) out.cpuSeconds += c;

    const int winner = best.load() == none ? -1 : int(best.load() % std::uint64_t(n));
    const std::uint64_t winnerSamples = best.load() == none ? 0 : best.load() / std::uint64_t(n);
    for (int i = 0; i < n; ++i) {
        // what the clock of samples gives each instance: up to its first stop check past the
        // winner's samples (before the winner in query order) or at them (after it), where it
        // stops on one thread; without a winner, all it drew
        const PlannerInstance& instance = *instances[size_t(i)];
        std::pair<std::uint64_t, std::uint64_t> counts{instance.iterations(), instance.collisionChecks()};
        if (winner >= 0 && i != winner) counts = ledgers[size_t(i)].at(i < winner ? winnerSamples + 1 : winnerSamples, counts);
        out.totalIterations += counts.first;
        out.totalCollisionChecks += counts.second;
    }
    out.winner = winner;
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
