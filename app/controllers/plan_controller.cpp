#include "app/controllers/plan_controller.h"

#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/planning/motion_planner.h"
#include "core/experiments/new_task.h"
#include "core/planning/plan_report.h"
#include "core/planning/planner_registry.h"
#include "core/planning/planning_space.h"
#include "core/planning/scene_task_plan.h"
#include "core/scene/scene.h"
#include "core/synergy/human_likeness.h"
#include "core/synergy/velocity_partition.h"

#include <QDateTime>
#include <QThread>
#include <QTimer>

#include <exception>

namespace sinergia::app {
namespace {

void addHumanLikeness(PlanRun& run, const synergy::VelocityPartition* partition)
{
    if (!partition || run.path.waypoints.size() < 2 || !(run.path.lengthL1() > 0)) return;
    const synergy::HumanLikeness h = synergy::humanLikeness(*partition, run.path.waypoints, run.path.jointNames);
    run.humanLikeness = h.index;
    run.eta.assign(run.path.waypoints.size() - 1, 0.0);
    for (const auto& segment : h.segments) run.eta[size_t(segment.segment)] = segment.eta;
}

/// The new-task procedure: with the Free-movement basis, then with the most alike library basis.
void runMostAlike(PlanRun& run, const PlanJob& job, const planning::PlanRequest& request, const planning::PlannerRegistry& registry,
                  const StopToken& stop, const std::function<void(double, std::uint64_t, std::uint64_t, std::uint64_t)>& progress)
{
    const scene::TaskDefinition* task = job.scene->task(job.settings.task);
    if (!task) throw InputError("", 0, "task", "no task '" + job.settings.task + "' in the scene");
    const synergy::SynergyBasis* free = nullptr;
    std::vector<synergy::SynergyBasis> library;
    std::vector<std::string> names;
    for (const auto& b : job.library) {
        if (b.name == "free") free = &b;
        library.push_back(b);
        names.push_back(b.name);
    }
    if (!free) throw InputError("", 0, "basis", "the most alike basis needs a 'free' basis (Free-movement demonstrations) in the session");
    experiments::NewTaskRequest newTask;
    newTask.plan.plan = request;
    newTask.plan.threads = job.settings.threads;
    newTask.plan.progress = [&](const planning::PlanProgress& p) {
        if (progress) progress(p.elapsedSeconds, p.iterations, p.validMotions, p.collisionChecks);
    };
    newTask.queries.sampled = job.settings.queries;
    newTask.queries.selected = job.settings.select;
    newTask.queries.seed = request.seed;
    const experiments::NewTaskResult result = experiments::planNewTask(*job.scene, *task, registry, *free, "free", library, names, newTask, stop);
    const bool chosen = !result.chosen.empty();
    const planning::TaskPlanResult& final = chosen ? result.withChosen : result.withFree;
    run.status = stop.stopRequested() && !final.result.solved() ? "cancelled" : planning::planStatusName(final.result.status);
    run.metrics = planning::taskPlanJson(final);
    run.metrics["space"] = "synergy subspace";
    run.metrics["chosen_basis"] = result.chosen;
    run.metrics["with_free"] = planning::taskPlanJson(result.withFree);
    nlohmann::json ranking = nlohmann::json::array();
    for (const auto& r : result.ranking) ranking.push_back({{"basis", r.name}, {"likeness", r.likeness}, {"log_likeness", r.logLikeness}});
    run.metrics["ranking"] = ranking;
    run.message = chosen ? "most alike: " + result.chosen : "the Free-movement plan did not succeed; no basis chosen";
    run.path = final.result.path;
}

}  // namespace

PlanController::PlanController(const planning::PlannerRegistry& registry, QObject* parent)
    : QObject(parent), m_registry(registry), m_timer(new QTimer(this))
{
    qRegisterMetaType<sinergia::app::PlanRun>();
    m_timer->setInterval(100);
    connect(m_timer, &QTimer::timeout, this, [this] {
        if (!m_live) return;
        // task runs do not report from inside; the wall clock still advances
        const double elapsed = std::max(m_live->elapsed.load(), double(QDateTime::currentMSecsSinceEpoch() - m_startedMs) / 1000.0);
        emit progress(elapsed, m_live->iterations.load(), m_live->tree.load(), m_live->checks.load());
    });
}

PlanController::~PlanController()
{
    if (!m_thread) return;
    m_stop->requestStop();
    m_thread->wait();
    delete m_thread;
}

bool PlanController::start(PlanJob job)
{
    if (m_thread) return false;
    m_stop = std::make_unique<StopSource>();
    m_live = std::make_shared<Live>();
    m_startedMs = QDateTime::currentMSecsSinceEpoch();
    const StopToken token = m_stop->token();
    auto live = m_live;
    const planning::PlannerRegistry& registry = m_registry;
    m_thread = QThread::create([this, job = std::move(job), token, live, &registry] {
        PlanRun result = run(job, registry, token, [live](double t, std::uint64_t it, std::uint64_t tree, std::uint64_t checks) {
            live->elapsed = t;
            live->iterations = it;
            live->tree = tree;
            live->checks = checks;
        });
        // back on the GUI thread, by value
        QMetaObject::invokeMethod(this, [this, result = std::move(result)] {
            m_timer->stop();
            m_thread->wait();
            delete m_thread;
            m_thread = nullptr;
            m_live.reset();
            emit finished(result);
        }, Qt::QueuedConnection);
    });
    m_thread->start();
    m_timer->start();
    emit started();
    return true;
}

void PlanController::cancel()
{
    if (m_stop) m_stop->requestStop();
}

PlanRun PlanController::run(const PlanJob& job, const planning::PlannerRegistry& registry, const StopToken& stop,
                            const std::function<void(double, std::uint64_t, std::uint64_t, std::uint64_t)>& progress)
{
    PlanRun run;
    run.settings = job.settings;
    try {
        planning::PlanRequest request;
        request.planner = job.settings.planner;
        request.params = job.settings.params;
        request.seed = job.settings.seed;
        request.timeLimit = job.settings.timeLimit;
        request.simplify = job.settings.simplify;
        registry.resolveParams(request.planner, request.params);  // bad parameters before any work
        if (job.settings.task.empty()) {
            const collision::CollisionWorld world(job.scene);
            const planning::JointSpace space(*job.scene);
            const planning::PlanResult result = planning::planMotion(
                world, space, registry, job.start, job.goal, request, stop, [&](const planning::PlanProgress& p) {
                    if (progress) progress(p.elapsedSeconds, p.iterations, p.validMotions, p.collisionChecks);
                });
            run.status = planning::planStatusName(result.status);
            run.message = result.message;
            run.metrics = planning::metricsJson(result);
            run.metrics["space"] = space.kind();
            run.path = result.path;
        } else if (job.settings.basis == kMostAlike) {
            runMostAlike(run, job, request, registry, stop, progress);
        } else {
            planning::TaskPlanRequest taskRequest;
            taskRequest.plan = request;
            taskRequest.threads = job.settings.threads;
            taskRequest.progress = [&](const planning::PlanProgress& p) {
                if (progress) progress(p.elapsedSeconds, p.iterations, p.validMotions, p.collisionChecks);
            };
            planning::TaskQueryOptions options;
            options.sampled = job.settings.queries;
            options.selected = job.settings.select;
            options.seed = request.seed;
            const planning::SceneTaskPlan plan = planning::planSceneTask(
                *job.scene, job.settings.task, job.basis ? &*job.basis : nullptr, 0, options, taskRequest, registry, stop);
            if (!plan.result) {
                run.status = stop.stopRequested() ? "cancelled" : "no_query";
                run.message = stop.stopRequested() ? "cancelled while sampling the task queries"
                                                   : "no sampled query was collision-free (with its projections) near the subspace";
            } else {
                run.status = planning::planStatusName(plan.result->result.status);
                run.metrics = planning::taskPlanJson(*plan.result);
                if (plan.result->result.solved() && !plan.result->validation.valid) {
                    run.status = "invalid";
                    run.message = plan.result->validation.reason;
                }
                run.path = plan.result->result.path;
            }
            run.metrics["space"] = plan.spaceKind;
            run.metrics["queries_sampled"] = plan.queries.sampled;
            run.metrics["queries_kept"] = plan.queries.kept;
        }
        if (run.status != "exact" && run.status != "approximate") run.path = {};
        addHumanLikeness(run, job.partition.get());
    } catch (const std::exception& e) {
        run.status = "error";
        run.message = e.what();
        run.path = {};
    }
    return run;
}

}  // namespace sinergia::app
