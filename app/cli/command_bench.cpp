#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/json_file.h"
#include "core/common/version.h"
#include "core/experiments/benchmark.h"
#include "core/planning/task_planner.h"

#include <filesystem>
#include <fstream>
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
            {"motion_order", planning::motionCheckOrderName(e.motionOrder)}, {"metric", planning::jointMetricName(e.metric)},
            {"motion_resolution", e.motionResolution}, {"cases", cases},
            // how a run's task queries race (planTask); its seeds (runSeed) changed with it
            {"winner", planning::kTaskWinnerRule}};
}

std::string provenance(const experiments::Experiment& e, const std::string& shard)
{
    std::ostringstream text;
    text << "Made by sinergia-cli " << kVersion << " from " << e.path << " (scene " << e.scenePath << "): " << e.runs
         << " runs per case, time limit " << e.timeLimit << " s, seed " << e.seed << ", " << e.select << " of "
         << e.queries << " task queries, planner threads " << e.threads << ", jobs " << e.jobs << ", machine threads "
         << std::thread::hardware_concurrency() << ", motions checked " << planning::motionCheckOrderDescription(e.motionOrder)
         << (e.motionResolution > 0 ? " every " + formatNumber(e.motionResolution) + " rad" : std::string(" at the scene's resolution"))
         << ", distances in " << planning::jointMetricName(e.metric) << (shard.empty() ? "" : ", shard " + shard) << ".";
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

/// A bench folder's experiment.json. A folder from before the motion order was recorded
/// counted its checks in order: it reads as "in-order"; one from before the metric was
/// recorded measured in radians; one from before the motion resolution was recorded reads as
/// the scene's (0), which it was unless --resolution was given; one from before the winner
/// rule was recorded raced on the wall clock.
nlohmann::json readFolderExperiment(const std::string& file)
{
    nlohmann::json e = readJsonFile(file);
    if (!e.is_object()) throw InputError(file, 0, "", "not a bench experiment.json (expected an object)");
    if (!e.contains("motion_order")) e["motion_order"] = planning::motionCheckOrderName(planning::MotionCheckOrder::InOrder);
    if (!e.contains("metric")) e["metric"] = planning::jointMetricName(planning::JointMetric::Radians);
    if (!e.contains("motion_resolution")) e["motion_resolution"] = 0.0;
    // before 2026-12-25 a run's task queries raced on the wall clock (and a run past the
    // 1000th took the next seed's run seeds): such a folder is not resumed or merged with these
    if (!e.contains("winner")) e["winner"] = "wall-clock";
    return e;
}

/// What makes two experiment.json different experiments, as "'key' is A there and B here", or
/// "" when they are one: every setting but how its runs were spread over processes (`jobs`) and
/// where its file was read from (`path`); scenes compared as canonical paths, so that a
/// checkout reached through a link is the same.
std::string settingsDifference(const nlohmann::json& there, const nlohmann::json& here)
{
    std::set<std::string> keys;
    for (const auto& [key, value] : there.items()) keys.insert(key);
    for (const auto& [key, value] : here.items()) keys.insert(key);
    for (const std::string& key : keys) {
        if (key == "jobs" || key == "path") continue;
        const nlohmann::json a = there.value(key, nlohmann::json()), b = here.value(key, nlohmann::json());
        if (key == "scene" && a.is_string() && b.is_string()) {
            std::error_code ignored;
            if (fs::weakly_canonical(a.get<std::string>(), ignored) == fs::weakly_canonical(b.get<std::string>(), ignored)) continue;
        }
        if (a != b) return "'" + key + "' is " + dumpJson(a) + " there and " + dumpJson(b) + " here";
    }
    return "";
}

int runMerge(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"out"}, {}, {}, 1, 10000, "sinergia-cli bench merge DIR... --out DIR"});
    const std::string out = cli.required("out");
    createOutputFolder(out);
    const FolderLock lock(out, "--out");
    nlohmann::json experiment;
    std::vector<experiments::RunRecord> records;
    std::set<int> seen;
    for (const auto& dir : cli.positionals()) {
        const std::string file = (fs::path(dir) / "experiment.json").string();
        nlohmann::json e = readFolderExperiment(file);
        e.erase("shard");
        if (experiment.is_null()) experiment = e;
        else if (const std::string difference = settingsDifference(e, experiment); !difference.empty())
            throw InputError(file, 0, "", "a shard of another experiment (" + difference + ")");
        for (auto& r : experiments::readRunRecords(dir))
            if (seen.insert(r.index).second) records.push_back(std::move(r));
    }
    experiments::Experiment e;
    try {
        e.name = experiment.at("name");
        e.path = experiment.at("path");
        e.scenePath = experiment.at("scene");
        e.runs = experiment.at("runs");
        e.timeLimit = experiment.at("time_limit_s");
        e.seed = experiment.at("seed");
        e.threads = experiment.at("threads");
        e.jobs = experiment.at("jobs");
        e.queries = experiment.at("queries");
        e.select = experiment.at("select");
        e.motionResolution = experiment.value("motion_resolution", 0.0);
        e.motionOrder = planning::motionCheckOrderFromName(experiment.at("motion_order").get<std::string>(), "motion_order");
        e.metric = planning::jointMetricFromName(experiment.at("metric").get<std::string>(), "metric");
        if (!experiment.at("cases").is_array()) throw InputError("", 0, "cases", "expected a list");
    } catch (const nlohmann::json::exception& error) {
        throw InputError((fs::path(cli.positionals().front()) / "experiment.json").string(), 0, "",
                         std::string("not a bench experiment.json: ") + error.what());
    } catch (const InputError& error) {
        throw InputError((fs::path(cli.positionals().front()) / "experiment.json").string(), 0, error.field(), error.message());
    }
    const size_t expected = experiment["cases"].size() * size_t(e.runs);
    // shards still missing: the summary says so, and which cases lack runs
    std::string missing;
    if (records.size() < expected) {
        std::vector<int> perCase(experiment["cases"].size(), 0);
        for (const auto& r : records)
            if (r.index >= 0 && size_t(r.index) < expected) ++perCase[size_t(r.index / e.runs)];
        std::string cases;
        for (size_t c = 0; c < perCase.size(); ++c)
            if (perCase[c] < e.runs)
                cases += (cases.empty() ? "" : ", ") + experiment["cases"][c].dump() + " " + std::to_string(perCase[c]) + "/" +
                         std::to_string(e.runs);
        missing = " **Incomplete: " + std::to_string(records.size()) + " of " + std::to_string(expected) +
                  " runs merged; cases short of runs: " + cases + ".**";
    }
    experiments::writeBenchmarkResults(out, e, records, provenance(e, "") + missing);
    writeFileAtomically((fs::path(out) / "experiment.json").string(), dumpJson(experiment, 2) + "\n");
    printJson({{"out", out}, {"runs", records.size()}, {"expected_runs", expected}, {"complete", records.size() == expected}});
    return records.size() == expected ? kExitSuccess : kExitFailed;
}

}  // namespace

int runBench(const std::vector<std::string>& args, const Services& services)
{
    if (!args.empty() && args[0] == "merge") return runMerge({args.begin() + 1, args.end()});
    CliArgs cli(args, {{"out", "shard", "threads", "jobs", "runs", "time-limit", "resolution", "motion-order", "metric"}, {}, {"quiet"}, 1, 1,
                       "sinergia-cli bench EXPERIMENT.yaml --out DIR [--shard K/N] [--threads N] [--jobs N] [--runs N] "
                       "[--time-limit S] [--resolution RAD] [--motion-order halving|in-order] [--metric radians|ranges] [--quiet]\n   or: sinergia-cli bench merge DIR... --out DIR"});
    experiments::Experiment experiment = experiments::readExperiment(cli.positionals()[0]);
    experiment.threads = static_cast<int>(cli.integer("threads", experiment.threads, 0, limits::kMaxThreads));
    experiment.jobs = static_cast<int>(cli.integer("jobs", experiment.jobs, 1, 1024));
    experiment.runs = static_cast<int>(cli.integer("runs", experiment.runs, 1, 1000000));
    if (cli.option("runs")) experiments::checkRunSeeds(experiment.seed, experiment.runs, "", "--runs");
    experiment.timeLimit = cli.number("time-limit", experiment.timeLimit, limits::kMinTimeLimit, limits::kMaxTimeLimit);
    if (cli.option("resolution")) experiment.motionResolution = cli.number("resolution", 0.02, limits::kMinMotionResolution, limits::kMaxMotionResolution);
    if (cli.option("motion-order")) experiment.motionOrder = readMotionOrder(cli);
    experiment.metric = readMetric(cli, experiment.metric);
    const std::string shardText = cli.option("shard").value_or("");
    const experiments::Shard shard = shardText.empty() ? experiments::Shard{} : parseShard(shardText);
    const std::string out = cli.required("out");

    // the folder: new, or the same experiment's to resume
    nlohmann::json e = experimentJson(experiment);
    if (!shardText.empty()) e["shard"] = shardText;
    const fs::path folder(out);
    const std::string experimentFile = (folder / "experiment.json").string();
    const std::string recordsFile = (folder / "records.jsonl").string();
    createOutputFolder(out);
    const FolderLock lock(out, "--out");
    std::error_code error;
    std::vector<experiments::RunRecord> previous;
    if (fs::exists(experimentFile, error)) {
        const nlohmann::json existing = readFolderExperiment(experimentFile);
        if (const std::string difference = settingsDifference(existing, e); !difference.empty()) {
            const std::string order = existing["motion_order"].is_string() ? existing["motion_order"].get<std::string>() : "";
            std::string hint = order != e["motion_order"].get<std::string>() ? "; its motions were checked " + order +
                                                                                   ": --motion-order " + order + " resumes it"
                                                                             : "";
            if (hint.empty() && existing["motion_resolution"] != e["motion_resolution"]) {
                const double was = existing["motion_resolution"].is_number() ? existing["motion_resolution"].get<double>() : 0.0;
                hint = was > 0 ? "; its motions were checked every " + formatNumber(was) + " rad: --resolution " + formatNumber(was) + " resumes it"
                               : "; its motions were checked at the scene's resolution: leave out --resolution to resume it";
            }
            throw InputError(out, 0, "--out",
                             "holds results of another experiment or other settings (its experiment.json differs: " + difference +
                                 hint + "): give another --out, or remove the folder to start again");
        }
        if (fs::exists(recordsFile, error)) {
            // a run recorded twice (records concatenated by hand) is one run, as for merge
            size_t repeated = 0;
            for (auto& r : experiments::readRunRecords(out, true)) {
                if (experiment.completedRuns.insert(r.index).second) previous.push_back(std::move(r));
                else ++repeated;
            }
            if (repeated > 0) std::cerr << "resuming: " << repeated << " repeated run records dropped from " << recordsFile << "\n";
        }
    } else if (fs::exists(recordsFile, error)) {
        throw InputError(recordsFile, 0, "--out", "run records without experiment.json: not a bench folder that can be resumed");
    } else {
        writeFileAtomically(experimentFile, dumpJson(e, 2) + "\n");
    }
    // the records file holds whole lines only (a torn last line dropped), then each run is
    // appended as it finishes: a killed bench loses at most the runs in progress
    {
        std::ostringstream lines;
        for (const auto& r : previous) lines << dumpJson(r.toJson()) << '\n';
        writeFileAtomically(recordsFile, lines.str());
    }
    std::ofstream appended(recordsFile, std::ios::app);
    if (!appended) throw InputError(recordsFile, 0, "--out", "cannot append run records");
    if (!previous.empty() && !cli.flag("quiet"))
        std::cerr << "resuming: " << previous.size() << " runs already in " << recordsFile << "\n";
    const bool quiet = cli.flag("quiet");
    bool appendFailed = false;  // reported after the runs: this runs on the worker threads
    auto progress = [&](const experiments::BenchmarkProgress& p) {
        if (p.record && !appendFailed) {
            appended << dumpJson(p.record->toJson()) << '\n' << std::flush;
            appendFailed = !appended;
        }
        if (!quiet) printProgress(p);
    };

    auto records = experiments::runExperiment(experiment, services.planners, shard, progress);
    appended.close();
    if (appendFailed) std::cerr << "sinergia-cli bench: could not append every run to " << recordsFile << " (disk full?)\n";
    records.insert(records.begin(), previous.begin(), previous.end());
    experiments::writeBenchmarkResults(out, experiment, records, provenance(experiment, shardText));
    int solved = 0;
    for (const auto& r : records) solved += r.status == "exact";
    printJson({{"out", out}, {"runs", records.size()}, {"solved", solved}, {"cases", experiment.cases.size()},
               {"summary", (fs::path(out) / "summary.md").string()}, {"resumed_runs", previous.size()}});
    return kExitSuccess;
}

}  // namespace sinergia::cli
