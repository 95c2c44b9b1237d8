// End-to-end: seed 000's hand-arm grasping (grasp record, grasp analyse, reproduce --study hand-arm).

#include "tests/cli/cli_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace sinergia::test {
namespace {
namespace fs = std::filesystem;

std::string scratch(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("sinergia-cli-hand-arm-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return (dir / name).string();
}

std::string readAll(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// a small study: 1 operator x 2 repetitions x 15 types, 2 runs per case of at most 5 s
TEST(CliHandArm, ReproducesTheStudyOnASmallConfiguration)
{
    const std::string out = scratch("study");
    const CliRun run = runCli("reproduce --study hand-arm --out " + out + " --runs 2 --time-limit 5 --operators 1 --repetitions 2");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(fs::exists(fs::path(out) / "README.md"));
    for (const char* png : {"variance.png", "phase_split.png", "planning.png"}) EXPECT_TRUE(fs::exists(fs::path(out) / png)) << png;
    const auto summary = nlohmann::json::parse(readAll((fs::path(out) / "summary.json").string()));
    for (const char* c : {"classic", "proper", "mismatched"}) {
        ASSERT_TRUE(summary.contains(c)) << c;
        for (const char* key : {"success_rate", "median_time_s", "mean_time_s", "median_iterations", "median_collision_checks",
                                "valid_motion_rate", "median_length_rad", "median_human_likeness", "median_human_likeness_hand", "runs"})
            EXPECT_TRUE(summary[c].contains(key)) << c << "." << key;
        EXPECT_EQ(summary[c]["runs"], 2);
        EXPECT_GT(summary[c]["median_human_likeness_hand"].get<double>(), 0.0) << c;  // 0 when never computed
        EXPECT_LE(summary[c]["median_human_likeness_hand"].get<double>(), 1.0) << c;
        // checking the returned path costs no less than the straight segment to the nearest goal, nor more than all checks
        EXPECT_GE(summary[c]["median_path_collision_checks"].get<double>(), summary["straight_collision_checks"].get<double>()) << c;
        EXPECT_LE(summary[c]["median_path_collision_checks"].get<double>(), summary[c]["median_collision_checks"].get<double>()) << c;
    }
    EXPECT_GT(summary["straight_collision_checks"].get<double>(), 0.0);
    EXPECT_EQ(summary["q"].size(), 5u);
    EXPECT_EQ(summary["motion_order"], "halving");
    EXPECT_EQ(summary["metric"], "radians");
    EXPECT_EQ(summary["goal_hand"], "contact");
    // the query, to plan it again: the start and one goal per family, 22 joints each
    EXPECT_EQ(summary["start"].size(), 22u);
    ASSERT_EQ(summary["goals"].size(), 4u);
    int onObject = 0;
    for (const auto& g : summary["goals"]) {
        EXPECT_TRUE(g.contains("family"));
        if (g.value("valid", false)) {
            EXPECT_EQ(g["q"].size(), 22u);
            EXPECT_GE(g["straight_collision_checks"].get<double>(), summary["straight_collision_checks"].get<double>());
        }
        for (const char* digit : {"index", "middle", "ring", "thumb"}) onObject += g["digits"][digit]["on_object"].get<bool>() ? 1 : 0;
    }
    EXPECT_GE(onObject, 3) << "the default goals close the fingers onto the can";
    const std::string readme = readAll((fs::path(out) / "README.md").string());
    for (const char* section : {"Accumulated variance", "Phase split", "Clustering check", "classic", "mismatched", "hand Q_P"})
        EXPECT_NE(readme.find(section), std::string::npos) << section;
}

// --ablation: the extra cases in summary.json and the report; the tall-boxes scene as SCENE
TEST(CliHandArm, AblationOnTheTallBoxesScene)
{
    const std::string out = scratch("ablation");
    const CliRun run = runCli("reproduce scenes/hand_arm/tall_boxes.yaml --study hand-arm --out " + out +
                              " --runs 1 --time-limit 5 --operators 1 --repetitions 2 --ablation");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto summary = nlohmann::json::parse(readAll((fs::path(out) / "summary.json").string()));
    const std::string readme = readAll((fs::path(out) / "README.md").string());
    for (const char* c : {"classic", "proper", "mismatched", "unguided", "proper_uniform", "proper_in_turn", "proper_fail_trapped", "proper_s47"}) {
        ASSERT_TRUE(summary.contains(c)) << c;
        EXPECT_EQ(summary[c]["runs"], 1) << c;
        EXPECT_NE(readme.find(std::string("| ") + c + " ("), std::string::npos) << c;
    }
    EXPECT_NE(readme.find("straight from the start"), std::string::npos);
}

// --goal-hand mean and --metric ranges, recorded; a bad value of either is exit 2 naming it
TEST(CliHandArm, GoalHandAndMetricOptions)
{
    const std::string out = scratch("options");
    const CliRun run = runCli("reproduce --study hand-arm --out " + out +
                              " --runs 1 --time-limit 5 --operators 1 --repetitions 2 --goal-hand mean --metric ranges --range 0.05");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto summary = nlohmann::json::parse(readAll((fs::path(out) / "summary.json").string()));
    EXPECT_EQ(summary["goal_hand"], "mean");
    EXPECT_EQ(summary["metric"], "ranges");
    EXPECT_DOUBLE_EQ(summary["range"].get<double>(), 0.05);
    for (const auto& g : summary["goals"])
        for (const char* digit : {"index", "middle", "ring", "thumb"}) EXPECT_FALSE(g["digits"][digit]["on_object"].get<bool>()) << digit;
    const std::string readme = readAll((fs::path(out) / "README.md").string());
    EXPECT_NE(readme.find("--goal-hand mean"), std::string::npos);
    EXPECT_NE(readme.find("--metric ranges"), std::string::npos);
    const CliRun bad = runCli("reproduce --study hand-arm --out " + out + " --goal-hand open");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--goal-hand"), std::string::npos) << bad.err;
}

// record, analyse, and the bad inputs: file, line and field, exit 2
TEST(CliHandArm, RecordsAnalysesAndNamesBadInput)
{
    const std::string glove = scratch("glove.csv");
    CliRun rec = runCli("grasp record --out " + glove + " --operators 1 --repetitions 2 --seed 3");
    ASSERT_EQ(rec.exitCode, 0) << rec.err;
    EXPECT_GT(rec.json()["samples"].get<int>(), 2500);
    const std::string dir = scratch("analysis");
    CliRun analyse = runCli("grasp analyse " + glove + " --out " + dir);
    ASSERT_EQ(analyse.exitCode, 0) << analyse.err;
    EXPECT_EQ(analyse.json()["q"].size(), 5u);
    EXPECT_EQ(analyse.json()["splits"], 0);
    EXPECT_TRUE(fs::exists(fs::path(dir) / "pre_grasp.basis.json"));

    const std::string text = readAll(glove);
    // an unknown grasp type on the first data row (line 3: a comment, the header)
    std::string unknown = text;
    const size_t row = unknown.find('\n', unknown.find('\n') + 1) + 1;
    const size_t at = unknown.find("large_diameter", row);
    unknown.replace(at, std::string("large_diameter").size(), "hook");
    std::ofstream(scratch("unknown.csv")) << unknown;
    CliRun bad = runCli("grasp analyse " + scratch("unknown.csv") + " --out " + dir);
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find(scratch("unknown.csv") + ":3: 'grasp_type'"), std::string::npos) << bad.err;
    // a missing sensor: the header names 21 of them
    std::string header = text.substr(text.find('\n') + 1);
    header = header.substr(0, header.find('\n'));
    std::ofstream(scratch("missing.csv")) << "# glove\n" << header.substr(0, header.rfind(',')) << "\n";
    CliRun missing = runCli("grasp analyse " + scratch("missing.csv") + " --out " + dir);
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find(scratch("missing.csv") + ":2: 'wrist_abduction'"), std::string::npos) << missing.err;
    // a family file naming a type twice
    std::ofstream(scratch("families.csv")) << "grasp_type,family\ntripod,circular\nmedium_wrap,power\ntripod,precision\n";
    CliRun twice = runCli("grasp analyse " + glove + " --out " + dir + " --families " + scratch("families.csv"));
    EXPECT_EQ(twice.exitCode, 2);
    EXPECT_NE(twice.err.find(scratch("families.csv") + ":4: 'grasp_type'"), std::string::npos) << twice.err;
    CliRun study = runCli("reproduce --study hand-arm --out " + dir + " --families " + scratch("families.csv"));
    EXPECT_EQ(study.exitCode, 2);
    // every type its own family: the clustering check matches 15 clusters to 15 families (it
    // tried all 15! ways); a family named like a path is refused before anything is written
    {
        std::ofstream each(scratch("each.csv"));
        each << "grasp_type,family\n";
        for (const char* type : {"large_diameter", "small_diameter", "medium_wrap", "adducted_thumb", "light_tool", "thumb_4_finger",
                                 "thumb_3_finger", "thumb_2_finger", "thumb_index_finger", "power_disk", "power_sphere", "precision_disk",
                                 "precision_sphere", "tripod", "lateral_pinch"})
            each << type << "," << type << "\n";
    }
    CliRun each = runCli("grasp analyse " + glove + " --out " + scratch("each") + " --families " + scratch("each.csv"));
    EXPECT_EQ(each.exitCode, 0) << each.err;
    EXPECT_TRUE(fs::exists(fs::path(scratch("each")) / "tripod.basis.json"));
    std::string escaping = readAll(scratch("each.csv"));
    escaping.replace(escaping.find("tripod,tripod"), 13, "tripod,../../escaped");
    std::ofstream(scratch("escaping.csv")) << escaping;
    CliRun escaped = runCli("grasp analyse " + glove + " --out " + scratch("esc/out") + " --families " + scratch("escaping.csv"));
    EXPECT_EQ(escaped.exitCode, 2);
    EXPECT_NE(escaped.err.find(scratch("escaping.csv") + ":15: 'family'"), std::string::npos) << escaped.err;
    EXPECT_FALSE(fs::exists(scratch("escaped.basis.json")));
}

}  // namespace
}  // namespace sinergia::test
