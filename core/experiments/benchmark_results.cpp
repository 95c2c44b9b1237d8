#include "core/experiments/benchmark.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/json_file.h"
#include "core/common/version.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace sinergia::experiments {
namespace fs = std::filesystem;
namespace {

const char* kStatuses[] = {"exact", "approximate", "timeout", "cancelled", "invalid_start", "invalid_goal", "no_query"};

int statusIndex(const std::string& status)
{
    for (int i = 0; i < 7; ++i)
        if (status == kStatuses[i]) return i;
    return 2;
}

double medianOf(std::vector<double> v)
{
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fileNameOf(const BenchmarkCase& c)
{
    std::string name = c.task + "__" + c.basis + "__" + c.planner;
    for (auto& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
    return name;
}

std::string hostname()
{
    char buffer[256] = {};
    return gethostname(buffer, sizeof buffer - 1) == 0 ? std::string(buffer) : std::string("unknown");
}

std::string now()
{
    const std::time_t t = std::time(nullptr);
    char text[64];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
    return text;
}

}  // namespace

nlohmann::json RunRecord::toJson() const
{
    return {{"index", index}, {"task", benchCase.task}, {"basis", benchCase.basis}, {"planner", benchCase.planner},
            {"params", benchCase.params}, {"run", run}, {"seed", seed}, {"status", status}, {"time_s", timeSeconds}, {"cpu_s", cpuSeconds},
            {"planning_cpu_s", planningCpuSeconds}, {"connect_checks", connectChecks},
            {"iterations", iterations}, {"tree_nodes", treeNodes}, {"collision_checks", collisionChecks},
            {"total_collision_checks", totalCollisionChecks}, {"valid_segments", validSegments}, {"valid_motions", validMotions}, {"length_rad", lengthRad},
            {"path_in_subspace", pathInSubspace}, {"peak_memory_mb", peakMemoryMb}, {"dimension", dimension},
            {"pmds", pmds}, {"winner", winner}, {"threads", threads}, {"jobs", jobs}, {"queries_kept", queriesKept},
            {"queries_valid", queriesValid}, {"queries_too_far", queriesTooFar},
            {"queries_projection_in_collision", queriesProjectionInCollision},
            {"queries_segment_in_collision", queriesSegmentInCollision},
            {"valid", valid}, {"human_likeness", humanLikeness}};
}

RunRecord RunRecord::fromJson(const nlohmann::json& j, const std::string& file)
{
    if (!j.is_object()) throw InputError(file, 0, "", "a run record is a JSON object");
    try {
        RunRecord r;
        r.index = j.at("index");
        r.benchCase.task = j.at("task");
        r.benchCase.basis = j.at("basis");
        r.benchCase.planner = j.at("planner");
        r.benchCase.params = j.at("params").get<std::map<std::string, std::string>>();
        r.run = j.at("run");
        r.seed = j.at("seed");
        r.status = j.at("status");
        r.timeSeconds = j.at("time_s");
        r.cpuSeconds = j.value("cpu_s", 0.0);
        r.planningCpuSeconds = j.value("planning_cpu_s", r.cpuSeconds);
        r.connectChecks = j.value("connect_checks", 0.0);
        r.iterations = j.at("iterations");
        r.treeNodes = j.at("tree_nodes");
        r.collisionChecks = j.at("collision_checks");
        r.totalCollisionChecks = j.at("total_collision_checks");
        r.validSegments = j.at("valid_segments");
        r.validMotions = j.value("valid_motions", -1.0);
        r.lengthRad = j.at("length_rad");
        r.pathInSubspace = j.at("path_in_subspace");
        r.peakMemoryMb = j.at("peak_memory_mb");
        r.dimension = j.at("dimension");
        r.pmds = j.at("pmds");
        r.winner = j.at("winner");
        r.threads = j.at("threads");
        r.jobs = j.at("jobs");
        r.queriesKept = j.at("queries_kept");
        r.queriesValid = j.value("queries_valid", 0);
        r.queriesTooFar = j.value("queries_too_far", 0);
        r.queriesProjectionInCollision = j.value("queries_projection_in_collision", 0);
        r.queriesSegmentInCollision = j.value("queries_segment_in_collision", 0);
        r.valid = j.at("valid");
        r.humanLikeness = j.value("human_likeness", -1.0);
        return r;
    } catch (const nlohmann::json::exception& e) {
        throw InputError(file, 0, "", std::string("malformed run record: ") + e.what());
    }
}

std::vector<CaseSummary> summarize(const std::vector<RunRecord>& records)
{
    std::vector<CaseSummary> summaries;
    std::map<std::string, std::map<std::string, std::vector<double>>> values;
    for (const auto& r : records) {
        auto found = std::find_if(summaries.begin(), summaries.end(),
                                  [&](const CaseSummary& s) { return s.benchCase.name() == r.benchCase.name(); });
        if (found == summaries.end()) {
            summaries.push_back({r.benchCase, 0, 0, 0, 0, {}, {}});
            found = summaries.end() - 1;
        }
        ++found->runs;
        found->pmds = r.pmds;
        found->dimension = r.dimension;
        auto& v = values[r.benchCase.name()];
        if (r.status != "exact") continue;
        ++found->solved;
        v["time_ms"].push_back(1e3 * r.timeSeconds);
        v["cpu_ms"].push_back(1e3 * r.cpuSeconds);
        v["planning_cpu_ms"].push_back(1e3 * r.planningCpuSeconds);
        v["connect_checks"].push_back(r.connectChecks);
        v["tree_nodes"].push_back(r.treeNodes);
        v["length_rad"].push_back(r.lengthRad);
        v["valid_segments"].push_back(r.validSegments);
        if (r.validMotions >= 0) v["valid_motions"].push_back(r.validMotions);
        v["collision_checks"].push_back(r.collisionChecks);
        v["path_in_subspace"].push_back(r.pathInSubspace);
        if (r.humanLikeness >= 0) v["human_likeness"].push_back(r.humanLikeness);
    }
    // in the order of the runs: records are sorted by index, cases are contiguous
    for (auto& s : summaries) {
        for (const auto& [metric, list] : values[s.benchCase.name()]) {
            double sum = 0.0;
            for (double x : list) sum += x;
            s.mean[metric] = list.empty() ? 0.0 : sum / double(list.size());
            s.median[metric] = medianOf(list);
        }
    }
    return summaries;
}

void writeBenchmarkResults(const std::string& directory, const Experiment& experiment,
                           const std::vector<RunRecord>& unsorted, const std::string& provenance)
{
    createOutputFolder((fs::path(directory) / "logs").string());
    std::vector<RunRecord> records = unsorted;
    std::sort(records.begin(), records.end(), [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });

    std::ostringstream lines;
    for (const auto& r : records) lines << dumpJson(r.toJson()) << '\n';
    writeFileAtomically((fs::path(directory) / "records.jsonl").string(), lines.str());

    // Table II: rows are metrics, one column per case
    const auto summaries = summarize(records);
    struct Row {
        const char* label;
        std::function<std::string(const CaseSummary&, bool)> value;
    };
    auto metric = [](const char* key, int precision) {
        return [key, precision](const CaseSummary& s, bool median) {
            const auto& m = median ? s.median : s.mean;
            auto it = m.find(key);
            std::ostringstream text;
            text << std::fixed << std::setprecision(precision) << (it == m.end() ? 0.0 : it->second);
            return s.solved ? text.str() : std::string("-");
        };
    };
    const std::vector<Row> rows = {
        {"# of used PMDs", [](const CaseSummary& s, bool) { return std::to_string(s.pmds); }},
        {"Space dimension", [](const CaseSummary& s, bool) { return std::to_string(s.dimension); }},
        {"Success rate [%]", [](const CaseSummary& s, bool) {
             std::ostringstream t;
             t << std::fixed << std::setprecision(0) << 100.0 * s.solved / std::max(1, s.runs);
             return t.str();
         }},
        {"Used time [ms]", metric("time_ms", 2)},
        {"CPU time [ms]", metric("cpu_ms", 2)},
        {"CPU time of the planners alone [ms]", metric("planning_cpu_ms", 2)},
        {"# of tree nodes", metric("tree_nodes", 2)},
        {"Solution length [rad]", metric("length_rad", 3)},
        {"Valid segments [%]", metric("valid_segments", 2)},
        {"Valid motions, refused ends counted [%]", [metric](const CaseSummary& s, bool median) {
             return (median ? s.median : s.mean).count("valid_motions") ? metric("valid_motions", 2)(s, median) : std::string("-");
         }},
        {"# of collision checks", metric("collision_checks", 2)},
        {"of which on c_s -> c'_s, c'_g -> c_g", metric("connect_checks", 2)},
        {"Path in B_q [%]", metric("path_in_subspace", 2)},
        {"Human-likeness Q_P", [metric](const CaseSummary& s, bool median) {
             return (median ? s.median : s.mean).count("human_likeness") ? metric("human_likeness", 3)(s, median) : std::string("-");
         }},
    };
    std::ostringstream md, csv;
    md << "# " << experiment.name << "\n\n" << provenance << "\n\n";
    csv << "statistic,metric";
    for (const auto& s : summaries) csv << ',' << s.benchCase.name();
    csv << '\n';
    for (bool median : {false, true}) {
        md << "## " << (median ? "Median" : "Mean") << " over the solved runs\n\n| Task / PMDs of |";
        for (const auto& s : summaries) md << ' ' << s.benchCase.task << " / " << s.benchCase.basis << " |";
        md << "\n|---|";
        for (size_t i = 0; i < summaries.size(); ++i) md << "---|";
        md << '\n';
        for (const auto& row : rows) {
            md << "| " << row.label << " |";
            csv << (median ? "median" : "mean") << ",\"" << row.label << '"';
            for (const auto& s : summaries) {
                md << ' ' << row.value(s, median) << " |";
                csv << ',' << row.value(s, median);
            }
            md << '\n';
            csv << '\n';
        }
        md << '\n';
    }
    writeFileAtomically((fs::path(directory) / "summary.md").string(), md.str());
    writeFileAtomically((fs::path(directory) / "summary.csv").string(), csv.str());

    // one OMPL benchmark log per case
    for (const auto& s : summaries) {
        std::ostringstream log;
        double total = 0.0;
        for (const auto& r : records)
            if (r.benchCase.name() == s.benchCase.name()) total += r.timeSeconds;
        log << "OMPL version 1.5.2\n";
        log << "Experiment " << experiment.name << "_" << fileNameOf(s.benchCase) << "\n";
        log << "Running on " << hostname() << "\n";
        log << "Starting at " << now() << "\n";
        log << "<<<|\nSinergia " << kVersion << ": task " << s.benchCase.task << " with the PMDs of " << s.benchCase.basis
            << "\n" << provenance << "\n|>>>\n";
        log << "<<<|\nhardware threads " << std::thread::hardware_concurrency() << "\n|>>>\n";
        log << experiment.seed << " is the random seed\n";
        log << experiment.timeLimit << " seconds per run\n";
        log << "0 MB per run\n";
        log << s.runs << " runs per planner\n";
        log << total << " seconds spent to collect the data\n";
        log << "1 enum types\nstatus";
        for (const char* status : kStatuses) log << '|' << status;
        log << "\n1 planners\ngeometric_" << s.benchCase.planner << "\n";
        log << "4 common properties\n";
        log << "pmds INTEGER = " << s.pmds << "\n";
        log << "space_dimension INTEGER = " << s.dimension << "\n";
        log << "threads INTEGER = " << experiment.threads << "\n";
        log << "task_queries INTEGER = " << experiment.select << "\n";
        log << "13 properties for each run\n"
               "time REAL\nsolved BOOLEAN\nstatus ENUM\napproximate solution BOOLEAN\ncorrect solution BOOLEAN\n"
               "iterations INTEGER\ngraph states INTEGER\ncollision checks INTEGER\nvalid segments REAL\n"
               "solution length REAL\npath in subspace REAL\nmemory REAL\nhuman likeness REAL\n";
        log << s.runs << " runs\n";
        for (const auto& r : records) {
            if (r.benchCase.name() != s.benchCase.name()) continue;
            log << r.timeSeconds << "; " << (r.status == "exact" ? 1 : 0) << "; " << statusIndex(r.status) << "; "
                << (r.status == "approximate" ? 1 : 0) << "; " << (r.valid ? 1 : 0) << "; " << (long long)r.iterations << "; "
                << (long long)r.treeNodes << "; " << (long long)r.collisionChecks << "; " << r.validSegments << "; "
                << r.lengthRad << "; " << r.pathInSubspace << "; " << r.peakMemoryMb << "; " << r.humanLikeness << ";\n";
        }
        log << ".\n";
        writeFileAtomically((fs::path(directory) / "logs" / (fileNameOf(s.benchCase) + ".log")).string(), log.str());
    }
}

std::vector<RunRecord> readRunRecords(const std::string& directory, bool dropTornLastLine)
{
    const std::string file = (fs::path(directory) / "records.jsonl").string();
    std::error_code error;
    if (!fs::exists(file, error)) throw InputError(file, 0, "", "no run records here (records.jsonl)");
    checkInputFile(file, std::uintmax_t(16) << 30);
    std::ifstream in(file);
    if (!in) throw InputError(file, 0, "", "no run records here (records.jsonl)");
    std::vector<RunRecord> records;
    int line = 0;
    for (std::string text; std::getline(in, text);) {
        ++line;
        if (text.empty()) continue;
        // a line without its newline is the last one, cut by a kill while it was written
        const bool torn = in.eof();
        try {
            records.push_back(RunRecord::fromJson(parseJsonText(text, file), file));
        } catch (const InputError& e) {
            if (torn && dropTornLastLine) break;
            throw InputError(file, line, e.field(), e.message());
        }
    }
    return records;
}

}  // namespace sinergia::experiments
