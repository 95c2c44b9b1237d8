#include "core/common/error.h"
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
    std::uint32_t seed;
    double timeLimit;
    bool simplify;
    py::dict params;
    double resolution;
    bool humanLikeness;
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
    query.plan.seed = settings.seed;
    query.plan.timeLimit = settings.timeLimit;
    query.plan.simplify = settings.simplify;
    if (!(settings.timeLimit > 0.0)) throw InputError("", 0, "time_limit", "must be positive");
    if (settings.resolution < 0.0) throw InputError("", 0, "resolution", "must not be negative");
    query.motionResolution = settings.resolution;
    query.plan.motionOrder = planning::motionCheckOrderFromName(settings.motionOrder, "motion_order");
    query.plan.metric = planning::jointMetricFromName(settings.metric, "metric");
    query.partition = settings.humanLikeness ? self.freePartition() : nullptr;
    self.planners().resolveParams(query.plan.planner, query.plan.params);  // bad input before any work

    experiments::PlanOutcome outcome;
    {
        py::gil_scoped_release release;
        outcome = experiments::runPlanQuery(self.scene(), self.planners(), query);
    }
    nlohmann::json metrics = outcome.metrics;
    metrics["status"] = planning::planStatusName(outcome.status);
    metrics["solved"] = outcome.solved();
    metrics["message"] = outcome.message;
    metrics["space"] = outcome.space;
    metrics["motion_resolution"] = outcome.motionResolution;
    metrics["parameters"] = outcome.usedParams;
    return py::make_tuple(rowsToArray(outcome.path.waypoints, self.scene().dofCount()), jsonToPython(metrics));
}

const synergy::SynergyBasis* basisArg(const py::object& basis)
{
    return basis.is_none() ? nullptr : &basis.cast<const synergy::SynergyBasis&>();
}

}  // namespace

void bindExperiments(py::module_& m, py::class_<PyScene>& scene)
{
    scene.def("plan", [](PyScene& self, const py::handle& start, const py::handle& goal, const std::string& planner, std::uint32_t seed,
                         const py::object& basis, int pmds, double timeLimit, bool simplify, const py::dict& params, double resolution,
                         bool humanLikeness, const std::string& motionOrder, const std::string& metric, const py::object& sectors,
                         const py::object& sectorDraw, const py::object& kernelWidth) {
        experiments::PlanQuery query;
        query.kind = experiments::PlanQuery::Kind::PointToPoint;
        query.start = configurationArg(self.scene(), start, "start");
        query.goal = configurationArg(self.scene(), goal, "goal");
        query.basis = basisArg(basis);
        query.pmds = pmds;
        // a mobile base: the arms in the synergies of the annular sector the base is in (plan --sectors)
        if (!sectors.is_none()) {
            if (query.basis) throw InputError("", 0, "sectors", "plans in the sectors' bases: drop basis");
            query.sectors = &sectors.cast<const synergy::SectorPartition&>();
        }
        if (!sectorDraw.is_none()) {
            if (!query.sectors) throw InputError("", 0, "sector_draw", "draws from the sectors' boxes: give sectors");
            query.sectorDraw = planning::sectorDrawFromName(sectorDraw.cast<std::string>(), "sector_draw");
        }
        if (!kernelWidth.is_none()) {
            if (!query.sectors) throw InputError("", 0, "kernel_width", "widens the draw from the sectors' demonstrations: give sectors");
            query.sectorKernelWidth = kernelWidth.cast<double>();
            planning::checkKernelWidth(query.sectorKernelWidth, query.sectorDraw, "kernel_width");
        }
        return runQuery(self, query, {planner, seed, timeLimit, simplify, params, resolution, humanLikeness, motionOrder, metric});
    }, py::arg("start"), py::arg("goal"), py::arg("planner") = "RRTConnect", py::arg("seed") = 1, py::arg("basis") = py::none(),
       py::arg("pmds") = 0, py::arg("time_limit") = 10.0, py::arg("simplify") = false, py::arg("params") = py::dict(),
       py::arg("resolution") = 0.0, py::arg("human_likeness") = true, py::arg("motion_order") = "halving", py::arg("metric") = "radians",
       py::arg("sectors") = py::none(), py::arg("sector_draw") = py::none(), py::arg("kernel_width") = py::none(),
       "Plans start -> goal (names or arrays) as sinergia-cli plan does: (path (k, dof), metrics dict).\n"
       "With a basis, in its B_q (pmds of them, 0: its q) from the start's projection to the goal's, joined by\n"
       "straight segments. The path is empty unless a solution was found (metrics['status']). Same seed, same\n"
       "path. Q_P against the scene's Free-movement partition when it names one and human_likeness is set.\n"
       "motion_order: 'halving' (the end first, then coarse to fine) or 'in-order' (the same plan, more checks).\n"
       "metric: 'radians', or 'ranges' (nearest nodes and the range over the joints each divided by its range).\n"
       "sectors: a SectorPartition (load_sectors) of a mobile base: the arms in the synergies of the sector the base\n"
       "is in (plan --sectors); sector_draw 'demonstrations' (default), 'gaussian' or 'uniform'; kernel_width the\n"
       "demonstrations' kernel times Silverman's rule (default 1).");
    scene.def("plan_task", [](PyScene& self, const std::string& task, const py::object& basis, int pmds, int queries, int select,
                              int threads, const std::string& planner, std::uint32_t seed, double timeLimit, const py::dict& params,
                              double resolution, bool humanLikeness, const std::string& motionOrder, const std::string& metric) {
        if (!self.scene().task(task)) throw InputError("", 0, "task", "no task '" + task + "' in the scene");
        experiments::PlanQuery query;
        query.kind = experiments::PlanQuery::Kind::Task;
        query.task = task;
        query.basis = basisArg(basis);
        query.pmds = pmds;
        query.threads = threads;
        query.queries.sampled = queries;
        query.queries.selected = select;
        return runQuery(self, query, {planner, seed, timeLimit, false, params, resolution, humanLikeness, motionOrder, metric});
    }, py::arg("task"), py::arg("basis") = py::none(), py::arg("pmds") = 0, py::arg("queries") = 100, py::arg("select") = 10,
       py::arg("threads") = 1, py::arg("planner") = "RRTConnect", py::arg("seed") = 1, py::arg("time_limit") = 10.0,
       py::arg("params") = py::dict(), py::arg("resolution") = 0.0, py::arg("human_likeness") = true,
       py::arg("motion_order") = "halving", py::arg("metric") = "radians",
       "Plans a task's queries (seed 001, §III-B) as sinergia-cli plan --task does: (path, metrics).");
    scene.def("demonstrate", [](PyScene& self, const std::string& task, int operators, int executions, std::uint32_t seed,
                                bool collisionAware) {
        const scene::TaskDefinition* definition = self.scene().task(task);
        if (!definition) throw InputError("", 0, "task", "no task '" + task + "' in the scene");
        demos::DemonstratorOptions options;
        options.operators = operators;
        options.executions = executions;
        options.seed = seed;
        demos::MappingResult mapping;
        synergy::SynergyBasis basis;
        {
            py::gil_scoped_release release;
            basis = demos::demonstratedBasis(self.scene(), *definition, options, collisionAware, &mapping);
        }
        return py::make_tuple(Eigen::MatrixXd(std::move(mapping.joints.samples)), std::move(basis));
    }, py::arg("task"), py::arg("operators") = 3, py::arg("executions") = 10, py::arg("seed") = 1, py::arg("collision_aware") = true,
       "The virtual demonstrator's executions of a task mapped onto the arms (sinergia-cli demo record + demo map):\n"
       "(joint samples (n, dof), the task's basis).");
    scene.def("human_likeness", [](PyScene& self, const py::handle& path) {
        const synergy::VelocityPartition* partition = self.freePartition();
        if (!partition) throw InputError(self.scene().sourcePath(), 0, "velocity_partition", "the scene names no velocity partition");
        const RowArray rows = configurationRows(path, self.scene().dofCount(), "path");
        std::vector<Eigen::VectorXd> waypoints;
        for (py::ssize_t i = 0; rows.ndim() == 2 && i < rows.shape(0); ++i)
            waypoints.emplace_back(Eigen::Map<const Eigen::VectorXd>(rows.data(i, 0), self.scene().dofCount()));
        return humanLikenessDict(synergy::humanLikeness(*partition, waypoints, self.scene().jointNames()));
    }, py::arg("path"), "Q_P of a (k, dof) path against the scene's Free-movement partition (seed 000).");

    m.def("run_benchmark", [](const std::string& path, int runs, double timeLimit) {
        experiments::Experiment experiment = experiments::readExperiment(path);
        if (runs > 0) experiment.runs = runs;
        if (timeLimit > 0.0) experiment.timeLimit = timeLimit;
        const planning::PlannerRegistry registry = planning::PlannerRegistry::withOmplPlanners();
        std::vector<experiments::RunRecord> records;
        {
            py::gil_scoped_release release;
            records = experiments::runExperiment(experiment, registry);
        }
        nlohmann::json list = nlohmann::json::array();
        for (const auto& r : records) list.push_back(r.toJson());
        return jsonToPython(list);
    }, py::arg("experiment"), py::arg("runs") = 0, py::arg("time_limit") = 0.0,
       "Runs a benchmark experiment file (sinergia-cli bench; Table II): one dict per run. runs and time_limit\n"
       "override the file's when positive.");
}

}  // namespace sinergia::python
