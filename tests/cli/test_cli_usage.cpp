// Every command's usage is its own spec's text (one source), and it names every option the
// command accepts.

#include "tests/cli/cli_runner.h"

#include <gtest/gtest.h>

namespace sinergia::test {
namespace {

const char* const kCommands[] = {
    "info",          "check",         "plan",          "validate",         "export",        "export-basis",
    "simulate",      "planners",      "fk",            "ik",               "demo record",   "demo import-bvh",
    "demo map",      "synergies compute", "synergies show", "synergies velocity", "humanlike", "likeness",
    "taskmap",       "fit-time",      "plan-new-task", "bench",            "bench merge",   "reproduce",
    "arm ik",        "arm train",     "arm import-mot",   "grasp record",  "grasp analyse",
    "reproduce --study hand-arm", "reproduce --study all", "base walk",     "base map",      "base partition",
    "kautham import",
};

TEST(CliUsage, EveryCommandDocumentsEveryOption)
{
    for (const char* command : kCommands) {
        const CliRun help = runCli(std::string(command) + " --help");
        EXPECT_EQ(help.exitCode, 0) << command << ": " << help.err;
        EXPECT_EQ(help.out.rfind("usage: sinergia-cli " + std::string(command).substr(0, std::string(command).find(' ')), 0), 0u)
            << command << ": " << help.out;
        EXPECT_EQ(help.out.find("undocumented options"), std::string::npos) << command << ": " << help.out;
    }
}

TEST(CliUsage, CommandGroupsGiveTheirUsage)
{
    for (const char* group : {"demo", "synergies", "arm"}) {
        const CliRun help = runCli(std::string(group) + " --help");
        EXPECT_EQ(help.exitCode, 0) << group << ": " << help.err;
        EXPECT_EQ(help.out.rfind("usage: sinergia-cli " + std::string(group), 0), 0u) << group << ": " << help.out;
    }
}

TEST(CliUsage, TheOverviewNamesEveryCommand)
{
    const CliRun overview = runCli("help");
    ASSERT_EQ(overview.exitCode, 0);
    for (const char* command : kCommands) {
        const std::string name = std::string(command).substr(0, std::string(command).find(' '));
        EXPECT_NE(overview.out.find("  " + name + " "), std::string::npos) << name;
    }
}

// `reproduce --help` names every study before the default study's options; --study is given once.
TEST(CliUsage, ReproduceNamesItsStudies)
{
    const CliRun help = runCli("reproduce --help");
    EXPECT_EQ(help.exitCode, 0) << help.err;
    for (const char* study : {"dual-arm", "human-like-ik", "hand-arm", "mobile-base", "all", "--runs"})
        EXPECT_NE(help.out.find(study), std::string::npos) << study << ": " << help.out;
    const CliRun twice = runCli("reproduce --study mobile-base --study hand-arm --out " + scratchDir("usage-twice"));
    EXPECT_EQ(twice.exitCode, 2);
    EXPECT_NE(twice.err.find("'--study': given twice"), std::string::npos) << twice.err;
    // an arm scene is not a planning scene: the message says where it is read
    const CliRun arm = runCli("info scenes/pepper_arm/scene.yaml");
    EXPECT_EQ(arm.exitCode, 2);
    EXPECT_NE(arm.err.find("arm scene"), std::string::npos) << arm.err;
    EXPECT_NE(arm.err.find("scene.yaml:15: 'arm'"), std::string::npos) << arm.err;
    // an option that means nothing without another is refused, not ignored
    const CliRun pmds = runCli("plan scenes/single_arm/scene.yaml --start start --goal goal --pmds 3");
    EXPECT_EQ(pmds.exitCode, 2);
    EXPECT_NE(pmds.err.find("'--pmds'"), std::string::npos) << pmds.err;
    // comma lists: no empty item (a trailing comma), no item twice, never silently shortened
    const std::string glove = scratchDir("usage-lists") + "/g.csv";
    for (const auto& [args, option] : {std::pair{std::string("arm ik scenes/pepper_arm/scene.yaml --method LNA --targets x.csv --out y.csv --start 1.55,-0.1,0,0.1,0,"), "'--start'"},
                                       std::pair{"grasp record --out " + glove + " --types tripod,tripod", "'--types'"},
                                       std::pair{"grasp record --out " + glove + " --types tripod,", "'--types'"},
                                       std::pair{"grasp record --out " + glove + " --types ''", "'--types'"}}) {
        const CliRun run = runCli(args);
        EXPECT_EQ(run.exitCode, 2) << args;
        EXPECT_NE(run.err.find(option), std::string::npos) << args << ": " << run.err;
    }
}

}  // namespace
}  // namespace sinergia::test
