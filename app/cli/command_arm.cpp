// sinergia-cli arm: human-like IK for the 5-DOF arm of seed 002, and OpenSim motion import.

#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/common/error.h"
#include "core/motion/arm_csv.h"
#include "core/motion/arm_scene_loader.h"
#include "core/motion/ihmp.h"
#include "core/motion/least_norm_ik.h"
#include "core/motion/opensim_motion.h"
#include "core/motion/virtual_human.h"

#include <chrono>
#include <iostream>
#include <sstream>

namespace sinergia::cli {
namespace {

motion::ArmVector parseArmVector(const std::string& text, const std::string& option)
{
    std::stringstream in(text);
    std::string cell;
    std::vector<double> values;
    while (std::getline(in, cell, ',')) {
        char* end = nullptr;
        const double v = std::strtod(cell.c_str(), &end);
        if (cell.empty() || *end != '\0') throw InputError("", 0, option, "'" + cell + "' is not a number");
        values.push_back(v);
    }
    if (values.size() != size_t(motion::kArmDof))
        throw InputError("", 0, option, "expected " + std::to_string(motion::kArmDof) + " comma-separated joint values [rad]");
    motion::ArmVector q;
    for (int i = 0; i < motion::kArmDof; ++i) q[i] = values[size_t(i)];
    return q;
}

// IHMP and CMMP learn from demonstrations: the scene's virtual subjects, all their trials
motion::IhmpModel trainOnVirtualHuman(const motion::ArmScene& scene, const CliArgs& cli)
{
    motion::VirtualHumanOptions human;
    human.subjects = int(cli.integer("subjects", 5, 1, 100));
    human.trials = int(cli.integer("trials", 5, 1, 100));
    human.seed = std::uint32_t(cli.integer("seed", 1, 0, 4294967295LL));
    motion::IhmpTrainOptions training;
    training.network.seed = human.seed;
    training.network.maxEpochs = int(cli.integer("epochs", training.network.maxEpochs, 0, 1000000));
    std::vector<motion::Demonstration> demonstrations;
    for (const auto& t : motion::recordCircleStudy(scene, motion::makeVirtualSubjects(human), human))
        demonstrations.push_back({t.joints, t.targets});
    const motion::IhmpModel model = motion::trainIhmp(scene.model, demonstrations, training);
    std::cerr << "arm ik: trained on " << demonstrations.size() << " virtual trials (" << human.subjects << " subjects, seed "
              << human.seed << "): " << model.training.epochs << " epochs, " << model.training.seconds << " s\n";
    return model;
}

int runArmIk(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"method", "targets", "out", "start", "tolerance", "seed", "subjects", "trials", "epochs"}, {}, {}, 1, 1,
                       "sinergia-cli arm ik SCENE --method IHMP|CMMP|TPE|LNA --targets poses.csv --out joints.csv "
                       "[--start q1,...,q5] [--tolerance 0.005] [--seed 1] [--subjects 5] [--trials 5] [--epochs 5000]"});
    const motion::ArmScene scene = motion::loadArmScene(cli.positionals()[0]);
    const std::string method = cli.required("method");
    if (method != "IHMP" && method != "CMMP" && method != "TPE" && method != "LNA")
        throw InputError("", 0, "--method", "'" + method + "' is not one of IHMP, CMMP, TPE, LNA");
    const std::vector<motion::ArmTarget> targets = motion::readArmTargets(cli.required("targets"));
    const std::string out = cli.required("out");
    const double tolerance = cli.number("tolerance", 5e-3, 1e-9, 1.0);
    motion::ArmVector start = scene.hanging;
    if (auto s = cli.option("start")) start = parseArmVector(*s, "--start");
    if (!scene.model.withinLimits(start)) throw InputError("", 0, "--start", "outside the arm's joint limits");

    motion::PotentialEnergyOptions energy;
    energy.rest = scene.hanging;
    energy.tolerance = tolerance;
    motion::ArmIkResult result;
    const auto begin = std::chrono::steady_clock::now();
    double solveSeconds = 0.0;
    if (method == "IHMP" || method == "CMMP") {
        const motion::IhmpModel model = trainOnVirtualHuman(scene, cli);
        const auto solveBegin = std::chrono::steady_clock::now();
        result = method == "IHMP" ? motion::solveIhmp(scene.model, model, targets, start, tolerance)
                                  : motion::solveCmmp(scene.model, model.pooledDecision, targets, start, energy);
        solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - solveBegin).count();
    } else {
        motion::LeastNormOptions leastNorm;
        leastNorm.tolerance = tolerance;
        result = method == "TPE" ? motion::solvePotentialEnergy(scene.model, targets, start, energy)
                                 : motion::solveLeastNorm(scene.model, targets, start, leastNorm);
        solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    }
    motion::writeArmIkResult(out, scene.model.jointNames(), targets, result);
    double meanError = 0.0;
    nlohmann::json unreached = nlohmann::json::array();
    for (size_t k = 0; k < result.frames.size(); ++k) {
        meanError += result.frames[k].positionError;
        if (!result.frames[k].reached && unreached.size() < 10) unreached.push_back(k);
    }
    meanError /= double(std::max<size_t>(result.frames.size(), 1));
    const int reached = result.reachedCount();
    printJson({{"method", method},
               {"targets", targets.size()},
               {"reached", reached},
               {"tolerance_m", tolerance},
               {"mean_position_error_m", meanError},
               {"max_position_error_m", result.maxPositionError()},
               {"first_unreached", unreached},
               {"ms_per_target", 1e3 * solveSeconds / double(std::max<size_t>(targets.size(), 1))},
               {"out", out}});
    return reached == int(targets.size()) ? kExitSuccess : kExitFailed;
}

int runArmImportMot(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"out", "scene"}, {}, {}, 1, 1,
                       "sinergia-cli arm import-mot FILE.mot|FILE.sto --out joints.csv [--scene SCENE]"});
    const motion::ArmModel arm =
        cli.option("scene") ? motion::loadArmScene(*cli.option("scene")).model : motion::pepperRightArm();
    const motion::MotionFile file = motion::readMotionFile(cli.positionals()[0]);
    const motion::ArmRecording recording = motion::mapMotionToArm(file, arm);
    const std::string out = cli.required("out");
    motion::writeArmJoints(out, arm.jointNames(), recording.times, recording.joints);
    for (const auto& w : recording.warnings) std::cerr << "arm import-mot: warning: " << file.path << ": " << w << "\n";
    nlohmann::json columns = nlohmann::json::object();
    for (const auto& [role, column] : recording.columns) columns[role] = column;
    printJson({{"rows", recording.joints.size()},
               {"in_degrees", file.inDegrees},
               {"delimiter", file.delimiter == '\t' ? "tab" : file.delimiter == ',' ? "comma" : "whitespace"},
               {"columns", columns},
               {"clamped_values", recording.clampedValues},
               {"warnings", recording.warnings},
               {"out", out}});
    return kExitSuccess;
}

}  // namespace

int runArm(const std::vector<std::string>& args, const Services&)
{
    const std::string usage = "usage: sinergia-cli arm ik SCENE --method IHMP|CMMP|TPE|LNA --targets poses.csv --out joints.csv\n"
                              "       sinergia-cli arm import-mot FILE.mot --out joints.csv";
    if (args.empty()) throw InputError("", 0, "arm", "missing subcommand\n" + usage);
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "ik") return runArmIk(rest);
    if (args[0] == "import-mot") return runArmImportMot(rest);
    throw InputError("", 0, "arm", "unknown subcommand '" + args[0] + "'\n" + usage);
}

}  // namespace sinergia::cli
