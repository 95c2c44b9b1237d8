#include "app/controllers/plan_controller.h"

#include "core/common/error.h"
#include "core/experiments/plan_query.h"
#include "core/scene/scene.h"
#include "core/synergy/velocity_partition.h"

#include <exception>

namespace sinergia::app {

PlanController::PlanController(const planning::PlannerRegistry& registry, QObject* parent)
    : QObject(parent), m_registry(registry), m_runner(this)
{
    qRegisterMetaType<sinergia::app::PlanRun>();
    connect(&m_runner, &JobRunner::started, this, &PlanController::started);
    connect(&m_runner, &JobRunner::progress, this, &PlanController::progress);
}

bool PlanController::start(PlanJob job)
{
    auto result = std::make_shared<PlanRun>();
    const planning::PlannerRegistry& registry = m_registry;
    return m_runner.start(
        [job = std::move(job), result, &registry](const StopToken& stop, const JobRunner::Report& report) {
            *result = run(job, registry, stop, report);
        },
        [this, result] { emit finished(*result); });
}

PlanRun PlanController::run(const PlanJob& job, const planning::PlannerRegistry& registry, const StopToken& stop,
                            const JobRunner::Report& report)
{
    PlanRun run;
    run.settings = job.settings;
    try {
        experiments::PlanQuery query;
        query.plan.planner = job.settings.planner;
        query.plan.params = job.settings.params;
        query.plan.seed = job.settings.seed;
        query.plan.timeLimit = job.settings.timeLimit;
        query.plan.simplify = job.settings.simplify;
        query.plan.motionOrder = job.settings.motionOrder;
        query.plan.metric = job.settings.metric;
        query.threads = job.settings.threads;
        query.queries.sampled = job.settings.queries;
        query.queries.selected = job.settings.select;
        query.partition = job.partition.get();
        query.progress = [&report](const planning::PlanProgress& p) {
            if (!report) return;
            JobProgress live;
            live.elapsedSeconds = p.elapsedSeconds;
            live.samples = p.iterations;
            live.treeGrowth = p.validMotions;
            live.collisionChecks = p.collisionChecks;
            report(live);
        };
        if (!job.goals.empty()) {
            query.kind = experiments::PlanQuery::Kind::MultiGoal;
            query.start = job.start;
            query.goals = job.goals;
            query.plan.guidance = job.guidance;
        } else if (job.settings.task.empty()) {
            query.kind = experiments::PlanQuery::Kind::PointToPoint;
            query.start = job.start;
            query.goal = job.goal;
            query.basis = job.basis ? &*job.basis : nullptr;
            query.sectors = job.sectors.get();
            query.sectorDraw = job.sectorDraw;
            query.sectorKernelWidth = job.sectorKernelWidth;
        } else if (job.settings.basis == kMostAlike) {
            query.kind = experiments::PlanQuery::Kind::NewTask;
            query.task = job.settings.task;
            for (const auto& b : job.library) {
                if (b.name == "free") query.free = &b;
                query.library.push_back(b);
            }
            if (!query.free)
                throw InputError("", 0, "basis", "the most alike basis needs a 'free' basis (Free-movement demonstrations) in the session");
        } else {
            query.kind = experiments::PlanQuery::Kind::Task;
            query.task = job.settings.task;
            query.basis = job.basis ? &*job.basis : nullptr;
        }
        const experiments::PlanOutcome outcome = experiments::runPlanQuery(*job.scene, registry, query, stop);
        run.status = outcome.status;
        run.message = outcome.message;
        run.metrics = outcome.metrics;
        run.path = outcome.path;
        if (outcome.humanLikeness) {
            run.humanLikeness = outcome.humanLikeness->index;
            run.eta.assign(run.path.waypoints.size() - 1, 0.0);
            for (const auto& segment : outcome.humanLikeness->segments) run.eta[size_t(segment.segment)] = segment.eta;
        }
    } catch (const std::exception& e) {
        run.status = planning::PlanStatus::Error;
        run.message = e.what();
        run.path = {};
    }
    return run;
}

}  // namespace sinergia::app
