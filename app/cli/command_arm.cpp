// sinergia-cli arm: human-like IK for the 5-DOF arm of seed 002, and OpenSim motion import.

#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/version.h"
#include "core/experiments/human_like_ik_study.h"
#include "core/motion/arm_csv.h"
#include "core/motion/arm_scene_loader.h"
#include "core/motion/ihmp.h"
#include "core/motion/ihmp_model_file.h"
#include "core/motion/least_norm_ik.h"
#include "core/motion/opensim_motion.h"
#include "core/motion/virtual_human.h"

#include <chrono>
#include <optional>
#include <set>
#include <iostream>
#include <sstream>

namespace sinergia::cli {
namespace {

/// --start's five joint values [rad].
motion::ArmVector parseArmVector(const CliArgs& cli, const std::string& name)
{
    const std::vector<double> values = cli.numbers(name);
    if (values.size() != size_t(motion::kArmDof))
        throw InputError("", 0, "--" + name, "expected " + std::to_string(motion::kArmDof) + " comma-separated joint values [rad]");
    motion::ArmVector q;
    for (int i = 0; i < motion::kArmDof; ++i) q[i] = values[size_t(i)];
    return q;
}

// the training options shared by arm ik (without --model) and arm train
const std::set<std::string> kTrainingOptions = {"seed", "subjects", "trials", "epochs"};

// IHMP and CMMP learn from demonstrations: the scene's virtual subjects, every trial (or all but
// the held-out one, 1-based; 0: none), as the study's folds train
motion::IhmpModel trainOnVirtualHuman(const motion::ArmScene& scene, const CliArgs& cli, const std::string& command,
                                      int heldOut, nlohmann::json* provenance)
{
    experiments::HumanLikeIkStudyOptions options;
    motion::VirtualHumanOptions& human = options.human;
    human.subjects = int(cli.integer("subjects", 5, 1, 100));
    human.trials = int(cli.integer("trials", 5, 1, 100));
    human.seed = std::uint32_t(cli.integer("seed", 1, 0, limits::kMaxSeed));
    options.training.network.seed = human.seed;
    options.training.network.maxEpochs = int(cli.integer("epochs", options.training.network.maxEpochs, 1, 1000000));  // 0 would be an untrained model
    if (heldOut > human.trials)
        throw InputError("", 0, "--hold-out", "trial " + std::to_string(heldOut) + " of " + std::to_string(human.trials));
    if (heldOut > 0 && human.trials < 2) throw InputError("", 0, "--hold-out", "needs at least 2 trials to train on the others");
    const auto trials = motion::recordCircleStudy(scene, motion::makeVirtualSubjects(human), human);
    const auto demonstrations = experiments::foldDemonstrations(trials, heldOut - 1);
    const motion::IhmpModel model = experiments::trainStudyFold(scene, trials, heldOut - 1, options);
    std::cerr << command << ": trained on " << demonstrations.size() << " virtual trials (" << human.subjects << " subjects, seed "
              << human.seed << "): " << model.training.epochs << " epochs, " << model.training.seconds << " s\n";
    if (provenance)
        *provenance = {{"made_by", "sinergia-cli arm train"}, {"version", kVersion}, {"scene", scene.path},
                       {"source", "virtual human"}, {"subjects", human.subjects}, {"trials", human.trials}, {"seed", human.seed},
                       {"max_epochs", options.training.network.maxEpochs},
                       {"held_out_trial", heldOut > 0 ? nlohmann::json(heldOut) : nlohmann::json()},
                       {"demonstrations", demonstrations.size()}};
    return model;
}

int runArmIk(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"method", "targets", "out", "start", "tolerance", "seed", "subjects", "trials", "epochs", "model"}, {}, {}, 1, 1,
                       "sinergia-cli arm ik SCENE --method IHMP|CMMP|TPE|LNA --targets poses.csv --out joints.csv "
                       "[--start q1,...,q5] [--tolerance 0.005] [--model model.json | --seed 1 --subjects 5 --trials 5 --epochs 5000]"});
    const motion::ArmScene scene = motion::loadArmScene(cli.positionals()[0]);
    const std::string method = cli.required("method");
    if (method != "IHMP" && method != "CMMP" && method != "TPE" && method != "LNA")
        throw InputError("", 0, "--method", "'" + method + "' is not one of IHMP, CMMP, TPE, LNA");
    const std::string out = cli.required("out");
    const double tolerance = cli.number("tolerance", 5e-3, 1e-9, 1.0);
    motion::ArmVector start = scene.hanging;
    if (cli.option("start")) start = parseArmVector(cli, "start");
    if (!scene.model.withinLimits(start)) throw InputError("", 0, "--start", "outside the arm's joint limits");
    const std::vector<motion::ArmTarget> targets = motion::readArmTargets(cli.required("targets"));

    // a trained model from `arm train`, checked before anything is solved
    std::optional<motion::IhmpModelFile> modelFile;
    if (auto path = cli.option("model")) {
        for (const auto& o : kTrainingOptions)
            if (cli.option(o)) throw InputError("", 0, "--" + o, "the model file is trained already (drop --model to train here)");
        modelFile = motion::readIhmpModel(*path, scene.model);
    }

    motion::PotentialEnergyOptions energy;
    energy.rest = scene.hanging;
    energy.tolerance = tolerance;
    motion::ArmIkResult result;
    const auto begin = std::chrono::steady_clock::now();
    double solveSeconds = 0.0;
    if (method == "IHMP" || method == "CMMP") {
        const motion::IhmpModel model = modelFile ? modelFile->model : trainOnVirtualHuman(scene, cli, "arm ik", 0, nullptr);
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
               {"model", cli.option("model") ? nlohmann::json(*cli.option("model")) : nlohmann::json()},
               {"out", out}});
    return reached == int(targets.size()) ? kExitSuccess : kExitFailed;
}

int runArmTrain(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"out", "seed", "subjects", "trials", "epochs", "hold-out"}, {}, {}, 1, 1,
                       "sinergia-cli arm train SCENE --out model.json [--seed 1] [--subjects 5] [--trials 5] [--epochs 5000] "
                       "[--hold-out TRIAL]"});
    const motion::ArmScene scene = motion::loadArmScene(cli.positionals()[0]);
    const std::string out = cli.required("out");
    const int heldOut = cli.option("hold-out") ? int(cli.integer("hold-out", 0, 1, 100)) : 0;  // 0: none
    nlohmann::json provenance;
    const motion::IhmpModel model = trainOnVirtualHuman(scene, cli, "arm train", heldOut, &provenance);
    motion::writeIhmpModel(out, scene.model, model, provenance);
    const auto& t = model.training;
    printJson({{"out", out},
               {"demonstrations", provenance["demonstrations"]},
               {"held_out_trial", provenance["held_out_trial"]},
               {"labelled_frames", model.labelledFrames},
               {"epochs", t.epochs},
               {"best_epoch", t.bestEpoch},
               {"first_loss", t.trainLoss.empty() ? 0.0 : t.trainLoss.front()},
               {"last_loss", t.trainLoss.empty() ? 0.0 : t.trainLoss.back()},
               {"test_loss", t.testLoss},
               {"test_hand_error_m", t.testPoseError},
               {"training_seconds", t.seconds},
               {"training_cpu_seconds", t.cpuSeconds}});
    return kExitSuccess;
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
    const std::string usage = "usage: sinergia-cli arm ik SCENE --method IHMP|CMMP|TPE|LNA --targets poses.csv --out joints.csv [--model model.json]\n"
                              "       sinergia-cli arm train SCENE --out model.json\n"
                              "       sinergia-cli arm import-mot FILE.mot --out joints.csv";
    if (asksForHelp(args)) throw HelpRequested(usage + "\n(each with --help)");
    if (args.empty()) throw InputError("", 0, "arm", "missing subcommand\n" + usage);
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "ik") return runArmIk(rest);
    if (args[0] == "train") return runArmTrain(rest);
    if (args[0] == "import-mot") return runArmImportMot(rest);
    throw InputError("", 0, "arm", "unknown subcommand '" + args[0] + "'\n" + usage);
}

}  // namespace sinergia::cli
