// The corpus test: writes every malformed input of corpus_cases.cpp into a folder, runs each
// through the sinergia-cli command that reads it, and checks that the answer is exit 2 with the
// file named, no crash (signal), no hang (a timeout) and no more than a memory bound
// (RLIMIT_AS). Prints one line per failing case and a summary; exits 1 when any case fails.
//
//   run_corpus CLI SOURCE_DIR WORK_DIR [--jobs N] [--timeout S] [--memory-mb M] [--only TEXT]
//   run_corpus --write DIR SOURCE_DIR      (write the files only, e.g. as fuzzing seeds)

#include "tests/corpus/corpus_cases.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <signal.h>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using sinergia::corpus::Case;

namespace {

struct Options {
    std::string cli, source, work;
    int jobs = 2;
    double timeout = 30.0;
    long memoryMb = 1024;
    std::string only;
};

std::string replaceAll(std::string text, const std::string& from, const std::string& to)
{
    for (size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) text.replace(at, from.size(), to);
    return text;
}

std::string safeName(const std::string& name) { return replaceAll(name, "/", "_"); }

std::string pathOf(const Case& c, const std::string& corpus)
{
    return c.kind == Case::Kind::Existing ? c.file : (fs::path(corpus) / c.file).string();
}

/// Writes the case's file (or special file) and its extras.
void writeCase(const Case& c, const std::string& corpus)
{
    const std::string path = pathOf(c, corpus);
    switch (c.kind) {
    case Case::Kind::Regular: std::ofstream(path, std::ios::binary) << c.contents; break;
    case Case::Kind::Folder: fs::create_directories(path); break;
    case Case::Kind::Fifo:
        if (!fs::exists(path) && ::mkfifo(path.c_str(), 0600) != 0) throw std::runtime_error("mkfifo " + path);
        break;
    case Case::Kind::Existing: break;
    }
    for (const auto& [name, contents] : c.extras) std::ofstream(fs::path(corpus) / name, std::ios::binary) << contents;
}

struct Outcome {
    bool passed = false;
    std::string why;
    double seconds = 0.0;
};

std::string readFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

Outcome runCase(const Case& c, const Options& o, const std::string& corpus)
{
    const std::string dir = (fs::path(o.work) / "runs" / safeName(c.name)).string();
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string file = pathOf(c, corpus);
    std::vector<std::string> args{o.cli};
    for (const auto& a : c.args)
        args.push_back(replaceAll(replaceAll(replaceAll(a, "{file}", file), "{dir}", dir), "{corpus}", corpus));
    const std::string mustName =
        c.mustName.empty() ? file : replaceAll(replaceAll(c.mustName, "{dir}", dir), "{corpus}", corpus);
    const std::string outFile = dir + "/stdout.txt", errFile = dir + "/stderr.txt";

    const auto begin = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
        // the child: bounded memory, its own process group, output to files
        if (o.memoryMb > 0) {  // 0: no limit (sanitizer builds reserve terabytes of address space)
            rlimit memory{};
            memory.rlim_cur = memory.rlim_max = rlim_t(o.memoryMb) << 20;
            ::setrlimit(RLIMIT_AS, &memory);
        }
        rlimit core{};
        ::setrlimit(RLIMIT_CORE, &core);
        ::setpgid(0, 0);
        const int out = ::open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(out, 1);
        ::dup2(err, 2);
        const int in = ::open("/dev/null", O_RDONLY);
        ::dup2(in, 0);
        if (::chdir(dir.c_str()) != 0) ::_exit(127);
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    Outcome outcome;
    int status = 0;
    bool timedOut = false;
    for (;;) {
        const pid_t done = ::waitpid(pid, &status, WNOHANG);
        if (done == pid) break;
        outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        if (outcome.seconds > o.timeout) {
            ::kill(-pid, SIGKILL);
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            timedOut = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));  // polling a child, not synchronising threads
    }
    outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    const std::string err = readFile(errFile);
    const std::string firstLine = err.substr(0, err.find('\n'));
    if (timedOut) outcome.why = "hang: killed after " + std::to_string(o.timeout) + " s";
    else if (WIFSIGNALED(status)) outcome.why = std::string("crash: signal ") + strsignal(WTERMSIG(status));
    else if (!WIFEXITED(status)) outcome.why = "did not exit";
    else if (WEXITSTATUS(status) != c.expectedExit)
        outcome.why = "exit " + std::to_string(WEXITSTATUS(status)) + " (expected " + std::to_string(c.expectedExit) + ")";
    else if (err.find("internal error") != std::string::npos) outcome.why = "an internal error";
    else if (err.find(mustName) == std::string::npos) outcome.why = "the message does not name " + mustName;
    outcome.passed = outcome.why.empty();
    if (!outcome.passed) outcome.why += "; stderr: " + firstLine.substr(0, 300);
    return outcome;
}

int usage()
{
    std::cerr << "usage: run_corpus CLI SOURCE_DIR WORK_DIR [--jobs N] [--timeout S] [--memory-mb M] [--only TEXT]\n"
                 "       run_corpus --write DIR SOURCE_DIR\n";
    return 2;
}

}  // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.size() == 3 && args[0] == "--write") {
        fs::create_directories(args[1]);
        const auto cases = sinergia::corpus::corpusCases(args[2]);
        for (const auto& c : cases)
            if (c.kind == Case::Kind::Regular) writeCase(c, args[1]);
        std::cout << cases.size() << " cases, regular files written to " << args[1] << "\n";
        return 0;
    }
    if (args.size() < 3) return usage();
    Options o;
    o.cli = fs::absolute(args[0]).string();
    o.source = fs::absolute(args[1]).string();
    o.work = fs::absolute(args[2]).string();
    for (size_t i = 3; i + 1 < args.size(); i += 2) {
        if (args[i] == "--jobs") o.jobs = std::max(1, std::stoi(args[i + 1]));
        else if (args[i] == "--timeout") o.timeout = std::stod(args[i + 1]);
        else if (args[i] == "--memory-mb") o.memoryMb = std::stol(args[i + 1]);
        else if (args[i] == "--only") o.only = args[i + 1];
        else return usage();
    }
    std::vector<Case> cases = sinergia::corpus::corpusCases(o.source);
    // names are unique: a failure names one case
    {
        std::vector<std::string> names;
        for (const auto& c : cases) names.push_back(c.name);
        std::sort(names.begin(), names.end());
        if (std::adjacent_find(names.begin(), names.end()) != names.end()) {
            std::cerr << "run_corpus: two cases share a name\n";
            return 1;
        }
    }
    if (!o.only.empty())
        cases.erase(std::remove_if(cases.begin(), cases.end(), [&](const Case& c) { return c.name.find(o.only) == std::string::npos; }),
                    cases.end());
    const std::string corpus = (fs::path(o.work) / "files").string();
    fs::remove_all(o.work);
    fs::create_directories(corpus);
    for (const auto& c : cases) writeCase(c, corpus);

    std::vector<Outcome> outcomes(cases.size());
    std::atomic<size_t> next{0};
    auto worker = [&] {
        for (size_t i; (i = next.fetch_add(1)) < cases.size();) outcomes[i] = runCase(cases[i], o, corpus);
    };
    const auto begin = std::chrono::steady_clock::now();
    std::vector<std::thread> workers;
    for (int w = 0; w < o.jobs; ++w) workers.emplace_back(worker);
    for (auto& t : workers) t.join();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

    int failed = 0;
    double slowest = 0.0;
    std::string slowestName;
    for (size_t i = 0; i < cases.size(); ++i) {
        if (outcomes[i].seconds > slowest) {
            slowest = outcomes[i].seconds;
            slowestName = cases[i].name;
        }
        if (outcomes[i].passed) continue;
        ++failed;
        std::cout << "FAIL " << cases[i].name << ": " << outcomes[i].why << "\n";
    }
    std::cout << "corpus: " << cases.size() - size_t(failed) << " of " << cases.size() << " malformed inputs give exit 2 naming the file ("
              << failed << " failed) in " << seconds << " s; slowest " << slowestName << " " << slowest << " s; memory limit "
              << (o.memoryMb > 0 ? std::to_string(o.memoryMb) + " MiB" : std::string("none")) << "\n";
    return failed == 0 ? 0 : 1;
}
