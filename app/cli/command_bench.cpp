#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/version.h"
#include "core/experiments/benchmark.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

namespace sinergia::cli {
namespace {

namespace fs = std::filesystem;

experiments::Shard parseShard(const std::string& text)
{
    experiments::Shard shard;
    char slash = 0;
    std::istringstream in(text);
    if (!(in >> shard.index >> slash >> shard.count) || slash != '/' || !in.eof() || shard.count < 1 || shard.index < 0 ||
        shard.index >= shard.count)
        throw InputError("", 0, "--shard", "expected K/N with 0 <= K < N, got '" + text + "'");
    return shard;
}

nlohmann::json experimentJson(const experiments::Experiment& e)
{
    nlohmann::json cases = nlohmann::json::array();
    for (const auto& c : e.cases) cases.push_back(c.name());
    return {{"name", e.name}, {"path", e.path}, {"scene", e.scenePath}, {"runs", e.runs}, {"time_limit_s", e.timeLimit},
            {"seed", e.seed}, {"threads", e.threads}, {"jobs", e.jobs}, {"queries", e.queries}, {"select", e.select},
            {"motion_resolution", e.motionResolution}, {"cases", cases}};
}

std::string provenance(const experiments::Experiment& e, const std::string& shard)
{
    std::ostringstream text;
    text << "Made by sinergia-cli " << kVersion << " from " << e.path << " (scene " << e.scenePath << "): " << e.runs
         << " runs per case, time limit " << e.timeLimit << " s, seed " << e.seed << ", " << e.select << " of "
         << e.queries << " task queries, planner threads " << e.threads << ", jobs " << e.jobs
         << (e.motionResolution > 0 ? ", motion resolution " + std::to_string(e.motionResolution) + " rad" : std::string())
         << ", machine threads "
         << std::thread::hardware_concurrency() << (shard.empty() ? "" : ", shard " + shard) << ".";
    return text.str();
}

void printProgress(const experiments::BenchmarkProgress& p)
{
    const double remaining = p.done > 0 ? p.elapsedSeconds / p.done * (p.total - p.done) : 0.0;
    std::cerr << "\r[" << std::setw(5) << p.done << "/" << p.total << "] " << std::setw(3) << 100 * p.done / std::max(1, p.total)
              << "%  elapsed " << std::fixed << std::setprecision(1) << p.elapsedSeconds << " s, remaining ~" << remaining
              << " s  " << p.current << "          " << std::flush;
    if (p.done == p.total) std::cerr << "\n";
}

int runMerge(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"out"}, {}, {}, 1, 10000, "sinergia-cli bench merge DIR... --out DIR"});
    const std::string out = cli.required("out");
    nlohmann::json experiment;
    std::vector<experiments::RunRecord> records;
    std::set<int> seen;
    for (const auto& dir : cli.positionals()) {
        const std::string file = (fs::path(dir) / "experiment.json").string();
        nlohmann::json e;
        try {
            e = nlohmann::json::parse(readTextFile(file));
        } catch (const nlohmann::json::parse_error& error) {
            throw InputError(file, 0, "", std::string("not JSON: ") + error.what());
        }
        e.erase("shard");
        if (experiment.is_null()) experiment = e;
        else if (e != experiment) throw InputError(file, 0, "", "a shard of another experiment (settings differ)");
        for (auto& r : experiments::readRunRecords(dir))
            if (seen.insert(r.index).second) records.push_back(std::move(r));
    }
    experiments::Experiment e;
    e.name = experiment["name"];
    e.path = experiment["path"];
    e.scenePath = experiment["scene"];
    e.runs = experiment["runs"];
    e.timeLimit = experiment["time_limit_s"];
    e.seed = experiment["seed"];
    e.threads = experiment["threads"];
    e.jobs = experiment["jobs"];
    e.queries = experiment["queries"];
    e.select = experiment["select"];
    e.motionResolution = experiment.value("motion_resolution", 0.0);
    experiments::writeBenchmarkResults(out, e, records, provenance(e, ""));
    writeFileAtomically((fs::path(out) / "experiment.json").string(), experiment.dump(2) + "\n");
    const size_t expected = experiment["cases"].size() * size_t(e.runs);
    printJson({{"out", out}, {"runs", records.size()}, {"expected_runs", expected}, {"complete", records.size() == expected}});
    return records.size() == expected ? kExitSuccess : kExitFailed;
}

}  // namespace

int runBench(const std::vector<std::string>& args, const Services& services)
{
    if (!args.empty() && args[0] == "merge") return runMerge({args.begin() + 1, args.end()});
    CliArgs cli(args, {{"out", "shard", "threads", "jobs", "runs", "time-limit", "resolution"}, {}, {"quiet"}, 1, 1,
                       "sinergia-cli bench EXPERIMENT.yaml --out DIR [--shard K/N] [--threads N] [--jobs N] [--runs N] "
                       "[--time-limit S] [--resolution RAD] [--quiet]\n   or: sinergia-cli bench merge DIR... --out DIR"});
    experiments::Experiment experiment = experiments::readExperiment(cli.positionals()[0]);
    experiment.threads = static_cast<int>(cli.integer("threads", experiment.threads, 0, 1024));
    experiment.jobs = static_cast<int>(cli.integer("jobs", experiment.jobs, 1, 1024));
    experiment.runs = static_cast<int>(cli.integer("runs", experiment.runs, 1, 1000000));
    experiment.timeLimit = cli.number("time-limit", experiment.timeLimit, 1e-3, 1e6);
    if (cli.option("resolution")) experiment.motionResolution = cli.number("resolution", 0.02, 1e-4, 10.0);
    const std::string shardText = cli.option("shard").value_or("");
    const experiments::Shard shard = shardText.empty() ? experiments::Shard{} : parseShard(shardText);
    const std::string out = cli.required("out");

    const auto records = experiments::runExperiment(experiment, services.planners, shard,
                                                 cli.flag("quiet") ? std::function<void(const experiments::BenchmarkProgress&)>()
                                                                   : printProgress);
    experiments::writeBenchmarkResults(out, experiment, records, provenance(experiment, shardText));
    nlohmann::json e = experimentJson(experiment);
    if (!shardText.empty()) e["shard"] = shardText;
    writeFileAtomically((fs::path(out) / "experiment.json").string(), e.dump(2) + "\n");
    int solved = 0;
    for (const auto& r : records) solved += r.status == "exact";
    printJson({{"out", out}, {"runs", records.size()}, {"solved", solved}, {"cases", experiment.cases.size()},
               {"summary", (fs::path(out) / "summary.md").string()}});
    return kExitSuccess;
}

}  // namespace sinergia::cli
