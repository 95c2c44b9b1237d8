// sinergia-cli reproduce: seed 001's study on the bundled dual-arm scene, as a report folder.

#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/report_folder.h"
#include "app/cli/commands.h"
#include "widgets/plots/path_plot.h"
#include "widgets/plots/plot_canvas.h"
#include "widgets/plots/synergy_plots.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/version.h"
#include "core/experiments/benchmark.h"
#include "core/experiments/dual_arm_study.h"
#include "core/planning/path_io.h"
#include "core/planning/plan_report.h"
#include "core/planning/planner_registry.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/human_likeness.h"
#include "core/synergy/likeness.h"
#include "core/synergy/velocity_partition.h"
#include "core/synergy/task_map.h"
#include "core/synergy/time_fit.h"
#include "core/trajectory/scene_limits.h"
#include "core/trajectory/time_optimal.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace sinergia::cli {
namespace {
namespace fs = std::filesystem;

std::string likenessText(double v) { return v >= 1e-3 ? fixed(v, 4) : [&] { std::ostringstream t; t << std::scientific << std::setprecision(1) << v; return t.str(); }(); }

/// A ranked likeness; where L is below the smallest double, as exp(ln L).
std::string likenessText(const synergy::RankedBasis& r)
{
    return r.likeness > 0.0 ? likenessText(r.likeness) : "exp(" + fixed(r.logLikeness, 0) + ")";
}

/// The Bottle plan (seed 001, Fig. 8): both plans of the new-task procedure as path files, their
/// metrics, and the joints of the plan with the most alike basis over its time-optimal timing.
void writeBottlePlan(std::ostream& report, const std::string& out, const scene::Scene& scene, const experiments::NewTaskResult& r,
                     const synergy::VelocityPartition& partition)
{
    report << "## The Bottle plan (Fig. 8)\n\nThe new-task procedure on Bottle: a plan with the Free-movement PMDs, its "
              "virtual basis, and a plan with the most alike demonstrated basis"
           << (r.chosen.empty() ? "" : " (" + r.chosen + ")") << ".\n\n"
           << "| PMDs of | status | time [ms] | collision checks | length [rad] | path in B_q [%] | valid | Q_P | path |\n"
           << "|---|---|---|---|---|---|---|---|---|\n";
    const std::vector<std::pair<std::string, const planning::TaskPlanResult*>> plans = {
        {"free", &r.withFree}, {r.chosen, r.chosen.empty() ? nullptr : &r.withChosen}};
    for (const auto& [basis, plan] : plans) {
        if (!plan) continue;
        const auto& m = plan->result.metrics;
        const bool solved = plan->result.solved();
        std::string file = "-";
        std::string qp = "-";
        if (solved) {
            file = "bottle_" + basis + ".path.json";
            planning::PathFile path;
            path.path = plan->result.path;
            path.metadata = planning::taskPlanJson(*plan);
            path.metadata["task"] = "bottle";
            path.metadata["basis"] = basis;
            planning::writePathJson((fs::path(out) / file).string(), path);
            if (plan->result.path.lengthL1() > 0)
                qp = fixed(synergy::humanLikeness(partition, plan->result.path.waypoints, plan->result.path.jointNames).index, 3);
            file = "`" + file + "`";
        }
        report << "| " << basis << " | " << planning::planStatusName(plan->result.status) << " | "
               << (solved ? fixed(1e3 * m.timeSeconds, 2) : "-") << " | " << (solved ? std::to_string(m.collisionChecks) : "-")
               << " | " << (solved ? fixed(m.lengthRad, 2) : "-") << " | " << (solved ? fixed(plan->pathInSubspace, 1) : "-")
               << " | " << (solved ? (plan->validation.valid ? "yes" : "no") : "-") << " | " << qp << " | " << file << " |\n";
    }
    const planning::TaskPlanResult* shown = r.withChosen.result.solved() ? &r.withChosen : r.withFree.result.solved() ? &r.withFree : nullptr;
    if (!shown) {
        report << "\nNo Bottle path to show.\n\n";
        return;
    }
    const trajectory::Trajectory timed =
        trajectory::timeParameterise(shown->result.path, trajectory::sceneJointLimits(scene), 0.01);
    std::vector<std::vector<double>> values(timed.jointNames.size());
    for (const auto& q : timed.positions)
        for (size_t j = 0; j < values.size(); ++j) values[j].push_back(q[Eigen::Index(j)]);
    plots::savePng(900, 520, QString::fromStdString((fs::path(out) / "bottle_path.png").string()), [&](QPaintDevice& device) {
        plots::paintJointPlot(device, timed.times, values, timed.jointNames, "rad", -1.0);
    });
    report << "\nThe joints along the plan with the " << (shown == &r.withChosen ? r.chosen : std::string("free"))
           << " PMDs, timed for the controllers (" << timed.method << ", " << fixed(timed.duration(), 2)
           << " s; `sinergia-cli export` writes it for a robot):\n\n![bottle](bottle_path.png)\n\n";
}

class Step {
public:
    explicit Step(std::string name) : m_name(std::move(name)), m_begin(std::chrono::steady_clock::now())
    {
        std::cerr << "reproduce: " << m_name << " ..." << std::flush;
    }
    ~Step()
    {
        std::cerr << " " << fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - m_begin).count(), 1)
                  << " s\n";
    }

private:
    std::string m_name;
    std::chrono::steady_clock::time_point m_begin;
};

/// seed 001's study on the dual-arm scene (`reproduce`, `reproduce --study dual-arm`).
int runDualArmStudy(const std::vector<std::string>& args, const Services& services)
{
    CliArgs cli(args, {{"out", "runs", "time-limit", "seed", "operators", "executions", "threads", "queries", "select", "motion-order"}, {}, {},
                       0, 1,
                       "sinergia-cli reproduce [SCENE] --out DIR [--runs 3] [--time-limit 5] [--seed 1] [--operators 3] "
                       "[--executions 10] [--threads 1] [--queries 100] [--select 10] [--motion-order halving|in-order]"});
    const std::string scenePath = cli.positionals().empty() ? std::string(SINERGIA_DEFAULT_SCENE) : cli.positionals()[0];
    const std::string out = cli.required("out");
    const auto motionOrder = readMotionOrder(cli);
    // every option read before the folder is touched: a bad one leaves an older report as it was
    demos::DemonstratorOptions demo;
    demo.operators = static_cast<int>(cli.integer("operators", 3, 1, limits::kMaxOperators));
    demo.executions = static_cast<int>(cli.integer("executions", 10, 1, limits::kMaxExecutions));
    demos::checkDemonstratorCounts(demo, "--executions");
    demo.seed = static_cast<std::uint32_t>(cli.integer("seed", 1, 0, limits::kMaxSeriesSeed));
    const int runs = static_cast<int>(cli.integer("runs", 3, 1, limits::kMaxQueries));
    experiments::checkRunSeeds(demo.seed, runs, "", "--seed");
    const double timeLimit = cli.number("time-limit", 5.0, limits::kMinTimeLimit, limits::kMaxTimeLimit);
    const int threads = static_cast<int>(cli.integer("threads", 1, 0, limits::kMaxThreads));
    const int queries = static_cast<int>(cli.integer("queries", 100, 1, limits::kMaxQueries));
    const int select = static_cast<int>(cli.integer("select", 10, 1, limits::kMaxQueries));
    auto scene = scene::loadScene(scenePath);
    experiments::checkDualArmScene(*scene);
    ReportFolder folder(out);
    const std::vector<std::string>& tasks = experiments::kDualArmTasks;
    const std::vector<std::string>& all = experiments::kDualArmBases;

    std::ostringstream report;
    report << "# Seed 001 reproduced on " << scene->name() << "\n\n"
           << "Made by sinergia-cli " << kVersion << " (" << scenePath << "); virtual demonstrator: " << demo.operators
           << " operators x " << demo.executions << " executions, seed " << demo.seed << "; machine threads "
           << std::thread::hardware_concurrency() << ".\n\n";

    // Table I and Fig. 5
    experiments::DemonstrationStep demonstrations;
    std::map<std::string, synergy::SynergyBasis>& bases = demonstrations.bases;
    std::map<std::string, demos::MappingResult>& mappings = demonstrations.mappings;
    const synergy::VelocityPartition& partition = demonstrations.partition;
    {
        Step step("demonstrations and synergy bases (Table I, Fig. 5)");
        demonstrations = experiments::demonstrateDualArmTasks(*scene, demo);
        synergy::writePartitionJson((fs::path(out) / "free.partition.json").string(), demonstrations.partition);
        report << "## Table I: variance along each PMD\n\nEach execution is mapped with the IK branches that collide least; "
                  "samples still in collision are left out.\n\n| PMD |";
        for (const auto& t : all) {
            synergy::writeBasisJson((fs::path(out) / (t + ".basis.json")).string(), demonstrations.bases[t]);
            plots::plotVarianceSpectrum(demonstrations.bases[t], (fs::path(out) / ("fig5_" + t + ".png")).string());
            report << " " << t << " var. | acc. |";
        }
        report << "\n|---|";
        for (size_t i = 0; i < all.size(); ++i) report << "---|---|";
        report << "\n";
        for (int j = 0; j < 12; ++j) {
            report << "| " << j + 1 << " |";
            for (const auto& t : all) report << " " << fixed(100 * bases[t].varianceFraction[j], 1) << "% | "
                                             << fixed(100 * bases[t].varianceFraction.head(j + 1).sum(), 1) << "% |";
            report << "\n";
        }
        report << "| total [rad^2] |";
        for (const auto& t : all) report << " " << fixed(bases[t].totalVariance(), 3) << " | |";
        report << "\n| q (95%) |";
        for (const auto& t : all) report << " " << bases[t].q << " | |";
        report << "\n| samples |";
        for (const auto& t : all) report << " " << bases[t].samples << " | |";
        report << "\n| continuous runs (splits) |";
        for (const auto& t : all) report << " " << mappings[t].runs << " (" << mappings[t].splits << ") | |";
        report << "\n\n";
        report << "Q_P of the demonstrations against the Free-movement velocity partition, and of random walks with the same "
                  "step lengths (mean of 5): ";
        for (const auto& l : demonstrations.likeness)
            report << l.task << (l.task == "free" ? " (seed " + std::to_string(l.seed) + ")" : std::string()) << " "
                   << fixed(l.humanLikeness, 3) << " against " << fixed(l.randomWalk, 3) << "; ";
        report << "\n\n";
        for (const auto& t : all) report << "![" << t << "](fig5_" << t << ".png) ";
        report << "\n\n";
    }

    // Table III and Fig. 6
    synergy::LikenessMatrix likeness;
    {
        Step step("likeness and task map (Table III, Fig. 6)");
        const experiments::LikenessStep compared = experiments::compareDualArmTasks(demonstrations);
        likeness = compared.likeness;
        const synergy::TaskMap& map = compared.map;
        synergy::writeLikenessJson((fs::path(out) / "likeness.json").string(), likeness);
        plots::plotLikenessHeatmap(likeness, (fs::path(out) / "table3_likeness.png").string());
        synergy::writeTaskMapJson((fs::path(out) / "taskmap.json").string(), map);
        plots::plotTaskMap(map, (fs::path(out) / "fig6_taskmap.png").string());
        report << "## Table III: likeness L(S_A, S_B)\n\n| |";
        for (const auto& t : all) report << " " << t << " |";
        report << "\n|---|";
        for (size_t i = 0; i < all.size(); ++i) report << "---|";
        report << "\n";
        for (size_t i = 0; i < all.size(); ++i) {
            report << "| " << all[i] << " |";
            for (size_t j = 0; j < all.size(); ++j) report << " " << likenessText(likeness.values(Eigen::Index(i), Eigen::Index(j))) << " |";
            report << "\n";
        }
        report << "\n![likeness](table3_likeness.png)\n\n## Fig. 6: task map\n\nMaximum relative error " << map.maxRelativeError
               << " (classical MDS: " << map.mdsMaxRelativeError << "); distances from the best plane:";
        for (size_t i = 0; i < map.tasks.size(); ++i) report << " " << map.tasks[i] << " " << fixed(map.planeDistances[Eigen::Index(i)], 4);
        report << ".\n\n![task map](fig6_taskmap.png)\n\n";
    }

    // Table II
    experiments::Experiment experiment = experiments::dualArmExperiment(scenePath, demo.seed, runs, timeLimit, threads, queries, select);
    experiment.motionOrder = motionOrder;
    std::vector<experiments::RunRecord> records;
    {
        Step step("benchmark (Table II)");
        std::cerr << "\n";
        records = experiments::runExperimentWithBases(
            experiment, services.planners, bases, {},
            [](const experiments::BenchmarkProgress& p) {
                std::cerr << "\r  [" << p.done << "/" << p.total << "] " << fixed(p.elapsedSeconds, 1) << " s, remaining ~"
                          << fixed(p.done ? p.elapsedSeconds / p.done * (p.total - p.done) : 0.0, 1) << " s   " << std::flush;
            },
            {}, &partition);
        std::cerr << "\n";
        const std::string provenance = "RRTConnect, " + std::to_string(experiment.runs) + " runs per case, time limit " +
                                       fixed(experiment.timeLimit, 1) + " s, seed " + std::to_string(experiment.seed) + ", " +
                                       std::to_string(experiment.select) + " of " + std::to_string(experiment.queries) +
                                       " task queries, planner threads " + std::to_string(experiment.threads) + ", motions checked " +
                                       planning::motionCheckOrderDescription(experiment.motionOrder) + ".";
        experiments::writeBenchmarkResults((fs::path(out) / "table2").string(), experiment, records, provenance);
        const std::string table = readTextFile((fs::path(out) / "table2" / "summary.md").string());
        report << "## Table II: planning without PMDs, with the task's PMDs and with other tasks' PMDs\n\n"
               << table.substr(table.find('\n') + 1) << "\nPer-run records, CSV and OMPL logs: `table2/`.\n\n";
        // how human-like: full space against the task's own PMDs
        report << "Human-likeness Q_P against the Free-movement velocity partition (" << partition.leaves().size()
               << " cells, `free.partition.json`), median over solved runs:";
        for (const auto& s : experiments::summarize(records)) {
            if (s.benchCase.basis != "none" && s.benchCase.basis != s.benchCase.task) continue;
            auto q = s.median.find("human_likeness");
            report << " " << s.benchCase.task << (s.benchCase.basis == "none" ? " full space " : " own PMDs ")
                   << (q == s.median.end() ? std::string("-") : fixed(q->second, 3)) << ";";
        }
        report << "\n\n";
    }

    // Fig. 7: normalised time against likeness and q
    {
        Step step("likeness and planning time (Fig. 7)");
        // one set of rows per time: the whole run (planners and the winner's connecting
        // segments, the Table II figure) and the planner threads alone
        auto timeRows = [&](const char* metric) { return experiments::dualArmTimeRows(records, likeness, metric); };
        auto planeText = [](const synergy::TimeFit& fit) {
            return "t-hat = " + fixed(fit.kappa0, 3) + " + (" + fixed(fit.kappaL, 3) + ") L + (" + fixed(fit.kappaQ, 3) +
                   ") q, R^2 = " + fixed(fit.rSquared, 3) + " over " +
                   std::to_string(std::count_if(fit.rows.begin(), fit.rows.end(), [](const auto& r) { return r.inFit; })) +
                   " solved cases with PMDs";
        };
        report << "## Fig. 7: normalised time against likeness and PMDs\n\n";
        try {
            const synergy::TimeFit fit = synergy::fitPlanningTime(timeRows("cpu_ms"));
            synergy::writeTimeFitJson((fs::path(out) / "fig7_fit.json").string(), fit);
            plots::plotTimeFit(fit, (fs::path(out) / "fig7_fit.png").string());
            report << planeText(fit)
                   << ", mean CPU times of the runs (the planner threads and the check of the winner's connecting segments, "
                      "as in Table II) normalised per task over all its cases (the seed's claim: kappa_L < 0).\n\n";
            const synergy::TimeFit planners = synergy::fitPlanningTime(timeRows("planning_cpu_ms"));
            report << "With the CPU times of the planner threads alone: " << planeText(planners) << ".\n\n![fit](fig7_fit.png)\n\n";
        } catch (const InputError& e) {
            report << "No fit: " << e.message() << ".\n\n";
        }
    }

    // Table IV and the Bottle task
    {
        Step step("new tasks (Table IV, Bottle)");
        report << "## Table IV: likeness between virtual and demonstrated bases\n\nEach task planned with the "
                  "Free-movement PMDs; the virtual basis is the PCA of that path.\n\n| task |";
        for (const auto& t : tasks) report << " " << t << " |";
        report << " chosen | re-planned |\n|---|";
        for (size_t i = 0; i < tasks.size() + 2; ++i) report << "---|";
        report << "\n";
        std::optional<experiments::NewTaskResult> bottle;
        for (const auto& [t, r] : experiments::planDualArmNewTasks(*scene, services.planners, bases, experiment)) {
            if (t == "bottle") bottle = r;
            report << "| " << t << " |";
            for (const auto& name : tasks) {
                auto found = std::find_if(r.ranking.begin(), r.ranking.end(), [&](const auto& x) { return x.name == name; });
                report << " " << (found == r.ranking.end() ? std::string("-") : likenessText(*found)) << " |";
            }
            report << " " << (r.chosen.empty() ? "-" : r.chosen) << " | ";
            if (!r.withFree.result.solved()) report << "no path with the Free-movement PMDs (" << r.queriesFree << " queries kept) |\n";
            else if (!r.withChosen.result.solved()) report << "free: " << fixed(1e3 * r.withFree.result.metrics.timeSeconds, 1) << " ms; " << r.chosen << ": not solved |\n";
            else
                report << "free: " << fixed(1e3 * r.withFree.result.metrics.timeSeconds, 1) << " ms, " << fixed(r.withFree.result.metrics.lengthRad, 2)
                       << " rad; " << r.chosen << ": " << fixed(1e3 * r.withChosen.result.metrics.timeSeconds, 1) << " ms, "
                       << fixed(r.withChosen.result.metrics.lengthRad, 2) << " rad |\n";
        }
        report << "\n";
        if (bottle) writeBottlePlan(report, out, *scene, *bottle, partition);
    }
    folder.finish(report.str());
    printJson({{"out", out}, {"report", (fs::path(out) / "README.md").string()}, {"runs", records.size()}, {"complete", true}});
    return kExitSuccess;
}

}  // namespace

/// The studies `reproduce --study NAME` runs; a new study adds one line here.
const std::vector<Study>& studies()
{
    static const std::vector<Study> all = {
        {"dual-arm", "seed 001: Tables I-IV, Figs. 5-8 on the dual-arm scene (the default)", runDualArmStudy},
        {"human-like-ik", "seed 002: the circle experiment on Pepper's arm, Tables 5-6, Figs. 10-11",
         [](const std::vector<std::string>& args, const Services&) { return runReproduceHumanLikeIk(args); }},
        {"hand-arm", "seed 000: hand-arm grasping, the variance table, phases, families and the synergy-guided RRT-Connect", runReproduceHandArm},
        {"mobile-base", "seed 000, base movements: the walker's 216 demonstrations, annular sectors, planning in their B_p",
         runReproduceMobileBase},
    };
    return all;
}

int runReproduce(const std::vector<std::string>& allArgs, const Services& services)
{
    // --study picks the study (dual-arm by default); the rest are the study's own arguments
    std::vector<std::string> args;
    std::string name = "dual-arm";
    bool named = false;
    for (size_t i = 0; i < allArgs.size(); ++i) {
        if (allArgs[i] != "--study") {
            args.push_back(allArgs[i]);
            continue;
        }
        if (i + 1 >= allArgs.size()) throw InputError("", 0, "--study", "missing value");
        if (named) throw InputError("", 0, "--study", "given twice");
        named = true;
        name = allArgs[++i];
    }
    // `reproduce --help`: the default study's options, then the studies
    if (!named && (std::find(args.begin(), args.end(), "--help") != args.end() || std::find(args.begin(), args.end(), "-h") != args.end())) {
        std::string text = "  --study NAME: the study (dual-arm by default):";
        for (const Study& study : studies()) text += "\n    " + study.name + ": " + study.summary;
        text += "\n    all: every study, each into DIR/<study>\n  sinergia-cli reproduce --study NAME --help: that study's options\n";
        try {
            return studies().front().run(args, services);
        } catch (const HelpRequested& help) {
            std::string usage = help.what();
            if (!usage.empty() && usage.back() != '\n') usage += "\n";
            throw HelpRequested(usage + text);
        }
    }
    if (name == "all") {
        // every study into DIR/<study>; --runs, --time-limit and --motion-order go to the studies that plan
        CliArgs cli(args, {{"out", "runs", "time-limit", "motion-order"}, {}, {}, 0, 0,
                           "sinergia-cli reproduce --study all --out DIR [--runs N] [--time-limit S] [--motion-order halving|in-order]\n"
                           "  every study, each into DIR/<study>; --runs, --time-limit and --motion-order go to every study but human-like-ik\n"});
        readMotionOrder(cli);  // a bad value before any study runs
        const std::string out = cli.required("out");
        int code = kExitSuccess;
        for (const Study& study : studies()) {
            std::vector<std::string> own = {"--out", (fs::path(out) / study.name).string()};
            if (study.name != "human-like-ik")
                for (const char* option : {"runs", "time-limit", "motion-order"})
                    if (auto value = cli.option(option)) own.insert(own.end(), {std::string("--") + option, *value});
            code = std::max(code, study.run(own, services));
        }
        return code;
    }
    std::string known = "all";
    for (const Study& study : studies()) {
        if (study.name == name) return study.run(args, services);
        known += (known.empty() ? "" : ", ") + study.name;
    }
    throw InputError("", 0, "--study", "unknown study '" + name + "' (" + known + ")");
}

}  // namespace sinergia::cli
