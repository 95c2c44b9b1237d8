#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "widgets/plots/synergy_plots.h"
#include "core/common/error.h"
#include "core/synergy/kautham_synergy_tree.h"
#include "core/synergy/likeness.h"
#include "core/synergy/synergy_basis.h"
#include "core/synergy/task_map.h"
#include "core/synergy/time_fit.h"
#include "core/synergy/velocity_partition.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace sinergia::cli {
namespace {

int runCompute(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"alpha", "beta", "out", "name", "plot"}, {}, {}, 1, 1,
                       "sinergia-cli synergies compute joints.csv [--alpha 0.05] [--beta 0.05] [--name TASK (default: the file name without .joints.csv)] --out basis.json [--plot spectrum.png]"});
    const synergy::JointTable table = synergy::readJointCsv(cli.positionals()[0]);
    const double alpha = cli.number("alpha", 0.05, 1e-9, 1.0 - 1e-9), beta = cli.number("beta", 0.05, 0.0, 1.0 - 1e-9);
    synergy::SynergyBasis basis;
    try {
        basis = synergy::computeSynergyBasis(table, alpha, beta);
    } catch (const InputError& e) {
        throw inFile(e, cli.positionals()[0]);  // too few samples, or samples that overflow
    }
    // free.joints.csv (demo map's name for the Free-movement table) names the basis free
    std::string stem = std::filesystem::path(cli.positionals()[0]).stem().string();
    if (stem.size() > 7 && stem.compare(stem.size() - 7, 7, ".joints") == 0) stem.resize(stem.size() - 7);
    basis.name = cli.option("name").value_or(stem);
    const std::string out = cli.required("out");
    synergy::writeBasisJson(out, basis);
    if (auto plot = cli.option("plot")) plots::plotVarianceSpectrum(basis, *plot);
    printJson({{"name", basis.name}, {"samples", basis.samples}, {"runs", synergy::tableRuns(table).size()},
               {"largest_step_rad", synergy::largestStepWithinRuns(table)}, {"dimension", basis.dimension()}, {"q", basis.q},
               {"lambda", basis.lambda}, {"total_variance", basis.totalVariance()}, {"data_hash", basis.dataHash},
               {"out", out}});
    return kExitSuccess;
}

int runVelocity(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"min-samples", "rate", "window", "max-depth", "out", "kautham-xml"}, {}, {}, 1, 1,
                       "sinergia-cli synergies velocity joints.csv [--min-samples 500] [--rate 50] [--window 5] "
                       "[--max-depth 12] --out partition.json [--kautham-xml tree.xml]"});
    const synergy::JointTable table = synergy::readJointCsv(cli.positionals()[0]);
    const synergy::VelocitySamples samples = synergy::jointVelocities(
        table, cli.number("rate", 50.0, 1e-3, 1e6), static_cast<int>(cli.integer("window", 5, 1, 1000)));
    const synergy::VelocityPartition partition = synergy::buildVelocityPartition(
        samples, static_cast<int>(cli.integer("min-samples", 500, 2, 100000000)), static_cast<int>(cli.integer("max-depth", 12, 0, 64)));
    const std::string out = cli.required("out");
    synergy::writePartitionJson(out, partition);
    if (auto xml = cli.option("kautham-xml")) synergy::writeKauthamSynergyTree(*xml, partition);
    printJson({{"samples", samples.positions.rows()}, {"runs", synergy::tableRuns(table).size()},
               {"single_sample_runs_left_out", samples.isolatedSamples},
               {"cells", partition.leaves().size()}, {"nodes", partition.nodes.size()},
               {"min_samples", partition.minSamples}, {"out", out}});
    return kExitSuccess;
}

int runShow(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{}, {}, {"json"}, 1, 1, "sinergia-cli synergies show basis.json [--json]"});
    const synergy::SynergyBasis basis = synergy::readBasisJson(cli.positionals()[0]);
    nlohmann::json rows = nlohmann::json::array();
    double accumulated = 0.0;
    for (int j = 0; j < basis.dimension(); ++j) {
        accumulated += basis.varianceFraction[j];
        rows.push_back({{"pmd", j + 1}, {"variance", basis.varianceFraction[j]}, {"accumulated", accumulated},
                        {"sigma", basis.sigma[j]}});
    }
    if (cli.flag("json")) {
        printJson({{"name", basis.name}, {"rows", rows}, {"total_variance", basis.totalVariance()}, {"q", basis.q},
                   {"lambda", basis.lambda}, {"samples", basis.samples}});
        return kExitSuccess;
    }
    // Table I of seed 001: variance and accumulated variance per PMD
    std::cout << "basis " << (basis.name.empty() ? cli.positionals()[0] : basis.name) << " (" << basis.samples
              << " samples)\n";
    std::cout << "PMD   var.     acc.    sigma [rad]\n";
    for (const auto& r : rows)
        std::cout << std::setw(3) << r["pmd"].get<int>() << std::fixed << std::setprecision(1) << std::setw(7)
                  << 100.0 * r["variance"].get<double>() << "% " << std::setw(6) << 100.0 * r["accumulated"].get<double>()
                  << "%  " << std::setprecision(4) << r["sigma"].get<double>() << "\n";
    std::cout << std::setprecision(3) << "total variance " << basis.totalVariance() << " rad^2, q = " << basis.q
              << " (beta " << basis.beta << "), lambda = " << std::setprecision(4) << basis.lambda << " (alpha "
              << basis.alpha << ")\n";
    return kExitSuccess;
}

}  // namespace

int runSynergies(const std::vector<std::string>& args, const Services&)
{
    if (asksForHelp(args)) throw HelpRequested("usage: sinergia-cli synergies compute|show|velocity ... (each with --help)");
    if (args.empty()) throw InputError("", 0, "", "usage: sinergia-cli synergies compute|show|velocity ...");
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "compute") return runCompute(rest);
    if (args[0] == "show") return runShow(rest);
    if (args[0] == "velocity") return runVelocity(rest);
    throw InputError("", 0, args[0], "unknown synergies command (compute, show, velocity)");
}

int runLikeness(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"names", "out", "variance-floor", "plot"}, {}, {}, 2, 1000,
                       "sinergia-cli likeness basis.json basis.json... [--names a,b,...] [--variance-floor 1e-8] --out likeness.json [--plot heatmap.png]"});
    std::vector<synergy::SynergyBasis> bases;
    std::vector<std::string> names;
    for (const auto& file : cli.positionals()) {
        bases.push_back(synergy::readBasisJson(file));
        names.push_back(bases.back().name.empty() ? std::filesystem::path(file).stem().string() : bases.back().name);
    }
    if (cli.option("names")) {
        names = cli.list("names");
        if (names.size() != bases.size())
            throw InputError("", 0, "--names", "gives " + std::to_string(names.size()) + " names for " +
                                                   std::to_string(bases.size()) + " bases");
    }
    synergy::LikenessOptions options;
    options.varianceFloor = cli.number("variance-floor", options.varianceFloor, 0.0, 1.0);
    const synergy::LikenessMatrix matrix = synergy::likenessMatrix(bases, names, options);
    const std::string out = cli.required("out");
    synergy::writeLikenessJson(out, matrix);
    if (auto plot = cli.option("plot")) plots::plotLikenessHeatmap(matrix, *plot);
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < matrix.values.rows(); ++i) rows.push_back(toJson(matrix.values.row(i).transpose()));
    printJson({{"tasks", names}, {"likeness", rows}, {"out", out}});
    return kExitSuccess;
}

int runTaskMap(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"dims", "origin", "out", "family-threshold", "plot"}, {}, {}, 1, 1,
                       "sinergia-cli taskmap likeness.json [--dims 3] [--origin NAME] [--family-threshold 0.5] --out map.json [--plot map.png]"});
    const synergy::LikenessMatrix matrix = synergy::readLikenessJson(cli.positionals()[0]);
    std::string origin = cli.option("origin").value_or("");
    if (origin.empty())
        for (const auto& t : matrix.tasks)
            if (t == "free") origin = t;
    const synergy::TaskMap map = synergy::computeTaskMap(matrix, static_cast<int>(cli.integer("dims", 3, 1, 3)), origin,
                                                         cli.number("family-threshold", 0.5, 0.0, 1.0));
    const std::string out = cli.required("out");
    synergy::writeTaskMapJson(out, map);
    if (auto plot = cli.option("plot")) plots::plotTaskMap(map, *plot);
    printJson({{"tasks", map.tasks}, {"max_relative_error", map.maxRelativeError},
               {"mds_max_relative_error", map.mdsMaxRelativeError}, {"families", map.families}, {"origin", map.origin},
               {"out", out}});
    return kExitSuccess;
}

int runFitTime(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"out", "likeness", "plot"}, {}, {}, 1, 1,
                       "sinergia-cli fit-time table.csv [--likeness likeness.json] --out fit.json [--plot fit.png]"});
    std::optional<synergy::LikenessMatrix> matrix;
    if (auto file = cli.option("likeness")) matrix = synergy::readLikenessJson(*file);
    const auto rows = synergy::readTimeTable(cli.positionals()[0], matrix ? &*matrix : nullptr);
    const synergy::TimeFit fit = synergy::fitPlanningTime(rows);
    const std::string out = cli.required("out");
    synergy::writeTimeFitJson(out, fit);
    if (auto plot = cli.option("plot")) plots::plotTimeFit(fit, *plot);
    printJson({{"kappa_0", fit.kappa0}, {"kappa_L", fit.kappaL}, {"kappa_q", fit.kappaQ}, {"r_squared", fit.rSquared},
               {"rows", fit.rows.size()},
               {"rows_in_fit", std::count_if(fit.rows.begin(), fit.rows.end(), [](const auto& r) { return r.inFit; })},
               {"out", out}});
    return kExitSuccess;
}

}  // namespace sinergia::cli
