// sinergia-cli reproduce --study mobile-base: seed 000's "Including base movements" on the
// bundled mobile-base scene (SEED_SPECS S5), as a report folder.

#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/report_folder.h"
#include "app/cli/commands.h"
#include "widgets/plots/plot_canvas.h"
#include "widgets/plots/sector_plot.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/version.h"
#include "core/experiments/mobile_base_study.h"
#include "core/planning/path_io.h"
#include "core/planning/planner_registry.h"
#include "core/scene/scene_loader.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace sinergia::cli {
namespace {
namespace fs = std::filesystem;

std::string likenessText(double v)
{
    if (v >= 1e-3) return fixed(v, 3);
    std::ostringstream t;
    t << std::scientific << std::setprecision(1) << v;
    return t.str();
}

/// How the proposed planner drew from the sectors' boxes, for the report.
std::string sectorDrawText(planning::SectorDraw draw, double kernelWidth, const synergy::SectorPartition& training)
{
    if (draw == planning::SectorDraw::Uniform) return "uniformly over the boxes (`--sector-draw uniform`, SEED_SPECS S5.6)";
    if (planning::effectiveSectorDraw(draw, training) == planning::SectorDraw::Demonstrations) {
        return "the demonstrations themselves: a kernel density over each sector's demonstrated points in its box (at most " +
               std::to_string(synergy::kCoupledPoints) + " of its samples, evenly spaced), the kernel's width " +
               (kernelWidth == 1.0 ? std::string("Silverman's rule") : fixed(kernelWidth, 3) + " x Silverman's rule") +
               " (`--sector-draw demonstrations`)";
    }
    return "the sectors' fitted Gaussians, within the boxes (`--sector-draw gaussian`)";
}

/// The runs, one row each.
void writeRunsCsv(const std::string& path, const experiments::MobileBaseStudyResult& r)
{
    std::ostringstream csv;
    csv << std::setprecision(10)
        << "case,query,demonstration,seed,status,time_s,iterations,collision_checks,connect_collision_checks,motion_checks,tree_nodes,connect_time_s,start_snapped,goal_snapped,valid_segments_pct,valid_motions_pct,arm_length_rad,base_path_m,sector_changes,sector_change_motions,sector_change_valid_motions,sector_change_collision_checks,path_collision_checks,straight_collision_checks,message\n";
    for (const auto& run : r.runs)
        csv << run.planner << "," << run.query << "," << r.queries[size_t(run.query)].demonstration + 1 << "," << run.seed << ","
            << planning::planStatusName(run.status) << "," << run.timeSeconds << "," << run.iterations << "," << run.collisionChecks
            << "," << run.connectChecks << "," << run.motionChecks << "," << run.treeNodes << "," << run.connectSeconds << "," << run.startSnapped << "," << run.goalSnapped
            << "," << run.validSegments << "," << run.validMotions << "," << run.armLengthRad << "," << run.basePathM << "," << run.sectorChanges << ","
            << run.sectorChangeMotions << "," << run.sectorChangeValidMotions << "," << run.sectorChangeChecks << ","
            << run.pathChecks << "," << r.queries[size_t(run.query)].straightChecks << ",\"" << run.message << "\"\n";
    writeFileAtomically(path, csv.str());
}

}  // namespace

int runReproduceMobileBase(const std::vector<std::string>& args, const Services& services)
{
    CliArgs cli(args, {{"out", "runs", "time-limit", "seed", "walker-seed", "queries", "range", "min-samples", "rho-min", "likeness-stop", "f", "pca", "goal", "motion-order", "sector-draw", "kernel-width"}, {}, {}, 0, 1,
                       "sinergia-cli reproduce [SCENE] --study mobile-base --out DIR [--runs 100] [--time-limit 100] [--seed 1] "
                       "[--walker-seed 1] [--queries 10] [--goal grasp|pre-grasp] [--range 0] [--min-samples 500] [--rho-min 0.4] [--likeness-stop 0] [--f parent|siblings] [--pca base+arms|position+arms|arms] [--sector-draw demonstrations|gaussian|uniform] [--kernel-width 1] [--motion-order halving|in-order]"});
    experiments::MobileBaseStudyOptions options;
    options.scene = cli.positionals().empty() ? std::string(SINERGIA_MOBILE_SCENE) : cli.positionals()[0];
    const std::string out = cli.required("out");
    options.runs = int(cli.integer("runs", 100, 1, limits::kMaxQueries));
    options.timeLimit = cli.number("time-limit", 100.0, limits::kMinTimeLimit, limits::kMaxTimeLimit);
    options.seed = std::uint32_t(cli.integer("seed", 1, 0, limits::kMaxSeriesSeed));
    options.walker.seed = std::uint32_t(cli.integer("walker-seed", 1, 0, limits::kMaxSeed));
    options.queries = int(cli.integer("queries", 10, 1, 216));
    options.motionOrder = readMotionOrder(cli);
    options.pca = readSectorRuleOptions(cli, options.rules);
    options.sectorDraw = planning::sectorDrawFromName(cli.option("sector-draw").value_or("demonstrations"), "--sector-draw");
    options.sectorKernelWidth = readKernelWidth(cli, options.sectorDraw);
    options.rules.rhoMin = cli.number("rho-min", options.rules.rhoMin, 0.0, 3.0);
    const std::string goal = cli.option("goal").value_or("grasp");
    if (goal != "pre-grasp" && goal != "grasp") throw InputError("", 0, "--goal", "'" + goal + "' is not pre-grasp or grasp");
    options.goal = goal == "grasp" ? experiments::MobileBaseStudyOptions::Goal::Grasp : experiments::MobileBaseStudyOptions::Goal::PreGrasp;
    const double range = cli.number("range", 0.0, 0.0, 100.0);
    if (range > 0.0) options.params["range"] = fixed(range, 6);
    ReportFolder folder(out);
    options.progress = [](int done, int total, const std::string& name, const std::string& status) {
        std::cerr << "\rreproduce: run " << done << "/" << total << " (" << name << ": " << status << ")   " << std::flush;
    };
    std::cerr << "reproduce: 216 demonstrations, their mapping and the partitions ...\n";
    const experiments::MobileBaseStudyResult r = experiments::runMobileBaseStudy(services.planners, options);
    std::cerr << "\n";
    const nlohmann::json summary = experiments::mobileBaseSummaryJson(r, options);
    if (!r.cancelled) writeFileAtomically((fs::path(out) / "summary.json").string(), summary.dump(2) + "\n");
    synergy::writeSectorPartitionJson((fs::path(out) / "sectors.json").string(), r.partition);
    synergy::writeSectorPartitionJson((fs::path(out) / "training_sectors.json").string(), r.training);
    writeRunsCsv((fs::path(out) / "runs.csv").string(), r);

    // the partition figure: the sectors of all 216 demonstrations, their samples, one proposed base path
    const base::TargetLayout layout;
    std::vector<std::pair<double, double>> points;
    {
        const auto scene = scene::loadScene(options.scene);
        const base::MobileDualArm robot(*scene);
        const auto& t = r.mapping.joints;
        const Eigen::Index step = std::max<Eigen::Index>(1, t.samples.rows() / 8000);
        for (Eigen::Index i = 0; i < t.samples.rows(); i += step)
            points.emplace_back(t.samples(i, robot.baseDofs()[0]), t.samples(i, robot.baseDofs()[1]));
        std::vector<std::pair<double, double>> path;
        for (const auto& run : r.runs)
            if (run.planner == "proposed" && !run.path.empty()) {
                for (const auto& q : run.path) path.emplace_back(q[robot.baseDofs()[0]], q[robot.baseDofs()[1]]);
                planning::PathFile file;
                file.path.jointNames = scene->jointNames();
                file.path.waypoints = run.path;
                file.metadata = {{"study", "mobile-base"}, {"case", "proposed"}, {"query", run.query}, {"seed", run.seed}};
                planning::writePathJson((fs::path(out) / "proposed_run1.path.json").string(), file);
                break;
            }
        plots::savePng(1000, 900, QString::fromStdString((fs::path(out) / "fig_sectors.png").string()), [&](QPaintDevice& device) {
            plots::paintSectorPartition(device, r.partition, layout.tableRadius, points, path);
        });
    }

    // the report
    std::ostringstream md;
    const auto& classic = r.cases.at(0);
    const auto& proposed = r.cases.at(1);
    md << "# Seed 000, \"Including base movements\", reproduced on the mobile-base scene\n\n"
       << "Made by sinergia-cli " << kVersion << " (`" << options.scene << "`): the virtual walker's 216 demonstrations "
       << "(SEED_SPECS S5.7, walker seed " << options.walker.seed << "; " << fixed(r.walkSeconds, 1) << " s), mapped onto the "
       << "dual-UR5 on its planar base with the elbow marker choosing the IK solution (" << r.mapping.mapped << " samples, "
       << r.mapping.runs << " continuous runs, " << r.mapping.splits << " splits, " << r.mapping.dropped << " left out; "
       << fixed(r.mapSeconds, 1) << " s).\n\n";
    md << "## The annular-sector partition\n\n"
       << r.partition.leaves().size() << " sectors from " << r.partition.samples << " samples (" << r.partition.outside
       << " outside the root sector rho in [" << fixed(r.partition.rules.rhoMin, 2) << ", " << fixed(r.partition.rules.rhoMax, 2)
       << "] m, phi in [" << fixed(r.partition.rules.phiMin, 2) << ", " << fixed(r.partition.rules.phiMax, 2) << "] rad), built in "
       << fixed(r.partition.buildSeconds, 2) << " s; rules: N_min " << r.partition.rules.minSamples << ", aspect ratio in ["
       << fixed(r.partition.rules.aspectMin, 3) << ", " << fixed(r.partition.rules.aspectMax, 3) << "], " << r.partition.rules.cuts
       << " cuts per axis, Sigma + " << r.partition.rules.regulariser << " I, f "
       << (r.partition.rules.siblingLikeness ? "L(Q-, Q+) between the halves" : "max(L(Q, Q-), L(Q, Q+)) against the parent") << ", L_stop "
       << (r.partition.rules.likenessStop > 0 ? fixed(r.partition.rules.likenessStop, 3) : std::string("off")) << "; "
       << (r.partition.pca() == synergy::SectorPca::BaseAndArms
               ? "each sector also has a basis of its base position (x, y), yaw relative to facing the table and arms (`--pca base+arms`; p_c by the same 95% rule)"
           : r.partition.pca() == synergy::SectorPca::PositionAndArms
               ? "each sector also has a basis of its base position (x, y) and arms (`--pca position+arms`; p_c by the same 95% rule)"
               : "the arms alone (`--pca arms`)")
       << ". The planner uses the partition without the "
       << r.queries.size() << " held-out demonstrations (" << r.training.leaves().size() << " sectors, `training_sectors.json`).\n\n"
       << "![sectors](fig_sectors.png)\n\n| sector | rho [m] | phi [rad] | samples | p (95%) | p_c (base + arms) |\n|---|---|---|---|---|---|\n";
    for (int leaf : r.partition.leaves()) {
        const auto& s = r.partition.nodes[size_t(leaf)];
        md << "| " << leaf << " | " << fixed(s.rho0, 2) << " - " << fixed(s.rho1, 2) << " | " << fixed(s.phi0, 2) << " - "
           << fixed(s.phi1, 2) << " | " << s.samples << " | " << s.basis.q << " | "
           << (s.coupled.dimension() > 0 ? std::to_string(s.coupled.q) : std::string("-")) << " |\n";
    }
    md << "\nLikeness between neighbouring sectors:\n\n| a | b | L |\n|---|---|---|\n";
    for (const auto& n : r.partition.neighbours()) md << "| " << n.a << " | " << n.b << " | " << likenessText(n.likeness) << " |\n";
    md << "\n## Results (the seed's table)\n\n"
       << "Both cases: " << options.planner << ", the same " << r.queries.size() << " held-out queries (each a demonstration's first mapped sample, walking in, to its "
       << (options.goal == experiments::MobileBaseStudyOptions::Goal::Grasp ? "grasp, its last sample" : "pre-grasp, where its reach begins")
       << "), " << options.runs << " runs per case (query = run mod "
       << r.queries.size() << ", seed " << options.seed << " + run / " << r.queries.size() << "), time limit "
       << fixed(options.timeLimit, 1) << " s, motions checked every " << r.motionResolution << " rad of the joints and "
       << r.motionResolution << " m of the base (" << planning::motionCheckOrderDescription(options.motionOrder)
       << "). Classic: the full 15-D space, uniform samples. Proposed: "
       << (r.training.pca() == synergy::SectorPca::BaseAndArms
               ? "samples drawn where the demonstrations were (a sector with its share of their samples, then base position, yaw "
                 "relative to facing the table and arms together in its base-and-arms box), every step's arms those of its sector's "
                 "box point closest to its base, yaw and arms (the base kept)"
           : r.training.pca() == synergy::SectorPca::PositionAndArms
               ? "samples drawn where the demonstrations were (a sector with its share of their samples, then base position and arms "
                 "together in its base-and-arms box, the yaw uniform), every step's arms those of its sector's box point closest to "
                 "its base and arms (the base kept)"
               : "the arms in the B_p of the sector the base is in (samples and every step projected)")
       << "; the boxes drawn from "
       << sectorDrawText(options.sectorDraw, options.sectorKernelWidth, r.training)
       << ". Motions between two sectors: " << fixed(100 * proposed.sectorChangeMotionShare, 1) << "% of the proposed planner's motions, "
       << fixed(100 * proposed.sectorChangeValidRate, 1) << "% of them free, " << fixed(100 * proposed.sectorChangeCheckShare, 1)
       << "% of its collision checks. Times, counts and lengths over solved runs; "
       << "arm path length = sum of |delta theta| of the 12 arm joints.\n\n"
       << "| planner | success | time [s] mean / median | iterations mean / median | collision checks mean / median | "
          "valid segments [%] mean / median | arm path [rad] mean / median | base path [m] mean / median |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const auto* c : {&proposed, &classic})
        md << "| " << (c == &proposed ? "proposed (sectors' B_p)" : "RRT-Connect (15-D)") << " | " << fixed(100 * c->successRate, 0)
           << "% (" << c->solved << "/" << c->runs << ") | " << fixed(c->time.mean, 3) << " / " << fixed(c->time.median, 3) << " | "
           << fixed(c->iterations.mean, 0) << " / " << fixed(c->iterations.median, 0) << " | " << fixed(c->checks.mean, 0) << " / "
           << fixed(c->checks.median, 0) << " | " << fixed(c->validSegments.mean, 2) << " / " << fixed(c->validSegments.median, 2)
           << " | " << fixed(c->length.mean, 3) << " / " << fixed(c->length.median, 3) << " | " << fixed(c->basePath.mean, 3) << " / "
           << fixed(c->basePath.median, 3) << " |\n";
    md << "| seed 000, proposed | 100% | 2.923 | 290 | 2156 | 74.09 | 4.378 | - |\n"
       << "| seed 000, RRT-Connect | 100% | 11.378 | 1940 | 6532 | 63.32 | 4.731 | - |\n\n"
       << "Median time ratio classic / proposed: " << fixed(summary.value("speedup_median_time", 0.0), 2)
       << " (seed: 3.89). Per-run records: `runs.csv`; figures: `summary.json`.\n\n"
       << "Checking the returned path alone at the resolution takes (median) " << fixed(proposed.pathChecks.median, 0)
       << " configurations for the proposed planner and " << fixed(classic.pathChecks.median, 0) << " for RRT-Connect; the straight "
       << "segment between a query's start and goal " << fixed(r.medianStraightChecks(), 0)
       << " (no path between them checks fewer: a path's steps are at least its largest coordinate change over the resolution).\n";
    // the seed's shape, checked on these figures
    auto yesNo = [](bool b) { return b ? "yes" : "no"; };
    md << "\nThe seed's shape on these runs: both 100% successful: " << yesNo(classic.successRate == 1.0 && proposed.successRate == 1.0)
       << "; proposed faster (median): " << yesNo(proposed.time.median < classic.time.median)
       << "; fewer iterations: " << yesNo(proposed.iterations.median < classic.iterations.median)
       << "; fewer collision checks: " << yesNo(proposed.checks.median < classic.checks.median)
       << "; higher valid-segment rate: " << yesNo(proposed.validSegments.mean > classic.validSegments.mean)
       << "; arm path no longer: " << yesNo(proposed.length.median <= classic.length.median) << ".\n";
    // stopped runs (Ctrl-C) are not a whole report: INCOMPLETE.md stays, README.md is not written
    if (!r.cancelled) folder.finish(md.str());
    printJson({{"out", out},
               {"report", (fs::path(out) / (r.cancelled ? "INCOMPLETE.md" : "README.md")).string()},
               {"complete", !r.cancelled},
               {"sectors", r.partition.leaves().size()},
               {"classic_median_time_s", classic.time.median},
               {"proposed_median_time_s", proposed.time.median},
               {"speedup_median_time", summary.value("speedup_median_time", 0.0)},
               {"classic_success_rate", classic.successRate},
               {"proposed_success_rate", proposed.successRate}});
    return r.cancelled ? kExitFailed : kExitSuccess;
}

}  // namespace sinergia::cli
