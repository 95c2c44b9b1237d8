// sinergia-cli grasp record|analyse: grasp demonstrations (the virtual glove, CyberGlove CSV) and
// their phases, families and synergies (seed 000, "Including hand movements").

#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/hands/glove_mapping.h"
#include "core/hands/grasp_synergies.h"
#include "core/hands/virtual_glove.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/synergy_basis.h"

#include <filesystem>
#include <sstream>

namespace sinergia::cli {
namespace {
namespace fs = std::filesystem;

const char* kUsage = "usage: sinergia-cli grasp record|analyse ...   (sinergia-cli grasp record --help, grasp analyse --help)\n";

std::shared_ptr<const scene::Scene> handScene(const CliArgs& cli, size_t positionals)
{
    const std::string path = cli.positionals().size() > positionals ? cli.positionals()[0] : std::string(SINERGIA_HAND_ARM_SCENE);
    return scene::loadScene(path);
}

Eigen::VectorXd home(const scene::Scene& scene)
{
    const auto q = scene.namedConfiguration("home");
    if (!q) throw InputError(scene.sourcePath(), 0, "configurations", "the arm's rest posture is a configuration named 'home'");
    return *q;
}

int record(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"out", "operators", "repetitions", "seed", "types", "robot"}, {}, {}, 0, 1,
                       "sinergia-cli grasp record [SCENE] --out glove.csv [--operators 3] [--repetitions 4] [--seed 1] "
                       "[--types medium_wrap,tripod,...] [--robot right]\n"
                       "  the virtual glove: reach, pre-shape and close on the grasp types' objects; SCENE defaults to scenes/hand_arm\n"});
    const auto scene = handScene(cli, 0);
    hands::VirtualGloveOptions options;
    options.operators = int(cli.integer("operators", 3, 1, limits::kMaxOperators));
    options.repetitions = int(cli.integer("repetitions", 4, 1, 1000));
    options.seed = std::uint32_t(cli.integer("seed", 1, 0, limits::kMaxSeed));
    for (const std::string& name : cli.list("types")) {
        const int t = hands::graspTypeIndex(name);
        if (t < 0) throw InputError("", 0, "--types", "unknown grasp type '" + name + "'");
        options.types.push_back(t);
    }
    const std::string robot = cli.option("robot").value_or("right");
    const auto recording = hands::recordGraspDemonstrations(*scene, robot, home(*scene), options);
    const std::string out = cli.required("out");
    hands::writeGloveCsv(out, recording);
    printJson({{"out", out}, {"samples", recording.samples.size()}, {"rate_hz", recording.rate}});
    return kExitSuccess;
}

int analyse(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"out", "families", "robot"}, {}, {"positions-only"}, 1, 2,
                       "sinergia-cli grasp analyse [SCENE] glove.csv --out DIR [--families families.csv] [--robot right] [--positions-only]\n"
                       "  maps the glove onto the arm-hand, splits each grasp type into pre-grasp and grasp, and writes the\n"
                       "  pooled pre-grasp basis, one grasp basis per family, the variance table and the clustering check\n"
                       "  (--positions-only: the split on positions alone, not [t, q, dq/dt])\n"});
    const auto scene = handScene(cli, 1);
    const std::string glovePath = cli.positionals().back();
    const std::string out = cli.required("out");
    const hands::GraspFamilies families =
        cli.option("families") ? hands::readGraspFamilies(*cli.option("families")) : hands::defaultGraspFamilies();
    const auto recording = hands::readGloveCsv(glovePath);
    const std::string robot = cli.option("robot").value_or("right");
    const auto mapping = hands::mapGloveRecording(*scene, robot, recording, home(*scene));
    hands::PhaseSplitOptions phases;
    phases.withVelocities = !cli.flag("positions-only");
    const auto synergies = [&] {
        try {
            return hands::computeGraspSynergies(mapping, families, phases);
        } catch (const InputError& e) {
            throw inFile(e, glovePath);  // what the recording holds is too little
        }
    }();
    createOutputFolder(out);
    synergy::writeJointCsv((fs::path(out) / "mapped.joints.csv").string(), mapping.joints);
    synergy::writeBasisJson((fs::path(out) / "pre_grasp.basis.json").string(), synergies.preGrasp);
    for (const auto& f : synergies.families) synergy::writeBasisJson((fs::path(out) / (f.name + ".basis.json")).string(), f);
    nlohmann::json variance = nlohmann::json::array();
    for (Eigen::Index k = 0; k < synergies.accumulatedVariance.rows(); ++k) {
        nlohmann::json row = nlohmann::json::array();
        for (Eigen::Index c = 0; c < synergies.accumulatedVariance.cols(); ++c) row.push_back(synergies.accumulatedVariance(k, c));
        variance.push_back(row);
    }
    nlohmann::json splits = nlohmann::json::array();
    for (const auto& s : synergies.splits)
        splits.push_back({{"grasp_type", hands::graspTypes()[size_t(s.graspType)].name}, {"tau", s.tau}, {"log_likeness", s.logLikeness}});
    std::vector<std::string> columns = {"pre_grasp"};
    for (const auto& f : families.names) columns.push_back(f);
    const nlohmann::json summary = {{"samples", mapping.samples},
                                    {"mapped", mapping.mapped},
                                    {"unreachable", mapping.unreachable},
                                    {"splits", mapping.splits},
                                    {"largest_step_rad", mapping.largestStep},
                                    {"columns", columns},
                                    {"accumulated_variance", variance},
                                    {"q", synergies.q},
                                    {"phase_split", splits},
                                    {"clustering", {{"agreement", synergies.clustering.agreement}, {"rand_index", synergies.clustering.randIndex},
                                                    {"cluster", synergies.clustering.cluster}}}};
    writeFileAtomically((fs::path(out) / "synergies.json").string(), summary.dump(2) + "\n");
    printJson({{"out", out}, {"mapped", mapping.mapped}, {"splits", mapping.splits}, {"q", synergies.q}});
    return kExitSuccess;
}

}  // namespace

int runGrasp(const std::vector<std::string>& args, const Services&)
{
    if (args.empty() || args[0] == "--help" || args[0] == "-h") throw HelpRequested(kUsage);
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "record") return record(rest);
    if (args[0] == "analyse") return analyse(rest);
    throw InputError("", 0, "grasp", "unknown subcommand '" + args[0] + "' (record, analyse)");
}

}  // namespace sinergia::cli
