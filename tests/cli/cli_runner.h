#pragma once

#include "tests/support/temp_dir.h"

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


/// shared/data beside the repository, or "" when absent.
std::string sharedDataDir();

}  // namespace sinergia::test
