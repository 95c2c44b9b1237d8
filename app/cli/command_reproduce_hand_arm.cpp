// sinergia-cli reproduce --study hand-arm: seed 000's "Including hand movements" on the bundled
// hand-arm scene, as a report folder (README.md, PNG figures, bases, summary.json).

#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/report_folder.h"
#include "app/cli/commands.h"
#include "widgets/plots/motion_plots.h"
#include "widgets/plots/plot_canvas.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/json_file.h"
#include "core/common/version.h"
#include "core/experiments/hand_arm_study.h"
#include "core/hands/glove_recording.h"
#include "core/scene/scene.h"
#include "core/scene/scene_loader.h"
#include "core/synergy/synergy_basis.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

namespace sinergia::cli {
namespace {
namespace fs = std::filesystem;
using experiments::HandArmCase;

// seed 000's "Accumulated variance" table (rows k = 1 ... 7) and results table, for the report
const double kSeedVariance[7][5] = {{65.575, 79.474, 64.234, 63.280, 88.568}, {77.795, 86.125, 81.877, 84.238, 91.955},
                                    {84.586, 91.442, 88.091, 91.428, 94.921}, {90.316, 94.015, 92.225, 94.377, 96.606},
                                    {93.260, 96.229, 95.108, 96.394, 97.676}, {95.996, 97.665, 96.781, 97.664, 98.685},
                                    {97.262, 98.315, 97.850, 98.569, 99.160}};

nlohmann::json caseJson(const HandArmCase& c)
{
    nlohmann::json j = {{"planner", c.planner},
                        {"runs", c.runs},
                        {"solved", c.solved},
                        {"success_rate", c.successRate},
                        {"valid_motion_rate", c.validRate.median / 100.0},
                        {"mean_valid_motion_rate", c.validRate.mean / 100.0},
                        {"goals_reached", c.goalsReached}};
    experiments::putRunFigures(j, c);
    putSpread(j, "human_likeness", c.humanLikeness);
    putSpread(j, "human_likeness_hand", c.handLikeness);
    putSpread(j, "path_collision_checks", c.pathChecks);
    return j;
}

/// "b < c < a" style checks of the seed's shape; each entry names what failed.
std::vector<std::string> shapeBreaks(const std::vector<HandArmCase>& cases)
{
    const HandArmCase &a = cases[0], &b = cases[1], &c = cases[2];
    std::vector<std::string> breaks;
    auto below = [&](const char* what, double pb, double pc, double pa) {
        if (!(pb < pc && pc < pa)) breaks.push_back(std::string(what) + ": proper < mismatched < classic does not hold");
    };
    auto above = [&](const char* what, double pb, double pc, double pa) {
        if (!(pb > pc && pc > pa)) breaks.push_back(std::string(what) + ": proper > mismatched > classic does not hold");
    };
    below("median time", b.time.median, c.time.median, a.time.median);
    below("median iterations", b.iterations.median, c.iterations.median, a.iterations.median);
    below("median collision checks", b.checks.median, c.checks.median, a.checks.median);
    below("median length", b.length.median, c.length.median, a.length.median);
    above("valid motion rate", b.validRate.median, c.validRate.median, a.validRate.median);
    above("median Q_P", b.humanLikeness.median, c.humanLikeness.median, a.humanLikeness.median);
    if (b.successRate < 1.0 || c.successRate < 1.0) breaks.push_back("success: the proposed cases are not both 100%");
    return breaks;
}

void writeFigures(const std::string& out, const experiments::HandArmStudyResult& r)
{
    // the variance table as curves
    std::vector<double> k;
    for (Eigen::Index i = 0; i < r.synergies.accumulatedVariance.rows(); ++i) k.push_back(double(i + 1));
    std::vector<std::vector<double>> curves;
    std::vector<std::string> names = {"pre-grasp"};
    for (const auto& f : r.synergies.grouping.names) names.push_back(f);
    for (Eigen::Index c = 0; c < r.synergies.accumulatedVariance.cols(); ++c) {
        curves.emplace_back();
        for (Eigen::Index i = 0; i < r.synergies.accumulatedVariance.rows(); ++i) curves.back().push_back(100 * r.synergies.accumulatedVariance(i, c));
    }
    plots::savePng(1000, 520, QString::fromStdString((fs::path(out) / "variance.png").string()), [&](QPaintDevice& d) {
        plots::paintLineChart(d, "Accumulated variance of the hand synergies", k, curves, names, "synergies k", "accumulated variance [%]");
    });
    // the phase split: ln L against tau per type
    std::vector<std::vector<double>> splits;
    std::vector<std::string> types;
    for (const auto& s : r.synergies.splits) {
        splits.push_back(s.logLikenesses);
        types.push_back(hands::graspTypes()[size_t(s.graspType)].name);
    }
    if (!r.synergies.splits.empty())
        plots::savePng(1000, 520, QString::fromStdString((fs::path(out) / "phase_split.png").string()), [&](QPaintDevice& d) {
            plots::paintLineChart(d, "Likeness of the two phases against the split", r.synergies.splits.front().taus, splits, types,
                                  "split tau (normalised time)", "ln L(pre-grasp, grasp)");
        });
    // the medians of the three cases, each relative to classic RRT-Connect
    const std::vector<std::string> groups = {"time", "iterations", "checks", "length", "valid rate", "Q_P"};
    std::vector<std::vector<double>> means, sds;
    std::vector<std::string> series;
    const HandArmCase& a = r.cases[0];
    auto ratio = [](double x, double y) { return y > 0 ? x / y : 0.0; };
    for (const auto& c : r.cases) {
        series.push_back(c.name);
        means.push_back({ratio(c.time.median, a.time.median), ratio(c.iterations.median, a.iterations.median), ratio(c.checks.median, a.checks.median),
                         ratio(c.length.median, a.length.median), ratio(c.validRate.median, a.validRate.median),
                         ratio(c.humanLikeness.median, a.humanLikeness.median)});
        sds.push_back(std::vector<double>(groups.size(), 0.0));
    }
    double top = 1.0;
    for (const auto& m : means)
        for (double v : m) top = std::max(top, v);
    plots::savePng(1000, 520, QString::fromStdString((fs::path(out) / "planning.png").string()), [&](QPaintDevice& d) {
        plots::paintGroupedBars(d, "Medians relative to classic RRT-Connect", groups, series, means, sds, "ratio to classic", 0.0, top * 1.1);
    });
}

/// "index +0.42, thumb +0.10" (each closed that fraction of its mean closing motion further), or "none".
std::string digitsOnObject(const experiments::GraspGoal& goal)
{
    std::string out;
    for (int d = 0; d < hands::kDigits; ++d)
        if (goal.onObject[size_t(d)]) out += (out.empty() ? "" : ", ") + std::string(hands::digitName(d)) + " +" + fixed(goal.closedPast[size_t(d)], 2);
    return out.empty() ? "none" : out;
}

}  // namespace

int runReproduceHandArm(const std::vector<std::string>& args, const Services& services)
{
    CliArgs cli(args, {{"out", "runs", "time-limit", "seed", "operators", "repetitions", "glove", "families", "steer", "range", "motion-order", "goal-hand", "metric"}, {}, {"ablation"},
                       0, 1,
                       "sinergia-cli reproduce [SCENE] --study hand-arm --out DIR [--runs 20] [--time-limit 60] [--seed 1] "
                       "[--operators 3] [--repetitions 4] [--glove glove.csv] [--families families.csv] [--steer 0.5] [--range 0.2] [--motion-order halving|in-order] [--goal-hand contact|mean] [--metric radians|ranges] [--ablation]\n"
                       "  SCENE: a hand-arm scene (default scenes/hand_arm/scene.yaml); --glove: imported CyberGlove demonstrations\n"
                       "  instead of the virtual glove (--seed, --operators, --repetitions); --families: grasp_type,family CSV\n"
                       "  --ablation: five more cases, SynergyRRTConnect without synergies (unguided: one tree per goal and the\n"
                       "  alternating connect alone), with the proper synergies but uniform samples (proper_uniform), with the goal\n"
                       "  trees extending in turn (proper_in_turn), with connections that fail when a tree is trapped\n"
                       "  (proper_fail_trapped), and with both (proper_s47: SEED_SPECS S4.7 as written)\n"
                       "  --goal-hand: contact (default) closes each digit the family's mean posture leaves short of the object on\n"
                       "  until it would touch it; mean keeps the mean posture\n"
                       "  --metric: ranges measures distances (nearest nodes, --range) over the joints each divided by its range;\n"
                       "  radians (default) in rad\n"});
    const std::string scenePath = cli.positionals().empty() ? std::string(SINERGIA_HAND_ARM_SCENE) : cli.positionals()[0];
    const std::string out = cli.required("out");
    const auto scene = scene::loadScene(scenePath);
    experiments::HandArmStudyOptions options;
    options.runs = int(cli.integer("runs", 20, 1, limits::kMaxQueries));
    options.timeLimit = cli.number("time-limit", 60.0, limits::kMinTimeLimit, limits::kMaxTimeLimit);
    options.glove.seed = std::uint32_t(cli.integer("seed", 1, 0, limits::kMaxSeed));
    options.glove.operators = int(cli.integer("operators", 3, 1, limits::kMaxOperators));
    options.glove.repetitions = int(cli.integer("repetitions", 4, 1, 1000));
    options.steer = cli.number("steer", 0.5, 0.0, 1.0);
    options.range = cli.number("range", 0.2, 0.01, 10.0);
    options.motionOrder = readMotionOrder(cli);
    options.metric = readMetric(cli);
    options.ablation = cli.flag("ablation");
    options.goalHand = experiments::graspHandFromName(cli.option("goal-hand").value_or("contact"), "--goal-hand");
    if (auto glove = cli.option("glove")) {
        // a recording given: the virtual glove's options would be ignored
        for (const char* virtualOnly : {"seed", "operators", "repetitions"})
            if (cli.option(virtualOnly))
                throw InputError("", 0, std::string("--") + virtualOnly, "sets the virtual glove; --glove gives the recording instead");
        options.recording = hands::readGloveCsv(*glove);
    }
    if (auto families = cli.option("families")) options.families = hands::readGraspFamilies(*families);
    ReportFolder folder(out);
    const experiments::HandArmStudyResult r =
        experiments::runHandArmStudy(*scene, services.planners, options, [](const std::string& s) { std::cerr << "reproduce: " << s << "\n"; });
    writeFigures(out, r);
    const auto& syn = r.synergies;
    synergy::writeBasisJson((fs::path(out) / "pre_grasp.basis.json").string(), syn.preGrasp);
    for (const auto& f : syn.families) synergy::writeBasisJson((fs::path(out) / (f.name + ".basis.json")).string(), f);
    hands::writeGraspFamilies((fs::path(out) / "families.csv").string(), syn.grouping);

    std::ostringstream md;
    md << "# Seed 000 reproduced: hand-arm grasping with synergies\n\n"
       << "Made by sinergia-cli " << kVersion << " on `" << scenePath << "` (" << std::thread::hardware_concurrency()
       << " hardware threads; one run at a time, one planner thread). Demonstrations: "
       << (options.recording ? "imported from --glove" : std::to_string(options.glove.operators) + " virtual operators x " +
                                                             std::to_string(options.glove.repetitions) + " repetitions x 15 grasp types, seed " +
                                                             std::to_string(options.glove.seed))
       << ", " << r.recording.samples.size() << " glove samples at " << fixed(r.recording.rate, 0) << " Hz; mapped "
       << r.mapping.mapped << " (" << r.mapping.unreachable << " unreachable), " << r.mapping.splits << " runs split inside a "
       << "demonstration, largest joint step in a run " << fixed(r.mapping.largestStep, 3) << " rad; fingertip mapping error "
       << "(mean / max, mm): ";
    for (int d = 0; d < hands::kDigits; ++d)
        md << hands::digitName(d) << " " << fixed(1e3 * r.mapping.tipErrorMean[size_t(d)], 1) << " / " << fixed(1e3 * r.mapping.tipErrorMax[size_t(d)], 1)
           << (d + 1 < hands::kDigits ? ", " : ".");
    md << " Demonstrations and synergies took " << fixed(r.demonstrationSeconds, 1) << " s, planning " << fixed(r.planningSeconds, 1) << " s.\n\n";

    md << "## Accumulated variance (seed 000's \"Synergies\" table)\n\nThe 16 Allegro joints; pre-grasp pooled over every type, "
          "grasp phase pooled per family. In brackets: seed 000's values.\n\n| k | pre-grasp |";
    for (const auto& f : syn.grouping.names) md << " " << f << " |";
    md << "\n|---|---|";
    for (size_t f = 0; f < syn.grouping.names.size(); ++f) md << "---|";
    md << "\n";
    for (Eigen::Index k = 0; k < syn.accumulatedVariance.rows(); ++k) {
        md << "| " << k + 1 << " |";
        for (Eigen::Index c = 0; c < syn.accumulatedVariance.cols(); ++c) {
            md << " " << fixed(100 * syn.accumulatedVariance(k, c), 3) << " %";
            if (k < 7 && c < 5 && syn.grouping.names.size() == 4) md << " (" << fixed(kSeedVariance[k][c], 3) << " %)";
            md << " |";
        }
        md << "\n";
    }
    md << "| q (95%) |";
    for (int q : syn.q) md << " " << q << " |";
    md << "\n\nSeed 000: q = 6 for pre-grasp, 5, 5, 5 and 4 for the families.\n\n";

    md << "## Phase split per grasp type\n\nThe split tau minimises the likeness between z = [t^, h, dh/dt] before and after it "
          "(each coordinate standardised per type; candidates 0.20 ... 0.80). Figure: `phase_split.png`.\n\n"
          "| grasp type | family | tau | ln L at tau | samples |\n|---|---|---|---|---|\n";
    for (const auto& s : syn.splits)
        md << "| " << hands::graspTypes()[size_t(s.graspType)].label << " | " << syn.grouping.names[size_t(syn.grouping.familyOf[size_t(s.graspType)])]
           << " | " << fixed(s.tau, 2) << " | " << fixed(s.logLikeness, 2) << " | " << s.samples << " |\n";
    md << "\n## Clustering check\n\nThe types' grasp-phase bases clustered by D = 1 - L (average linkage, "
       << syn.grouping.names.size() << " clusters): the clusters match the families for " << fixed(100 * syn.clustering.agreement, 0)
       << "% of the types under the best matching (Rand index " << fixed(syn.clustering.randIndex, 2) << ").\n\n| grasp type | family | cluster |\n|---|---|---|\n";
    for (size_t t = 0; t < syn.clustering.cluster.size(); ++t)
        if (syn.clustering.cluster[t] >= 0)
            md << "| " << hands::graspTypes()[t].label << " | " << syn.grouping.names[size_t(syn.grouping.familyOf[t])] << " | "
               << syn.clustering.cluster[t] + 1 << " |\n";

    md << "\n## Planning: classic RRT-Connect against the synergy-guided planner\n\nThe right arm-hand (22 joints) from home with "
          "the hand at its mean of the first 5% of pre-grasp samples to any of the grasp goals on `" << options.object << "` (one per family "
          "whose goal is collision-free: the palm as the demonstrations approach, turned about the object's vertical axis in 15 degree "
          "steps where that collides, then the fingers tilted down; the hand at "
       << (options.goalHand == experiments::GraspHand::Contact
               ? "the family's mean final posture with every digit that stops short of the object closed on along its closing motion "
                 "until it would touch it (--goal-hand contact)"
               : "the family's mean final posture (--goal-hand mean)")
       << "). " << options.runs << " runs per case (seeds 1 ... " << options.runs << "), " << fixed(options.timeLimit, 0)
       << " s limit, extension " << fixed(options.range, 2)
       << (options.metric == planning::JointMetric::Ranges ? " (distances over the joints each divided by its range, --metric ranges)"
                                                            : " rad")
       << " for every planner, motions checked every "
       << fixed(scene->motionResolution(), 3) << " rad (" << planning::motionCheckOrderDescription(options.motionOrder)
       << "); the proposed planner pulls the hand " << fixed(options.steer, 2)
       << " of the way to the tree's B_q; on the goal side the goal tree nearest each sample extends, and in a connection a tree "
          "whose step is trapped stops while the other goes on alone (`nearest_goal_tree`, `alone_when_trapped`; both off in "
          "proper_s47, SEED_SPECS S4.7 as written). Mismatched: goal k's tree uses family (f(k) + 1) mod F's synergies. Q_P against the "
          "velocity synergies of the mapped demonstrations (22-D, a k-d partition of " << r.partition.leaves().size() << " cells).\n\n"
          "Valid motions: free local motions over attempted ones, an extension refused by its end before its motion is checked "
          "(OMPL's RRTConnect does so on its goal tree) counted as a motion that failed.\n\n"
          "| goal | family | valid | backed off [cm] | approach turned [deg] | fingers tilted down [deg] | digits on the object | straight from the start [rad] | its checks |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    for (size_t g = 0; g < r.goals.size(); ++g)
        md << "| " << g << " | " << syn.grouping.names[size_t(r.goals[g].family)] << " | " << (r.goals[g].valid ? "yes" : "no: " + r.goals[g].why)
           << " | " << fixed(100 * r.goals[g].backedOff, 0) << " | " << fixed(r.goals[g].azimuth * 180.0 / 3.14159265358979323846, 0)
           << " | " << fixed(r.goals[g].tilt * 180.0 / 3.14159265358979323846, 0) << " | " << digitsOnObject(r.goals[g]) << " | "
           << (r.goals[g].valid ? fixed(r.goals[g].straightLength, 2) + (r.goals[g].straightBlocked.empty() ? ", free" : ", blocked: " + r.goals[g].straightBlocked)
                                : std::string("-"))
           << " | " << (r.goals[g].valid ? std::to_string(r.goals[g].straightChecks) : std::string("-")) << " |\n";
    md << "\n| case | success | time [s] mean / median | iterations | collision checks | valid motions [%] | length [rad] | Q_P [%] | hand Q_P [%] |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& c : r.cases)
        md << "| " << c.name << " (" << c.planner << ") | " << fixed(100 * c.successRate, 0) << " % | " << fixed(c.time.mean, 3) << " / "
           << fixed(c.time.median, 3) << " | " << fixed(c.iterations.mean, 0) << " / " << fixed(c.iterations.median, 0) << " | "
           << fixed(c.checks.mean, 0) << " / " << fixed(c.checks.median, 0) << " | " << fixed(c.validRate.mean, 1) << " / "
           << fixed(c.validRate.median, 1) << " | " << fixed(c.length.mean, 2) << " / " << fixed(c.length.median, 2) << " | "
           << fixed(100 * c.humanLikeness.mean, 1) << " / " << fixed(100 * c.humanLikeness.median, 1) << " | "
           << fixed(100 * c.handLikeness.mean, 1) << " / " << fixed(100 * c.handLikeness.median, 1) << " |\n";
    md << "\nMean / median over the solved runs. Q_P is over the 22 arm-hand joints (the seed's); hand Q_P over the hand's 16 "
          "joints alone, against a partition of the hand's velocities only (SEED_SPECS S4.8's option). Seed 000 (averages): classic 97 %, 51.80 s, 1834 iterations, 32231 checks, 68.3 %, "
          "14.18 rad, 73.6 %; proper 100 %, 6.21 s, 274, 10649, 80.0 %, 7.79 rad, 83.1 %; mismatched 100 %, 11.79 s, 484, 13667, "
          "75.3 %, 8.35 rad, 81.9 %.\n\n";
    const HandArmCase &a = r.cases[0], &b = r.cases[1], &c = r.cases[2];
    auto ratio = [](double x, double y) { return y > 0 ? x / y : 0.0; };
    md << "Median time ratios: classic / proper " << fixed(ratio(a.time.median, b.time.median), 2) << " (seed 8.34), mismatched / proper "
       << fixed(ratio(c.time.median, b.time.median), 2) << " (seed 1.90). Q_P: proper minus classic "
       << fixed(100 * (b.humanLikeness.median - a.humanLikeness.median), 1) << " points (seed 9.5), proper minus mismatched "
       << fixed(100 * (b.humanLikeness.median - c.humanLikeness.median), 1) << " (seed 1.2); hand Q_P: proper minus classic "
       << fixed(100 * (b.handLikeness.median - a.handLikeness.median), 1) << ", proper minus mismatched "
       << fixed(100 * (b.handLikeness.median - c.handLikeness.median), 1) << ".\n\n";
    // what checking a path costs: no path to a goal checks fewer configurations than the straight segment to it
    const std::uint64_t floor = r.straightChecksToNearestGoal();
    md << "Checking the returned path alone takes (median) ";
    for (size_t i = 0; i < r.cases.size(); ++i)
        md << (i ? ", " : "") << r.cases[i].name << " " << fixed(r.cases[i].pathChecks.median, 0);
    md << " configurations; the straight segment from the start to the nearest goal " << floor
       << " (no path to a goal checks fewer): a planner whose path was that segment and that checked nothing else would need "
       << fixed(ratio(a.checks.median, double(floor)), 1) << "x fewer checks than classic.\n\n";
    const auto breaks = shapeBreaks(r.cases);
    if (breaks.empty()) md << "The seed's shape holds: proper < mismatched < classic in time, iterations, checks and length, the reverse in valid motions and Q_P, both proposed cases always succeed.\n";
    else {
        md << "Where the seed's shape does not hold:\n\n";
        for (const auto& line : breaks) md << "- " << line << "\n";
    }
    md << "\nFigures: `variance.png`, `phase_split.png`, `planning.png`. Bases: `pre_grasp.basis.json` and one per family; "
          "`records.json`: every run.\n";

    nlohmann::json records = nlohmann::json::object();
    nlohmann::json summary = {{"study", "hand-arm"},
                              {"version", kVersion},
                              {"scene", scenePath},
                              {"runs", options.runs},
                              {"time_limit_s", options.timeLimit},
                              {"motion_order", planning::motionCheckOrderName(options.motionOrder)},
                              {"metric", planning::jointMetricName(options.metric)},
                              {"range", options.range},
                              {"goal_hand", experiments::graspHandName(options.goalHand)},
                              {"straight_collision_checks", floor},
                              {"q", syn.q},
                              {"phase_split", nlohmann::json::array()},
                              {"clustering", {{"agreement", syn.clustering.agreement}, {"rand_index", syn.clustering.randIndex}}},
                              {"shape_breaks", breaks}};
    for (const auto& s : syn.splits) summary["phase_split"].push_back({{"grasp_type", hands::graspTypes()[size_t(s.graspType)].name}, {"tau", s.tau}});
    // the query itself, so that it can be planned again (plan --start/--goal, Python)
    summary["start"] = std::vector<double>(r.start.data(), r.start.data() + r.start.size());
    summary["goals"] = nlohmann::json::array();
    for (const auto& g : r.goals)
    {
        nlohmann::json digits = nlohmann::json::object();
        for (int d = 0; d < hands::kDigits; ++d)
            digits[hands::digitName(d)] = {{"on_object", g.onObject[size_t(d)]}, {"closed_past_mean", g.closedPast[size_t(d)]}};
        summary["goals"].push_back({{"family", syn.grouping.names[size_t(g.family)]}, {"valid", g.valid}, {"why", g.why}, {"digits", digits},
                                    {"straight_collision_checks", g.straightChecks},
                                    {"q", std::vector<double>(g.q.data(), g.q.data() + g.q.size())}});
    }
    for (const auto& cs : r.cases) {
        summary[cs.name] = caseJson(cs);
        records[cs.name] = cs.records;
    }
    writeFileAtomically((fs::path(out) / "summary.json").string(), summary.dump(2) + "\n");
    writeFileAtomically((fs::path(out) / "records.json").string(), records.dump(1) + "\n");
    folder.finish(md.str());
    printJson({{"out", out}, {"report", (fs::path(out) / "README.md").string()}, {"summary", (fs::path(out) / "summary.json").string()}});
    return kExitSuccess;
}

}  // namespace sinergia::cli
