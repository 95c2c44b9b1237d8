// sinergia-cli kautham: a Kautham problem as Sinergia's files.

#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/common/error.h"
#include "core/interop/kautham_import.h"
#include "core/scene/kautham_problem.h"
#include "core/scene/scene_loader.h"

#include <iostream>

namespace sinergia::cli {
namespace {

const char* kImportUsage = "sinergia-cli kautham import PROBLEM.xml --out DIR [--models DIR]...";

int runImport(const std::vector<std::string>& args, const Services& services)
{
    CliArgs cli(args, {{"out"}, {}, {}, 1, 1, kImportUsage});
    const std::string out = cli.required("out");
    // --models DIR (any command) is taken by main()
    const scene::KauthamProblem problem = scene::readKauthamProblem(cli.positionals()[0], scene::kauthamModelFolders());
    const auto written = interop::writeKauthamImport(out, problem, services.planners);
    for (const auto& w : written.warnings) std::cerr << "warning: " << w << "\n";
    for (const auto& file : written.files) std::cout << "wrote " << file << "\n";
    return kExitSuccess;
}

}  // namespace

int runKautham(const std::vector<std::string>& args, const Services& services)
{
    const std::string usage = std::string("usage: ") + kImportUsage + "\n";
    if (args.empty()) throw InputError("", 0, "", "expected a subcommand; " + usage);
    if (args[0] == "--help" || args[0] == "-h") throw HelpRequested(usage);
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "import") return runImport(rest, services);
    throw InputError("", 0, args[0], "unknown subcommand; " + usage);
}

}  // namespace sinergia::cli
