#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/common/error.h"
#include "core/planning/path_io.h"

#include <iostream>

namespace sinergia::cli {

int runExport(const std::vector<std::string>& args, const Services&)
{
    CliArgs cli(args, {{"format", "out"}, {}, {"allow-approximate"}, 1, 1,
                       "sinergia-cli export path.json --format csv|json --out FILE [--allow-approximate]"});
    const std::string input = cli.positionals()[0];
    const std::string format = cli.required("format");
    const std::string out = cli.required("out");
    if (format != "csv" && format != "json")
        throw InputError("", 0, "--format", "unknown format '" + format + "' (csv, json)");
    const planning::PathFile file = planning::readPathJson(input);
    if (file.path.waypoints.empty()) throw InputError(input, 0, "waypoints", "the path has no waypoints");
    const std::string status = file.metadata.value("status", std::string("unknown"));
    if (status == "approximate" && !cli.flag("allow-approximate"))
        throw InputError(input, 0, "metadata.status",
                         "the path is approximate (it does not reach the goal); pass --allow-approximate to export it anyway");
    if (format == "csv") planning::writePathCsv(out, file.path);
    else planning::writePathJson(out, file);
    printJson({{"out", out}, {"format", format}, {"waypoints", file.path.waypoints.size()},
               {"joints", file.path.jointNames.size()}, {"status", status}});
    return kExitSuccess;
}

}  // namespace sinergia::cli
