#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/demos/virtual_demonstrator.h"
#include "core/demos/task_basis.h"
#include "core/experiments/benchmark.h"
#include "core/experiments/plan_query.h"
#include "core/planning/sector_space.h"
#include "core/synergy/human_likeness.h"
#include "core/synergy/sector_partition.h"
#include "python/py_convert.h"
#include "python/py_scene.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace sinergia::python {
namespace {

/// The planner settings every plan call takes.
struct PlanSettings {
    std::string planner;
    py::object seed;
    py::object timeLimit;
    py::object simplify;
    py::dict params;
    py::object resolution;
    py::object humanLikeness;
    std::string motionOrder;  ///< "halving" or "in-order"
    std::string metric;       ///< "radians" or "ranges"
};

/// Planner parameters as text, as the CLI's --param k=v gives them (numbers and bools accepted).
std::map<std::string, std::string> paramsArg(const py::dict& params)
{
    std::map<std::string, std::string> out;
    for (const auto& [key, value] : params) {
        if (py::isinstance<py::bool_>(value)) out[py::str(key)] = value.cast<bool>() ? "1" : "0";
        else out[py::str(key)] = py::str(value);
    }
    return out;
}

/// Runs the query through experiments::runPlanQuery with the GIL released:
/// (path as (k, dof), metrics dict with status, message and space added).
py::tuple runQuery(PyScene& self, experiments::PlanQuery& query, const PlanSettings& settings)
{
    query.plan.planner = settings.planner;
    query.plan.params = paramsArg(settings.params);
    query.plan.seed = std::uint32_t(integerArg(settings.seed, 0, limits::kMaxSeed, "seed"));
    query.plan.timeLimit = numberArg(realArg(settings.timeLimit, "time_limit"), limits::kMinTimeLimit, limits::kMaxTimeLimit, "time_limit");
    query.plan.simplify = flagArg(settings.simplify, "simplify");
    // 0: the scene's motion resolution
    const double resolution = realArg(settings.resolution, "resolution");
    if (resolution != 0.0) numberArg(resolution, limits::kMinMotionResolution, limits::kMaxMotionResolution, "resolution");
    query.motionResolution = resolution;
    query.plan.motionOrder = planning::motionCheckOrderFromName(settings.motionOrder, "motion_order");
    query.plan.metric = planning::jointMetricFromName(settings.metric, "metric");
    query.partition = flagArg(settings.humanLikeness, "human_likeness") ? self.freePartition() : nullptr;
    self.planners().resolveParams(query.plan.planner, query.plan.params);  // bad input before any work

    const experiments::PlanOutcome outcome = runInterruptible(
        [&](const StopToken& stop) { return experiments::runPlanQuery(self.scene(), self.planners(), query, stop); });
    nlohmann::json metrics = outcome.metrics;
    metrics["status"] = planning::planStatusName(outcome.status);
    metrics["solved"] = outcome.solved();
    metrics["message"] = outcome.message;
    metrics["space"] = outcome.space;
    metrics["motion_resolution"] = outcome.motionResolution;
    metrics["parameters"] = outcome.usedParams;
    return py::make_tuple(rowsToArray(outcome.path.waypoints, self.scene().dofCount()), jsonToPython(metrics));
}

/// The basis argument (None: none), and the PMDs of it to plan in (0: its q).
const synergy::SynergyBasis* basisArg(const py::object& basis, const py::handle& pmds, int& planned)
{
    const synergy::SynergyBasis* b = basis.is_none() ? nullptr : &objectArg<synergy::SynergyBasis>(basis, "sinergia.Basis", "basis");
    planned = int(integerArg(pmds, 0, b ? b->dimension() : limits::kMaxJoints, "pmds"));
    return b;
}

}  // namespace

void bindExperiments(py::module_& m, py::class_<PyScene>& scene)
{
    scene.def("plan", [](PyScene& self, const py::handle& start, const py::handle& goal, const std::string& planner, const py::object& seed,
                         const py::object& basis, const py::handle& pmds, const py::object& timeLimit, const py::object& simplify,
                         const py::dict& params, const py::object& resolution, const py::object& humanLikeness, const std::string& motionOrder, const std::string& metric, const py::object& sectors,
                         const py::object& sectorDraw, const py::object& kernelWidth) {
        experiments::PlanQuery query;
        query.kind = experiments::PlanQuery::Kind::PointToPoint;
        query.start = configurationArg(self.scene(), start, "start");
        query.goal = configurationArg(self.scene(), goal, "goal");
        query.basis = basisArg(basis, pmds, query.pmds);
        // a mobile base: the arms in the synergies of the annular sector the base is in (plan --sectors)
        if (!sectors.is_none()) {
            if (query.basis) throw InputError("", 0, "sectors", "plans in the sectors' bases: drop basis");
            query.sectors = &objectArg<synergy::SectorPartition>(sectors, "sinergia.SectorPartition (load_sectors)", "sectors");
        }
        if (!sectorDraw.is_none()) {
            if (!query.sectors) throw InputError("", 0, "sector_draw", "draws from the sectors' boxes: give sectors");
            query.sectorDraw = planning::sectorDrawFromName(textArg(sectorDraw, "sector_draw"), "sector_draw");
        }
        if (!kernelWidth.is_none()) {
            if (!query.sectors) throw InputError("", 0, "kernel_width", "widens the draw from the sectors' demonstrations: give sectors");
            // a real number (numpy's too), not a bool; one too large for a double is refused as such
            query.sectorKernelWidth = realArg(kernelWidth, "kernel_width");
            planning::checkKernelWidth(query.sectorKernelWidth, query.sectorDraw, "kernel_width");
        }
        return runQuery(self, query, {planner, seed, timeLimit, simplify, params, resolution, humanLikeness, motionOrder, metric});
    }, py::arg("start"), py::arg("goal"), py::arg("planner") = "RRTConnect", py::arg("seed") = 1, py::arg("basis") = py::none(),
       py::arg("pmds") = 0, py::arg("time_limit") = 10.0, py::arg("simplify") = false, py::arg("params") = py::dict(),
       py::arg("resolution") = 0.0, py::arg("human_likeness") = true, py::arg("motion_order") = "halving", py::arg("metric") = "radians",
       py::arg("sectors") = py::none(), py::arg("sector_draw") = py::none(), py::arg("kernel_width") = py::none(),
       "Plans start -> goal (names or arrays) as sinergia-cli plan does: (path (k, dof), metrics dict).\n"
       "With a basis, in its B_q (pmds of them, 0: its q) from the start's projection to the goal's, joined by\n"
       "straight segments. metrics['solved'] says whether the path reaches the goal: with status 'approximate' (point\n"
       "to point, no basis or sectors, as plan --out keeps it) the path is the nearest the planner came; otherwise it is\n"
       "empty unless solved. Same seed, same path; Ctrl-C stops the planning (KeyboardInterrupt). time_limit [s] in\n"
       "[0.001, 1e6]; resolution [rad] 0 (the scene's) or in [1e-4, 10]; seed in [0, 2^32 - 1]. Q_P against the scene's Free-movement partition when it names one and human_likeness is set.\n"
       "motion_order: 'halving' (the end first, then coarse to fine) or 'in-order' (the same plan, more checks).\n"
       "metric: 'radians', or 'ranges' (nearest nodes and the range over the joints each divided by its range).\n"
       "sectors: a SectorPartition (load_sectors) of a mobile base: the arms in the synergies of the sector the base\n"
       "is in (plan --sectors); sector_draw 'demonstrations' (default), 'gaussian' or 'uniform'; kernel_width the\n"
       "demonstrations' kernel times Silverman's rule (default 1).");
    scene.def("plan_task", [](PyScene& self, const std::string& task, const py::object& basis, const py::handle& pmds,
                              const py::handle& queries, const py::handle& select, const py::handle& threads, const std::string& planner,
                              const py::object& seed, const py::object& timeLimit, const py::dict& params,
                              const py::object& resolution, const py::object& humanLikeness, const std::string& motionOrder,
                              const std::string& metric) {
        if (!self.scene().task(task)) throw InputError("", 0, "task", "no task '" + task + "' in the scene");
        experiments::PlanQuery query;
        query.kind = experiments::PlanQuery::Kind::Task;
        query.task = task;
        query.basis = basisArg(basis, pmds, query.pmds);
        query.threads = int(integerArg(threads, 0, limits::kMaxThreads, "threads"));
        query.queries.sampled = int(integerArg(queries, 1, limits::kMaxQueries, "queries"));
        query.queries.selected = int(integerArg(select, 1, limits::kMaxQueries, "select"));
        return runQuery(self, query, {planner, seed, timeLimit, py::bool_(false), params, resolution, humanLikeness, motionOrder, metric});
    }, py::arg("task"), py::arg("basis") = py::none(), py::arg("pmds") = 0, py::arg("queries") = 100, py::arg("select") = 10,
       py::arg("threads") = 0, py::arg("planner") = "RRTConnect", py::arg("seed") = 1, py::arg("time_limit") = 10.0,
       py::arg("params") = py::dict(), py::arg("resolution") = 0.0, py::arg("human_likeness") = true,
       py::arg("motion_order") = "halving", py::arg("metric") = "radians",
       "Plans a task's queries (seed 001, §III-B) as sinergia-cli plan --task does: (path, metrics). It samples\n"
       "`queries` start/goal pairs of the task (1 to 100000), keeps the `select` nearest the basis's B_q (or the\n"
       "first ones, without a basis), and plans them on `threads` threads (0: every core; the same paths for any\n"
       "number), the one solved in the fewest samples returned. pmds: PMDs of the basis (0: its q). Ctrl-C stops it.");
    scene.def("demonstrate", [](PyScene& self, const std::string& task, const py::handle& operators, const py::handle& executions,
                                const py::handle& seed, const py::handle& collisionAwareArg) {
        const bool collisionAware = flagArg(collisionAwareArg, "collision_aware");
        const scene::TaskDefinition* definition = self.scene().task(task);
        if (!definition) throw InputError("", 0, "task", "no task '" + task + "' in the scene");
        demos::DemonstratorOptions options;
        options.operators = int(integerArg(operators, 1, limits::kMaxOperators, "operators"));
        options.executions = int(integerArg(executions, 1, limits::kMaxExecutions, "executions"));
        demos::checkDemonstratorCounts(options, "executions");
        options.seed = std::uint32_t(integerArg(seed, 0, limits::kMaxSeed, "seed"));
        demos::MappingResult mapping;
        const synergy::SynergyBasis basis = runInterruptible([&](const StopToken& stop) {
            demos::DemonstratorOptions stoppable = options;
            stoppable.stop = stop;
            return demos::demonstratedBasis(self.scene(), *definition, stoppable, collisionAware, &mapping);
        });
        return py::make_tuple(Eigen::MatrixXd(std::move(mapping.joints.samples)), std::move(basis));
    }, py::arg("task"), py::arg("operators") = 3, py::arg("executions") = 10, py::arg("seed") = 1, py::arg("collision_aware") = true,
       "The virtual demonstrator's executions of a task mapped onto the arms (sinergia-cli demo record + demo map):\n"
       "(joint samples (n, dof), the task's basis). operators 1 to 100, executions per operator 1 to 1000, at most\n"
       "1000 executions in all. Ctrl-C stops it.");
    scene.def("human_likeness", [](PyScene& self, const py::handle& path) {
        const synergy::VelocityPartition* partition = self.freePartition();
        if (!partition) throw InputError(self.scene().sourcePath(), 0, "velocity_partition", "the scene names no velocity partition");
        const RowArray rows = configurationRows(path, self.scene().dofCount(), "path");
        std::vector<Eigen::VectorXd> waypoints;
        for (py::ssize_t i = 0; rows.ndim() == 2 && i < rows.shape(0); ++i)
            waypoints.emplace_back(Eigen::Map<const Eigen::VectorXd>(rows.data(i, 0), self.scene().dofCount()));
        if (waypoints.size() < 2) throw InputError("", 0, "path", "a human-likeness index needs at least 2 waypoints, as a (k, dof) array");
        synergy::HumanLikeness h;
        {
            py::gil_scoped_release release;
            h = synergy::humanLikeness(*partition, waypoints, self.scene().jointNames());
        }
        return humanLikenessDict(h);
    }, py::arg("path"), "Q_P of a (k, dof) path against the scene's Free-movement partition (seed 000).");

    m.def("run_benchmark", [](const py::handle& file, const py::handle& runs, const py::handle& timeLimitArg) {
        const double timeLimit = realArg(timeLimitArg, "time_limit");
        const std::string path = pathArg(file, "experiment");
        experiments::Experiment experiment = experiments::readExperiment(path);
        if (const long long n = integerArg(runs, 0, limits::kMaxExperimentRuns, "runs"); n > 0) experiment.runs = int(n);
        if (double(experiment.cases.size()) * double(experiment.runs) > double(limits::kMaxExperimentRuns))
            throw InputError("", 0, "runs", std::to_string(experiment.cases.size()) + " cases x " + std::to_string(experiment.runs) +
                                                " runs is more than " + std::to_string(limits::kMaxExperimentRuns) + " runs (the limit)");
        // 0: the file's
        if (timeLimit != 0.0) experiment.timeLimit = numberArg(timeLimit, limits::kMinTimeLimit, limits::kMaxTimeLimit, "time_limit");
        const planning::PlannerRegistry registry = planning::PlannerRegistry::withOmplPlanners();
        const std::vector<experiments::RunRecord> records = runInterruptible(
            [&](const StopToken& stop) { return experiments::runExperiment(experiment, registry, {}, {}, stop); });
        nlohmann::json list = nlohmann::json::array();
        for (const auto& r : records) list.push_back(r.toJson());
        return jsonToPython(list);
    }, py::arg("experiment"), py::arg("runs") = 0, py::arg("time_limit") = 0.0,
       "Runs a benchmark experiment file (sinergia-cli bench; Table II): one dict per run. runs and time_limit\n"
       "override the file's when not 0 (at most 1e6 runs in all; a limit in [0.001, 1e6] s). Ctrl-C stops it.");
}

}  // namespace sinergia::python
