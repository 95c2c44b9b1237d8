// sinergia-cli base: the mobile base of seed 000 ("Including base movements"): the virtual
// walker's marker recordings, their mapping onto the robot, the annular-sector partition.

#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/commands.h"
#include "widgets/plots/plot_canvas.h"
#include "widgets/plots/sector_plot.h"
#include "core/base/base_partition.h"
#include "core/base/marker_mapping.h"
#include "core/base/marker_recording.h"
#include "core/base/virtual_walker.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/version.h"
#include "core/demos/mapping_report.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/joint_table.h"

#include <algorithm>
#include <cmath>

namespace sinergia::cli {
namespace {

const char* kWalkUsage = "sinergia-cli base walk [SCENE] --out markers.csv [--seed 1] [--first 1] [--count 216]";
const char* kMapUsage = "sinergia-cli base map [SCENE] markers.csv --out joints.csv";
const char* kPartitionUsage =
    "sinergia-cli base partition joints.csv --out sectors.json [--scene SCENE] [--min-samples 500] [--aspect-min 0.3333] "
    "[--aspect-max 3] [--cuts 9] [--likeness-stop 0] [--f parent|siblings] [--pca base+arms|position+arms|arms] [--rho-min 0.4] [--rho-max 3.3] [--plot sectors.png]";

std::string sceneOf(const CliArgs& cli, size_t positionalsWithout)
{
    return cli.positionals().size() > positionalsWithout ? cli.positionals()[0] : std::string(SINERGIA_MOBILE_SCENE);
}

/// The robot's rest posture as a scene configuration (the base at the origin).
Eigen::VectorXd restConfiguration(const base::MobileDualArm& robot)
{
    Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.scene().dofCount());
    const auto rest = base::restPosture(robot);
    robot.setArmJoints(q, 0, rest[0]);
    robot.setArmJoints(q, 1, rest[1]);
    return q;
}

int runWalk(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"out", "seed", "first", "count"}, {}, {}, 0, 1, kWalkUsage});
    const auto scene = scene::loadScene(sceneOf(cli, 0));
    const base::MobileDualArm robot(*scene);
    base::WalkerOptions options;
    options.seed = std::uint32_t(cli.integer("seed", 1, 0, limits::kMaxSeed));
    const auto grid = base::walkParameterGrid();
    const int first = int(cli.integer("first", 1, 1, 216));
    const int count = int(cli.integer("count", 216 - first + 1, 1, 216 - first + 1));
    const std::string out = cli.required("out");
    const std::vector<base::WalkParameters> some(grid.begin() + first - 1, grid.begin() + first - 1 + count);
    options.firstIndex = first - 1;  // a slice of the whole walk, demonstration for demonstration
    base::WalkRecording walks = base::recordWalks(robot, base::TargetLayout{}, some, options);
    // executions numbered as in the whole grid
    for (auto& s : walks.markers.samples) s.execution += first - 1;
    base::writeMarkerCsv(out, walks.markers);
    int redrawn = 0;
    for (const auto& d : walks.demonstrations) redrawn += d.attempts > 1 ? 1 : 0;
    printJson({{"demonstrations", count}, {"first", first}, {"seed", options.seed}, {"rate_hz", walks.markers.rate},
               {"samples", walks.markers.samples.size()}, {"redrawn", redrawn}, {"out", out}});
    return kExitSuccess;
}

int runMapMarkers(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"out"}, {}, {}, 1, 2, kMapUsage});
    const auto scene = scene::loadScene(sceneOf(cli, 1));
    const base::MobileDualArm robot(*scene);
    const std::string markers = cli.positionals().back();
    const base::MarkerRecording recording = base::readMarkerCsv(markers);
    const std::string out = cli.required("out");
    const demos::MappingResult result = base::mapMarkers(robot, recording, restConfiguration(robot));
    if (result.mapped == 0) throw InputError(markers, 0, "", "no sample could be mapped onto the robot");
    synergy::writeJointCsv(out, result.joints);
    nlohmann::json json = demos::mappingSummaryJson(result);
    json["out"] = out;
    printJson(json);
    return kExitSuccess;
}

int runPartition(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"out", "scene", "min-samples", "aspect-min", "aspect-max", "cuts", "likeness-stop", "f", "pca", "rho-min", "rho-max", "plot"}, {}, {}, 1, 1,
                       kPartitionUsage});
    const auto scene = scene::loadScene(cli.option("scene").value_or(SINERGIA_MOBILE_SCENE));
    const base::MobileDualArm robot(*scene);
    const base::TargetLayout layout;
    const std::string path = cli.positionals()[0];
    const synergy::JointTable table = synergy::readJointCsv(path);
    synergy::SectorRules rules;
    const synergy::SectorPca pca = readSectorRuleOptions(cli, rules);
    rules.aspectMin = cli.number("aspect-min", rules.aspectMin, 1e-3, 1000.0);
    rules.aspectMax = cli.number("aspect-max", rules.aspectMax, 1e-3, 1000.0);
    rules.cuts = int(cli.integer("cuts", rules.cuts, 1, 99));
    rules.rhoMin = cli.number("rho-min", rules.rhoMin, 0.0, 1000.0);
    rules.rhoMax = cli.number("rho-max", rules.rhoMax, 0.0, 1000.0);
    if (rules.rhoMax <= rules.rhoMin) throw InputError("", 0, "--rho-max", "must be above --rho-min");
    if (rules.aspectMax < rules.aspectMin) throw InputError("", 0, "--aspect-max", "is below --aspect-min");
    const std::string out = cli.required("out");
    synergy::SectorPartition partition;
    try {
        partition = base::partitionJointTable(robot, layout, table, rules, {}, path, pca);
    } catch (const InputError& e) {
        // the partition's own errors concern the table's samples
        if (!e.file().empty()) throw;
        throw InputError(path, 0, e.field(), e.message());
    }
    synergy::writeSectorPartitionJson(out, partition);
    const auto neighbours = partition.neighbours();
    double lowest = 1.0, highest = 0.0;
    for (const auto& n : neighbours) lowest = std::min(lowest, n.likeness), highest = std::max(highest, n.likeness);
    nlohmann::json sectors = nlohmann::json::array();
    for (int leaf : partition.leaves()) {
        const auto& s = partition.nodes[size_t(leaf)];
        sectors.push_back({{"node", leaf}, {"rho", {s.rho0, s.rho1}}, {"phi", {s.phi0, s.phi1}}, {"samples", s.samples}, {"p", s.basis.q}});
    }
    nlohmann::json json = {{"sectors", partition.leaves().size()}, {"samples", partition.samples}, {"outside", partition.outside},
                           {"build_seconds", partition.buildSeconds}, {"neighbour_pairs", neighbours.size()},
                           {"neighbour_likeness_min", neighbours.empty() ? 0.0 : lowest},
                           {"neighbour_likeness_max", neighbours.empty() ? 0.0 : highest}, {"leaves", sectors}, {"out", out}};
    if (auto plot = cli.option("plot")) {
        std::vector<std::pair<double, double>> points;
        const Eigen::Index step = std::max<Eigen::Index>(1, table.samples.rows() / 6000);
        const auto& b = robot.baseJointNames();
        const auto ix = std::find(table.jointNames.begin(), table.jointNames.end(), b[0]) - table.jointNames.begin();
        const auto iy = std::find(table.jointNames.begin(), table.jointNames.end(), b[1]) - table.jointNames.begin();
        for (Eigen::Index i = 0; i < table.samples.rows(); i += step) points.emplace_back(table.samples(i, ix), table.samples(i, iy));
        plots::savePng(1000, 900, QString::fromStdString(*plot), [&](QPaintDevice& device) {
            plots::paintSectorPartition(device, partition, layout.tableRadius, points);
        });
        json["plot"] = *plot;
    }
    printJson(json);
    return kExitSuccess;
}

}  // namespace

synergy::SectorPca readSectorRuleOptions(const CliArgs& cli, synergy::SectorRules& rules)
{
    rules.minSamples = int(cli.integer("min-samples", rules.minSamples, 2, 100000000));
    rules.likenessStop = cli.number("likeness-stop", rules.likenessStop, 0.0, 1.0);
    if (const auto f = cli.option("f")) {
        if (*f != "parent" && *f != "siblings") throw InputError("", 0, "--f", "'" + *f + "' is not parent or siblings");
        rules.siblingLikeness = *f == "siblings";
    }
    return synergy::sectorPcaFromName(cli.option("pca").value_or("base+arms"), "--pca");
}

double readKernelWidth(const CliArgs& cli, planning::SectorDraw draw)
{
    if (!cli.option("kernel-width")) return 1.0;
    const double width = cli.number("kernel-width", 1.0, 0.0, planning::kMaxKernelWidth);
    planning::checkKernelWidth(width, draw, "--kernel-width");
    return width;
}

int runBase(const std::vector<std::string>& args, const Services&)
{
    const std::string usage = std::string("usage:\n  ") + kWalkUsage + "\n  " + kMapUsage + "\n  " + kPartitionUsage + "\n";
    if (args.empty()) throw InputError("", 0, "", usage);
    if (args[0] == "--help" || args[0] == "-h") throw HelpRequested(usage);
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] == "walk") return runWalk(rest);
    if (args[0] == "map") return runMapMarkers(rest);
    if (args[0] == "partition") return runPartition(rest);
    throw InputError("", 0, args[0], "unknown base command (walk, map, partition)");
}

}  // namespace sinergia::cli
