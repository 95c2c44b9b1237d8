// End-to-end: the mobile base of seed 000 (base walk, base map, base partition) and
// reproduce --study mobile-base.

#include "core/synergy/sector_partition.h"
#include "tests/cli/cli_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace sinergia::test {
namespace {

std::string readText(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Marker and joint files of the walker's first `count` demonstrations (made once per process).
struct Walked {
    std::string markers, joints;
};
const Walked& walked()
{
    static const Walked files = [] {
        Walked w{scratchFile("base_markers.csv"), scratchFile("base_joints.csv")};
        const CliRun walk = runCli("base walk --first 1 --count 12 --seed 3 --out " + w.markers);
        EXPECT_EQ(walk.exitCode, 0) << walk.err;
        const CliRun map = runCli("base map " + w.markers + " --out " + w.joints);
        EXPECT_EQ(map.exitCode, 0) << map.err;
        return w;
    }();
    return files;
}

// walk -> map -> partition: the files chain, the mapping keeps every demonstration one run,
// and the partition writes its sectors, their likeness and a figure.
TEST(CliBase, WalkMapPartition)
{
    const Walked& w = walked();
    const std::string text = readText(w.markers);
    EXPECT_EQ(text.rfind("# rate_hz: 50", 0), 0u);
    const CliRun again = runCli("base map " + w.markers + " --out " + scratchFile("base_joints2.csv"));
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_EQ(again.json()["runs"], 12);
    EXPECT_EQ(again.json()["splits"], 0);
    const std::string sectors = scratchFile("base_sectors.json"), plot = scratchFile("base_sectors.png");
    const CliRun part = runCli("base partition " + w.joints + " --min-samples 150 --out " + sectors + " --plot " + plot);
    ASSERT_EQ(part.exitCode, 0) << part.err;
    const auto json = part.json();
    EXPECT_GE(json["sectors"].get<int>(), 2);
    EXPECT_EQ(json["leaves"].size(), json["sectors"].get<size_t>());
    EXPECT_GT(json["build_seconds"].get<double>(), 0.0);  // reported; how fast is bench_mobile_base's
    EXPECT_TRUE(std::filesystem::exists(plot));
    const auto file = nlohmann::json::parse(readText(sectors));
    EXPECT_EQ(file["base_joints"].size(), 3u);
    EXPECT_EQ(file["joint_names"].size(), 12u);
    // every leaf's demonstrated points in its base-and-arms box, for the planner's draw
    for (const auto& leaf : file["leaves"]) {
        const auto& node = file["nodes"][leaf.get<size_t>()];
        ASSERT_TRUE(node.contains("coupled_points")) << leaf;
        EXPECT_EQ(node["coupled_points"].size(), std::min<size_t>(node["samples"].get<size_t>(), synergy::kCoupledPoints)) << leaf;
        EXPECT_EQ(node["coupled_points"][0].size(), node["coupled_basis"]["q"].get<size_t>()) << leaf;
    }
}

// plan --sectors plans a walk's start -> grasp in the sectors' B_p and writes the path.
TEST(CliBase, PlanInTheSectors)
{
    const Walked& w = walked();
    const std::string sectors = scratchFile("base_plan_sectors.json");
    ASSERT_EQ(runCli("base partition " + w.joints + " --min-samples 150 --out " + sectors).exitCode, 0);
    // the first demonstration's first and last rows (time, operator, execution, run, then the joints)
    std::istringstream lines(readText(w.joints));
    std::string header, row, first, last;
    std::getline(lines, header);
    while (std::getline(lines, row)) {
        if (row.empty() || row[0] == '#') continue;
        std::istringstream cells(row);
        std::string cell, q;
        for (int c = 0; std::getline(cells, cell, ','); ++c) {
            if (c == 2 && cell != "1") break;
            if (c >= 4) q += (q.empty() ? "" : ",") + cell;
        }
        if (q.empty()) continue;
        if (first.empty()) first = q;
        last = q;
    }
    ASSERT_FALSE(first.empty());
    const std::string out = scratchFile("base_plan.path.json");
    const CliRun run = runCli("plan scenes/mobile_base/scene.yaml --start " + first + " --goal " + last + " --sectors " + sectors +
                              " --out " + out);
    ASSERT_EQ(run.exitCode, 0) << run.err << run.out;
    EXPECT_EQ(run.json()["status"], "exact");
    EXPECT_EQ(run.json()["space"], "sector synergy space");
    EXPECT_EQ(run.json()["sector_draw"], "demonstrations");
    EXPECT_EQ(run.json()["kernel_width"], 1.0);
    EXPECT_GE(run.json()["path_collision_checks"].get<long long>(), 1);
    EXPECT_TRUE(std::filesystem::exists(out));
    // uniformly over the boxes: another path, as solved
    const CliRun boxes = runCli("plan scenes/mobile_base/scene.yaml --start " + first + " --goal " + last + " --sectors " + sectors +
                                " --sector-draw uniform");
    ASSERT_EQ(boxes.exitCode, 0) << boxes.err;
    EXPECT_EQ(boxes.json()["sector_draw"], "uniform");
    EXPECT_EQ(boxes.json()["status"], "exact");
    EXPECT_FALSE(boxes.json().contains("kernel_width"));
    // the demonstrations' kernel twice as wide; the fitted Gaussians
    const CliRun wide = runCli("plan scenes/mobile_base/scene.yaml --start " + first + " --goal " + last + " --sectors " + sectors +
                               " --kernel-width 2");
    ASSERT_EQ(wide.exitCode, 0) << wide.err;
    EXPECT_EQ(wide.json()["kernel_width"], 2.0);
    const CliRun gaussian = runCli("plan scenes/mobile_base/scene.yaml --start " + first + " --goal " + last + " --sectors " + sectors +
                                   " --sector-draw gaussian");
    ASSERT_EQ(gaussian.exitCode, 0) << gaussian.err;
    EXPECT_EQ(gaussian.json()["sector_draw"], "gaussian");
    // a partition file written before the demonstrated points: drawn from the Gaussians, and said so
    auto old = nlohmann::json::parse(readText(sectors));
    for (auto& node : old["nodes"]) node.erase("coupled_points");
    const std::string oldFile = scratchFile("base_plan_sectors_old.json");
    std::ofstream(oldFile) << old.dump();
    const CliRun before = runCli("plan scenes/mobile_base/scene.yaml --start " + first + " --goal " + last + " --sectors " + oldFile);
    ASSERT_EQ(before.exitCode, 0) << before.err;
    EXPECT_EQ(before.json()["sector_draw"], "gaussian");
    EXPECT_FALSE(before.json().contains("kernel_width"));
    const CliRun both = runCli("plan scenes/mobile_base/scene.yaml --task x --sectors " + sectors);
    EXPECT_EQ(both.exitCode, 2);
    for (const std::string& bad : {" --sectors " + sectors + " --sector-draw normal", std::string(" --sector-draw uniform")}) {
        const CliRun refused = runCli("plan scenes/mobile_base/scene.yaml --start " + first + " --goal " + last + bad);
        EXPECT_EQ(refused.exitCode, 2) << bad;
        EXPECT_NE(refused.err.find("--sector-draw"), std::string::npos) << refused.err;
    }
    for (const std::string& bad : {" --sectors " + sectors + " --kernel-width 0", " --sectors " + sectors + " --sector-draw uniform --kernel-width 2",
                                   std::string(" --kernel-width 2")}) {
        const CliRun refused = runCli("plan scenes/mobile_base/scene.yaml --start " + first + " --goal " + last + bad);
        EXPECT_EQ(refused.exitCode, 2) << bad;
        EXPECT_NE(refused.err.find("--kernel-width"), std::string::npos) << refused.err;
    }
}

// Marker files with a missing marker or a non-finite position are bad input: exit 2 naming
// the file, the line and the column.
TEST(CliBase, BadMarkerFilesAreExit2)
{
    const std::string text = readText(walked().markers);
    std::istringstream lines(text);
    std::string rate, comment, header, first, second;
    std::getline(lines, rate);
    std::getline(lines, comment);
    std::getline(lines, header);
    std::getline(lines, first);
    std::getline(lines, second);
    {
        // the right elbow's y column removed from the header and the rows
        auto drop = [](std::string row, int column) {
            size_t begin = 0;
            for (int c = 0; c < column; ++c) begin = row.find(',', begin) + 1;
            const size_t end = row.find(',', begin);
            return row.erase(begin - 1, end - begin + 1);
        };
        int column = 0;
        for (size_t at = 0; (at = header.find(',', at)) != std::string::npos && header.compare(at + 1, 13, "right_elbow_y") != 0; ++at)
            ++column;
        const std::string bad = scratchFile("base_missing.csv");
        std::ofstream(bad) << rate << "\n" << drop(header, column + 1) << "\n" << drop(first, column + 1) << "\n";
        const CliRun run = runCli("base map " + bad + " --out " + scratchFile("x.csv"));
        EXPECT_EQ(run.exitCode, 2) << run.err;
        EXPECT_NE(run.err.find(bad), std::string::npos) << run.err;
        EXPECT_NE(run.err.find("right_elbow_y"), std::string::npos) << run.err;
    }
    {
        // a NaN for the left wrist's z on the second data row (line 5 of the file)
        std::string row = second;
        size_t begin = 0;
        int column = 0;
        for (size_t at = 0; (at = header.find(',', at)) != std::string::npos && header.compare(at + 1, 12, "left_wrist_z") != 0; ++at)
            ++column;
        for (int c = 0; c <= column; ++c) begin = row.find(',', begin) + 1;
        row.replace(begin, row.find(',', begin) - begin, "nan");
        const std::string bad = scratchFile("base_nan.csv");
        std::ofstream(bad) << rate << "\n" << comment << "\n" << header << "\n" << first << "\n" << row << "\n";
        const CliRun run = runCli("base map " + bad + " --out " + scratchFile("x.csv"));
        EXPECT_EQ(run.exitCode, 2) << run.err;
        EXPECT_NE(run.err.find(bad + ":5"), std::string::npos) << run.err;
        EXPECT_NE(run.err.find("left_wrist_z"), std::string::npos) << run.err;
    }
}

// A joint table without the robot's joints, and rules out of range, are exit 2 naming them.
TEST(CliBase, BadPartitionInputIsExit2)
{
    const std::string table = scratchFile("base_other.csv");
    std::ofstream(table) << "time,a,b\n0,1,2\n0.02,1,2\n";
    const CliRun run = runCli("base partition " + table + " --out " + scratchFile("s.json"));
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.err.find(table), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("base_x"), std::string::npos) << run.err;
    const CliRun rules = runCli("base partition " + walked().joints + " --aspect-min 0 --out " + scratchFile("s.json"));
    EXPECT_EQ(rules.exitCode, 2);
    EXPECT_NE(rules.err.find("--aspect-min"), std::string::npos) << rules.err;
    const CliRun few = runCli("base partition " + walked().joints + " --min-samples 100000 --out " + scratchFile("s.json"));
    EXPECT_EQ(few.exitCode, 2);
    EXPECT_NE(few.err.find("samples"), std::string::npos) << few.err;
    const CliRun f = runCli("base partition " + walked().joints + " --f sibling --out " + scratchFile("s.json"));
    EXPECT_EQ(f.exitCode, 2);
    EXPECT_NE(f.err.find("--f"), std::string::npos) << f.err;
    const CliRun pca = runCli("base partition " + walked().joints + " --pca base --out " + scratchFile("s.json"));
    EXPECT_EQ(pca.exitCode, 2);
    EXPECT_NE(pca.err.find("--pca"), std::string::npos) << pca.err;
    // an arm angle no joint of the robot can take
    std::ifstream in(walked().joints);
    std::string header, first, rest((std::istreambuf_iterator<char>(in)), {});
    const size_t headerEnd = rest.find('\n'), firstEnd = rest.find('\n', headerEnd + 1);
    header = rest.substr(0, headerEnd);
    first = rest.substr(headerEnd + 1, firstEnd - headerEnd - 1);
    size_t column = 0;
    for (size_t at = 0; at < header.find("mobile/left_elbow_joint"); ++at) column += header[at] == ',';
    size_t begin = 0;
    for (size_t c = 0; c < column; ++c) begin = first.find(',', begin) + 1;
    first.replace(begin, first.find(',', begin) - begin, "900000");
    const std::string huge = scratchFile("base_huge_joint.csv");
    std::ofstream(huge) << header << "\n" << first << "\n" << rest.substr(firstEnd + 1);
    const CliRun outside = runCli("base partition " + huge + " --out " + scratchFile("s.json"));
    EXPECT_EQ(outside.exitCode, 2);
    EXPECT_NE(outside.err.find("'mobile/left_elbow_joint'"), std::string::npos) << outside.err;
    EXPECT_NE(outside.err.find("outside the joint's limits"), std::string::npos) << outside.err;
}

// The partition's sectors get their base-and-arms bases by default (frame_x, frame_y, frame_yaw,
// then the arms), without the yaw with --pca position+arms, and none with --pca arms.
TEST(CliBase, PartitionWithAndWithoutBaseAndArmBases)
{
    for (const char* pca : {"", " --pca position+arms", " --pca arms"}) {
        const std::string out = scratchFile("pca_sectors.json");
        const CliRun run = runCli("base partition " + walked().joints + pca + " --out " + out);
        ASSERT_EQ(run.exitCode, 0) << run.err;
        const synergy::SectorPartition p = synergy::readSectorPartitionJson(out);
        const bool withYaw = std::string(pca).empty();
        EXPECT_EQ(p.pca(), withYaw ? synergy::SectorPca::BaseAndArms
                                   : std::string(pca).find("position") != std::string::npos ? synergy::SectorPca::PositionAndArms : synergy::SectorPca::Arms)
            << pca;
        for (int leaf : p.leaves()) {
            const synergy::SynergyBasis& c = p.nodes[size_t(leaf)].coupled;
            if (!p.hasBaseAndArmBases()) {
                EXPECT_EQ(c.dimension(), 0);
                continue;
            }
            ASSERT_EQ(c.dimension(), withYaw ? 15 : 14);
            EXPECT_EQ(c.jointNames[0], "frame_x");
            EXPECT_EQ(c.jointNames[1], "frame_y");
            if (withYaw) {
                EXPECT_EQ(c.jointNames[2], "frame_yaw");
            }
            EXPECT_EQ(c.samples, p.nodes[size_t(leaf)].samples);
        }
    }
}

}  // namespace
}  // namespace sinergia::test

namespace sinergia::test {
namespace {

// reproduce --study mobile-base writes the report, the partition figure, the runs and
// summary.json with both cases' figures and the sector count.
TEST(CliBase, ReproduceMobileBaseStudy)
{
    const std::string out = scratchFile("mobile_study");
    const CliRun run = runCli("reproduce --study mobile-base --out " + out + " --runs 2 --queries 2 --time-limit 20");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    for (const char* file : {"README.md", "summary.json", "sectors.json", "training_sectors.json", "fig_sectors.png", "runs.csv"})
        EXPECT_TRUE(std::filesystem::exists(out + "/" + file)) << file;
    const auto summary = nlohmann::json::parse(readText(out + "/summary.json"));
    for (const char* name : {"classic", "proposed"}) {
        const auto& c = summary["cases"][name];
        for (const char* key : {"success_rate", "median_time_s", "mean_time_s", "median_iterations", "median_collision_checks",
                                "valid_segment_rate", "median_length_rad", "runs"})
            EXPECT_TRUE(c.contains(key)) << name << " " << key;
        EXPECT_EQ(c["runs"], 2);
        EXPECT_EQ(c["success_rate"], 1.0) << name;
        EXPECT_GT(c["valid_segment_rate"].get<double>(), 0.0);
        EXPECT_LE(c["valid_segment_rate"].get<double>(), 1.0);
        // extensions refused by their end count as failed motions: never a higher rate
        EXPECT_GT(c["valid_motion_rate"].get<double>(), 0.0) << name;
        EXPECT_LE(c["valid_motion_rate"].get<double>(), c["valid_segment_rate"].get<double>() + 1e-12) << name;
    }
    EXPECT_EQ(summary["pca"], "base+arms");
    // checking a run's path costs at least the straight segment between its query's ends
    std::istringstream csv(readText(out + "/runs.csv"));
    std::string line;
    std::getline(csv, line);
    std::vector<std::string> header;
    for (std::istringstream h(line); std::getline(h, line, ',');) header.push_back(line);
    const auto column = [&](const char* name) { return size_t(std::find(header.begin(), header.end(), name) - header.begin()); };
    const size_t pathColumn = column("path_collision_checks"), straightColumn = column("straight_collision_checks"), statusColumn = column("status");
    ASSERT_LT(straightColumn, header.size());
    int rows = 0;
    while (std::getline(csv, line)) {
        std::vector<std::string> cells;
        for (std::istringstream c(line); std::getline(c, line, ',');) cells.push_back(line);
        ASSERT_GT(cells.size(), straightColumn);
        if (cells[statusColumn] != "exact") continue;
        ++rows;
        EXPECT_GE(std::stoll(cells[pathColumn]), std::stoll(cells[straightColumn]));
        EXPECT_GT(std::stoll(cells[straightColumn]), 0);
    }
    EXPECT_EQ(rows, 4);
    EXPECT_GT(summary["median_straight_collision_checks"].get<double>(), 0.0);
    EXPECT_GE(summary["cases"]["proposed"]["median_path_collision_checks"].get<double>(), summary["median_straight_collision_checks"].get<double>());
    EXPECT_EQ(summary["motion_order"], "halving");
    EXPECT_EQ(summary["sector_draw"], "demonstrations");
    EXPECT_EQ(summary["kernel_width"], 1.0);
    // the proposed planner's motions between two sectors, counted apart
    const auto& proposed = summary["cases"]["proposed"];
    for (const char* key : {"sector_change_motion_share", "sector_change_valid_rate", "sector_change_check_share"}) {
        EXPECT_GE(proposed[key].get<double>(), 0.0) << key;
        EXPECT_LE(proposed[key].get<double>(), 1.0) << key;
        EXPECT_EQ(summary["cases"]["classic"][key].get<double>(), 0.0) << key;  // one region: the full space
    }
    EXPECT_GT(proposed["sector_change_motion_share"].get<double>(), 0.0);  // every query walks in from another sector
    EXPECT_GE(summary["sectors"].get<int>(), 2);
    EXPECT_GT(summary["partition_seconds"].get<double>(), 0.0);  // reported; how fast is bench_mobile_base's
    // bad study options are exit 2 naming them
    const CliRun bad = runCli("reproduce --study mobile-base --out " + out + " --goal elsewhere");
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--goal"), std::string::npos) << bad.err;
    const CliRun badDraw = runCli("reproduce --study mobile-base --out " + out + " --sector-draw normal");
    EXPECT_EQ(badDraw.exitCode, 2);
    EXPECT_NE(badDraw.err.find("--sector-draw"), std::string::npos) << badDraw.err;
    const CliRun badWidth = runCli("reproduce --study mobile-base --out " + out + " --kernel-width -1");
    EXPECT_EQ(badWidth.exitCode, 2);
    EXPECT_NE(badWidth.err.find("--kernel-width"), std::string::npos) << badWidth.err;
    const CliRun badOrder = runCli("reproduce --study mobile-base --out " + out + " --motion-order sideways");
    EXPECT_EQ(badOrder.exitCode, 2);
    EXPECT_NE(badOrder.err.find("--motion-order"), std::string::npos) << badOrder.err;
}

}  // namespace
}  // namespace sinergia::test
