#include "tests/cli/cli_runner.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace sinergia::test {

CliRun runCli(const std::string& args)
{
    const std::string errFile = scratchDir("stderr") + "/err.txt";
    const std::string command = "cd '" SINERGIA_SOURCE_DIR "' && '" SINERGIA_CLI "' " + args + " 2>'" + errFile + "'";
    CliRun run;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return run;
    char buffer[4096];
    size_t n = 0;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) run.out.append(buffer, n);
    const int status = pclose(pipe);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream err(errFile);
    std::stringstream text;
    text << err.rdbuf();
    run.err = text.str();
    return run;
}

std::string sharedDataDir()
{
    const std::string dir = SINERGIA_SOURCE_DIR "/../shared/data";
    return std::filesystem::is_directory(dir) ? dir : std::string();
}

}  // namespace sinergia::test
