// End-to-end: the 5-DOF arm of seed 002 (arm ik, arm import-mot) and reproduce --study human-like-ik.

#include "tests/cli/cli_runner.h"

#include "core/motion/arm_csv.h"
#include "core/motion/arm_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace sinergia::test {
namespace {

const std::string kArm = "scenes/pepper_arm/scene.yaml";

std::string readText(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// hand targets along a reachable path (FK of the arm's postures) written as a CSV
std::string writeTargets(const std::string& name, bool farAway = false)
{
    const motion::ArmModel arm = motion::pepperRightArm();
    motion::ArmVector a, b;
    a << 0.9, -0.3, 1.2, 1.2, 0.0;
    b << 0.5, -0.5, 1.0, 1.0, 0.3;
    std::vector<motion::ArmTarget> targets;
    for (int k = 0; k <= 50; ++k) targets.push_back({0.01 * k, arm.toolPose(a + (b - a) * (k / 50.0)), true});
    if (farAway) targets.back().pose.translation() << 1.5, 0.0, 0.0;
    const std::string path = scratchFile(name);
    motion::writeArmTargets(path, targets);
    return path;
}

// arm ik with each baseline reaches a reachable path and writes one row per target.
TEST(CliArm, IkBaselinesReachAReachablePath)
{
    const std::string targets = writeTargets("arm_targets.csv");
    for (const std::string method : {"TPE", "LNA"}) {
        const std::string out = scratchFile("arm_" + method + ".csv");
        CliRun run = runCli("arm ik " + kArm + " --method " + method + " --targets " + targets + " --out " + out);
        ASSERT_EQ(run.exitCode, 0) << method << ": " << run.err << run.out;
        const auto json = run.json();
        EXPECT_EQ(json["method"], method);
        EXPECT_EQ(json["targets"], 51);
        EXPECT_EQ(json["reached"], 51);
        EXPECT_GT(json["ms_per_target"].get<double>(), 0.0);  // reported; a timed bound belongs in bench/
        const std::string csv = readText(out);
        EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 52);
        EXPECT_EQ(csv.substr(0, csv.find('\n')),
                  "time,RShoulderPitch,RShoulderRoll,RElbowYaw,RElbowRoll,RWristYaw,reached,position_error_m,"
                  "orientation_error_rad,level,primitive");
    }
}

// A target out of reach: the joints are written, the answer says which targets were missed, exit 1.
TEST(CliArm, IkSaysWhichTargetsItMissed)
{
    const std::string targets = writeTargets("arm_far.csv", true);
    CliRun run = runCli("arm ik " + kArm + " --method TPE --targets " + targets + " --out " + scratchFile("arm_far_out.csv"));
    EXPECT_EQ(run.exitCode, 1) << run.err;
    const auto json = run.json();
    EXPECT_EQ(json["reached"], 50);
    EXPECT_EQ(json["first_unreached"], nlohmann::json::array({50}));
    EXPECT_GT(json["max_position_error_m"].get<double>(), 1.0);
}

// IHMP and CMMP learn from the scene's virtual subjects first (a short training here); IHMP
// writes each frame's level and primitive.
TEST(CliArm, IkLearningMethodsTrainOnTheVirtualHuman)
{
    const std::string targets = writeTargets("arm_targets_ihmp.csv");
    const std::string out = scratchFile("arm_ihmp.csv");
    CliRun run = runCli("arm ik " + kArm + " --method IHMP --targets " + targets + " --out " + out +
                        " --subjects 1 --trials 2 --epochs 200 --tolerance 0.05");
    ASSERT_LE(run.exitCode, 1) << run.err;
    EXPECT_NE(run.err.find("trained on 2 virtual trials"), std::string::npos) << run.err;
    std::istringstream csv(readText(out));
    std::string line;
    std::getline(csv, line);
    std::getline(csv, line);
    EXPECT_NE(line.find(",SREP"), std::string::npos) << line;  // a primitive named per frame
    CliRun cmmp = runCli("arm ik " + kArm + " --method CMMP --targets " + targets + " --out " + scratchFile("arm_cmmp.csv") +
                         " --subjects 1 --trials 2 --epochs 1");
    EXPECT_LE(cmmp.exitCode, 1) << cmmp.err;
    EXPECT_EQ(cmmp.json()["method"], "CMMP");
}

// arm train writes the models; arm ik --model solves with them exactly as arm ik after the same
// training, without training; --hold-out leaves a trial out.
TEST(CliArm, TrainWritesAModelThatIkUses)
{
    const std::string targets = writeTargets("arm_targets_model.csv");
    const std::string model = scratchFile("arm_model.json");
    CliRun train = runCli("arm train " + kArm + " --out " + model + " --subjects 1 --trials 2 --epochs 150 --seed 4");
    ASSERT_EQ(train.exitCode, 0) << train.err;
    const auto json = train.json();
    EXPECT_EQ(json["demonstrations"], 2);
    EXPECT_TRUE(json["held_out_trial"].is_null());
    EXPECT_EQ(json["epochs"], 150);
    EXPECT_LT(json["last_loss"].get<double>(), json["first_loss"].get<double>());
    const auto file = nlohmann::json::parse(readText(model));
    EXPECT_EQ(file["format"], "sinergia-ihmp-model");
    EXPECT_EQ(file["provenance"]["seed"], 4);
    EXPECT_EQ(file["provenance"]["subjects"], 1);
    for (const std::string method : {"IHMP", "CMMP"}) {
        const std::string retrained = scratchFile("arm_retrained_" + method + ".csv");
        const std::string loaded = scratchFile("arm_loaded_" + method + ".csv");
        CliRun a = runCli("arm ik " + kArm + " --method " + method + " --targets " + targets + " --out " + retrained +
                          " --subjects 1 --trials 2 --epochs 150 --seed 4 --tolerance 0.05");
        CliRun b = runCli("arm ik " + kArm + " --method " + method + " --targets " + targets + " --out " + loaded +
                          " --model " + model + " --tolerance 0.05");
        ASSERT_LE(a.exitCode, 1) << a.err;
        ASSERT_LE(b.exitCode, 1) << b.err;
        EXPECT_EQ(b.err.find("trained on"), std::string::npos) << b.err;  // no training with a model
        EXPECT_EQ(b.json()["model"], model);
        EXPECT_EQ(readText(retrained), readText(loaded)) << method;
    }
    CliRun held = runCli("arm train " + kArm + " --out " + scratchFile("arm_model_held.json") +
                         " --subjects 1 --trials 3 --epochs 5 --hold-out 2");
    ASSERT_EQ(held.exitCode, 0) << held.err;
    EXPECT_EQ(held.json()["demonstrations"], 2);
    EXPECT_EQ(held.json()["held_out_trial"], 2);
}

// Bad model files and options: exit 2, the message names the file and the field.
TEST(CliArm, BadModelFilesAreExit2)
{
    const std::string targets = writeTargets("arm_targets_badmodel.csv");
    const std::string bad = scratchFile("arm_bad_model.json");
    std::ofstream(bad) << "{\"format\": \"sinergia-ihmp-model\", \"version\": 1}";
    CliRun run = runCli("arm ik " + kArm + " --method IHMP --targets " + targets + " --out " + scratchFile("x.csv") + " --model " + bad);
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find(bad + ": 'arm': missing field"), std::string::npos) << run.err;
    const std::string notJson = scratchFile("arm_not_json.json");
    std::ofstream(notJson) << "model";
    EXPECT_EQ(runCli("arm ik " + kArm + " --method IHMP --targets " + targets + " --out " + scratchFile("x.csv") + " --model " + notJson)
                  .exitCode,
              2);
    CliRun both = runCli("arm ik " + kArm + " --method IHMP --targets " + targets + " --out " + scratchFile("x.csv") + " --model " +
                         bad + " --epochs 5");
    EXPECT_EQ(both.exitCode, 2);
    EXPECT_NE(both.err.find("--epochs"), std::string::npos) << both.err;
    EXPECT_EQ(runCli("arm train " + kArm + " --out " + scratchFile("y.json") + " --trials 2 --hold-out 3").exitCode, 2);
}

// Bad input: an unknown method, a bad start, a malformed targets file (its line and column).
TEST(CliArm, IkBadInputIsExit2)
{
    const std::string targets = writeTargets("arm_targets_bad.csv");
    EXPECT_EQ(runCli("arm ik " + kArm + " --method XYZ --targets " + targets + " --out " + scratchFile("x.csv")).exitCode, 2);
    CliRun start = runCli("arm ik " + kArm + " --method TPE --targets " + targets + " --out " + scratchFile("x.csv") + " --start 0,0,0,0,0");
    EXPECT_EQ(start.exitCode, 2);
    EXPECT_NE(start.err.find("--start"), std::string::npos);
    const std::string bad = scratchFile("arm_bad.csv");
    std::ofstream(bad) << "x,y,z\n0.2,0,0\n0.2,oops,0\n";
    CliRun run = runCli("arm ik " + kArm + " --method TPE --targets " + bad + " --out " + scratchFile("x.csv"));
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find(bad + ":3: 'y'"), std::string::npos) << run.err;
    EXPECT_EQ(runCli("arm fly").exitCode, 2);
}

// import-mot maps an OpenSim motion (tabs, degrees) onto the arm; a lying nRows is a warning.
TEST(CliArm, ImportMotWritesTheArmJoints)
{
    const std::string mot = scratchFile("arm.mot");
    std::ofstream(mot) << "arm motion\nversion=1\nnRows=9\nnColumns=6\ninDegrees=yes\nendheader\n"
                          "time\telv_angle\tshoulder_elv\tshoulder_rot\telbow_flexion\tpro_sup\n"
                          "0\t0\t0\t0\t10\t0\n0.01\t10\t5\t2\t12\t1\n0.02\t20\t10\t4\t14\t2\n";
    const std::string out = scratchFile("arm_mot.csv");
    CliRun run = runCli("arm import-mot " + mot + " --out " + out);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto json = run.json();
    EXPECT_EQ(json["rows"], 3);
    EXPECT_EQ(json["in_degrees"], true);
    EXPECT_EQ(json["delimiter"], "tab");
    EXPECT_EQ(json["columns"]["elevation"], "shoulder_elv");
    EXPECT_NE(run.err.find("nRows=9"), std::string::npos) << run.err;
    const std::string csv = readText(out);
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "time,RShoulderPitch,RShoulderRoll,RElbowYaw,RElbowRoll,RWristYaw");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
}

// A motion without an elbow coordinate: exit 2, the message names file, line and coordinate.
TEST(CliArm, ImportMotMissingCoordinateIsExit2)
{
    const std::string mot = scratchFile("arm_noelbow.mot");
    std::ofstream(mot) << "version=1\ninDegrees=yes\nendheader\ntime,elv_angle,shoulder_elv,shoulder_rot\n0,0,0,0\n";
    CliRun run = runCli("arm import-mot " + mot + " --out " + scratchFile("x.csv"));
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find(mot + ":4: 'elbow_flexion'"), std::string::npos) << run.err;
}

// The study on a small configuration: the report, the figures and summary.json in the shape.
TEST(CliArm, ReproduceHumanLikeIkWritesTheStudy)
{
    const std::string dir = scratchDir("human_like_ik");
    CliRun run = runCli("reproduce --study human-like-ik --out " + dir + " --subjects 2 --trials 2 --epochs 300");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    for (const char* file : {"README.md", "summary.json", "table5_de.csv", "table6_similarity.csv", "fig10_similarity.png",
                             "fig11_similarity.png", "fig11_theta1.png", "fig11_theta5.png", "fig11_trial.csv"})
        EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
    const auto summary = nlohmann::json::parse(readText(dir + "/summary.json"));
    ASSERT_EQ(summary["subjects"].size(), 2u);
    for (const auto& subject : summary["subjects"]) {
        EXPECT_TRUE(subject.contains("name"));
        for (const char* method : {"IHMP", "CMMP", "TPE", "LNA"}) {
            const auto& s = subject["similarity"][method];
            EXPECT_GT(s["mean"].get<double>(), 0.5) << method;
            EXPECT_LE(s["mean"].get<double>(), 1.0) << method;
            EXPECT_GE(s["sd"].get<double>(), 0.0) << method;
        }
    }
    ASSERT_EQ(summary["d_e"]["subjects"].size(), 2u);
    EXPECT_EQ(summary["d_e"]["subjects"][0]["values"].size(), 5u);
    EXPECT_EQ(summary["d_e"]["joints"].size(), 5u);
    EXPECT_EQ(summary["folds"].size(), 2u);
    const std::string report = readText(dir + "/README.md");
    for (const char* part : {"Table 6", "Table 5", "Fig. 10", "Fig. 11", "Table 7"}) EXPECT_NE(report.find(part), std::string::npos) << part;
}

// --study picks the study; an unknown one is bad input.
TEST(CliArm, ReproduceUnknownStudyIsExit2)
{
    CliRun run = runCli("reproduce --study nothing --out " + scratchDir("nothing"));
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find("human-like-ik"), std::string::npos);
    EXPECT_EQ(runCli("reproduce --study human-like-ik --out " + scratchDir("one") + " --trials 1").exitCode, 2);
}

}  // namespace
}  // namespace sinergia::test
