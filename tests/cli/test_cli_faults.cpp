// Faults: sinergia-cli killed with SIGKILL at moments spread over a run, as a power cut or an
// impatient user would. What it was writing is then the old file or the new one, never half a
// file another command accepts, and a re-run finishes the work.

#include "tests/cli/cli_runner.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace sinergia::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kDual = "scenes/dual_arm/scene.yaml";

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

/// Starts sinergia-cli with `args` (shell-quoted) from the repository root, output discarded.
pid_t startCli(const std::string& args)
{
    const std::string command =
        "cd '" SINERGIA_SOURCE_DIR "' && exec '" SINERGIA_CLI "' " + args + " >/dev/null 2>/dev/null";
    const pid_t pid = fork();
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

/// Runs `args` to its end: its wall time (to spread the kills over).
double runSeconds(const std::string& args)
{
    const auto start = Clock::now();
    const pid_t pid = startCli(args);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << args;
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Starts `args` and kills it (SIGKILL) after `seconds`, or lets it end first.
void killAfter(const std::string& args, double seconds)
{
    const pid_t pid = startCli(args);
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
}

bool parses(const std::string& text) { return !nlohmann::json::parse(text, nullptr, false).is_discarded(); }

int temporaryFiles(const std::string& dir)
{
    int n = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        n += entry.path().filename().string().find(".tmp-") != std::string::npos;
    return n;
}

// plan --out killed at 16 moments over its run: the path file is the old one or a whole new
// one that validate accepts; the next whole run removes the killed runs' temporaries.
TEST(Faults, PlanOutKilledLeavesTheOldOrTheNewFile)
{
    const std::string dir = scratchDir("fault-plan");
    const std::string out = dir + "/path.json";
    const std::string args = "plan " + kDual + " --start home --goal assembly_goal --seed 2 --out " + out;
    const double seconds = runSeconds(args);
    const std::string old = readText(out);
    int replaced = 0;
    for (int k = 0; k < 16; ++k) {
        killAfter("plan " + kDual + " --start home --goal assembly_goal --seed " + std::to_string(3 + k) + " --out " + out,
                  seconds * (k + 0.5) / 16.0);
        const std::string now = readText(out);
        if (now == old) continue;
        ++replaced;
        EXPECT_TRUE(parses(now)) << "kill " << k;
        EXPECT_EQ(runCli("validate " + kDual + " " + out).exitCode, 0) << "kill " << k;
    }
    runSeconds(args);
    EXPECT_EQ(temporaryFiles(dir), 0);
    EXPECT_EQ(runCli("validate " + kDual + " " + out).exitCode, 0);
    std::cout << "plan --out: " << replaced << " of 16 killed runs had replaced the file\n";
}

// bench killed three times at moments over its run; each re-run with the same --out resumes,
// and the last one ends with every run recorded once, every record line whole.
TEST(Faults, BenchKilledResumesToEveryRun)
{
    const std::string dir = scratchDir("fault-bench");
    std::ofstream(dir + "/exp.yaml") << "name: faults\nscene: " SINERGIA_SOURCE_DIR "/" + kDual +
                                            "\nruns: 3\ntime_limit: 2\nseed: 5\nqueries: 10\nselect: 2\ntasks: [pouring]\n";
    const std::string args = "bench " + dir + "/exp.yaml --out " + dir + "/b --quiet";
    const double seconds = runSeconds("bench " + dir + "/exp.yaml --out " + dir + "/whole --quiet");
    for (double at : {0.2, 0.5, 0.8}) killAfter(args, seconds * at);
    CliRun last = runCli("bench " + dir + "/exp.yaml --out " + dir + "/b --quiet");
    ASSERT_EQ(last.exitCode, 0) << last.err;
    EXPECT_EQ(last.json()["runs"], 3);
    std::ifstream records(dir + "/b/records.jsonl");
    std::string line;
    int lines = 0;
    while (std::getline(records, line)) {
        EXPECT_TRUE(parses(line)) << line;
        ++lines;
    }
    EXPECT_EQ(lines, 3);
    EXPECT_EQ(temporaryFiles(dir), 0);
    std::cout << "bench: " << last.json()["resumed_runs"] << " runs kept from the killed runs\n";
}

// reproduce killed into a folder holding a whole report: the folder is marked incomplete
// (no README.md beside INCOMPLETE.md) until a re-run writes it whole again; a re-run removes the
// files the earlier report listed, and nothing else.
TEST(Faults, ReproduceKilledIsMarkedIncompleteThenRedone)
{
    const std::string dir = scratchDir("fault-reproduce");
    const std::string args = "reproduce --study human-like-ik --out " + dir + "/r --subjects 2 --trials 2 --epochs 300";
    const double seconds = runSeconds(args);
    ASSERT_TRUE(fs::exists(dir + "/r/README.md"));
    for (double at : {0.1, 0.5, 0.9}) {
        killAfter(args, seconds * at);
        const bool whole = fs::exists(dir + "/r/README.md");
        const bool marked = fs::exists(dir + "/r/INCOMPLETE.md");
        EXPECT_NE(whole, marked) << "killed at " << at << " of the run: README.md and INCOMPLETE.md";
    }
    // what an earlier report wrote goes; what the folder held besides stays
    runSeconds(args);
    const std::string manifest = readText(dir + "/r/.report-files");
    for (const char* file : {"README.md\n", "summary.json\n", "fig10_similarity.png\n"})
        EXPECT_NE(manifest.find(file), std::string::npos) << file << " not in the manifest:\n" << manifest;
    std::ofstream(dir + "/r/bottle_assembly.path.json") << "{}";
    std::ofstream(dir + "/r/.report-files", std::ios::app) << "bottle_assembly.path.json\n../outside.txt\nlinked/victim.txt\n";
    std::ofstream(dir + "/outside.txt") << "not the report's";
    std::ofstream(dir + "/victim.txt") << "not the report's either";
    fs::create_directory_symlink(dir, dir + "/r/linked");
    std::ofstream(dir + "/r/mine.txt") << "the user's";
    // a user's file dated after the run (copied with its time, a wrong clock) is not the report's
    std::ofstream(dir + "/r/later.txt") << "the user's too";
    fs::last_write_time(dir + "/r/later.txt", fs::file_time_type::clock::now() + std::chrono::hours(24 * 365));
    runSeconds(args);
    EXPECT_TRUE(fs::exists(dir + "/r/README.md"));
    EXPECT_FALSE(fs::exists(dir + "/r/INCOMPLETE.md"));
    EXPECT_TRUE(parses(readText(dir + "/r/summary.json")));
    EXPECT_FALSE(fs::exists(dir + "/r/bottle_assembly.path.json")) << "a file of the earlier report stayed";
    EXPECT_TRUE(fs::exists(dir + "/r/mine.txt"));
    EXPECT_TRUE(fs::exists(dir + "/outside.txt"));
    EXPECT_TRUE(fs::exists(dir + "/victim.txt")) << "removed through a linked folder";
    runSeconds(args);
    EXPECT_TRUE(fs::exists(dir + "/r/later.txt")) << "a file dated later was taken for the report's";
    EXPECT_EQ(readText(dir + "/r/.report-files"), manifest);
    EXPECT_EQ(temporaryFiles(dir), 0);
}

// A bad option is refused before the report folder is touched: an older report stays whole;
// an --out that cannot be a folder is exit 2 naming it, for every study.
TEST(Faults, BadOptionsLeaveAnOlderReportAsItWas)
{
    const std::string dir = scratchDir("fault-options");
    std::ofstream(dir + "/README.md") << "older report\n";
    for (const char* option : {"--runs 0", "--operators 0", "--executions 0", "--seed -1", "--time-limit 0", "--operators 100 --executions 100"}) {
        const CliRun run = runCli("reproduce --out " + dir + " " + option);
        EXPECT_EQ(run.exitCode, 2) << option << ": " << run.err;
        EXPECT_EQ(readText(dir + "/README.md"), "older report\n") << option;
        EXPECT_FALSE(fs::exists(dir + "/INCOMPLETE.md")) << option;
    }
    std::ofstream(dir + "/afile") << "x";
    for (const char* study : {"dual-arm", "mobile-base", "hand-arm", "human-like-ik"})
        for (const std::string& out : {std::string("/proc/sinergia-report"), dir + "/afile"}) {
            const CliRun run = runCli(std::string("reproduce --study ") + study + " --out " + out);
            EXPECT_EQ(run.exitCode, 2) << study << " " << out << ": " << run.err;
            EXPECT_NE(run.err.find("'--out'"), std::string::npos) << study << ": " << run.err;
        }
}

}  // namespace
}  // namespace sinergia::test
