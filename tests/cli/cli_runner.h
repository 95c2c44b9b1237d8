#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace sinergia::test {

/// Output of one run of the real sinergia-cli binary.
struct CliRun {
    int exitCode = -1;
    std::string out;
    std::string err;
    nlohmann::json json() const { return nlohmann::json::parse(out); }
};

/// Runs sinergia-cli with `args` (a shell-quoted argument string) from the repository root.
CliRun runCli(const std::string& args);

/// A fresh empty folder for one test's files.
std::string scratchDir(const std::string& name);

/// shared/data beside the repository, or "" when absent.
std::string sharedDataDir();

}  // namespace sinergia::test
