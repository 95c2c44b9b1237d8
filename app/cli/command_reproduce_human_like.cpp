// sinergia-cli reproduce --study human-like-ik: seed 002's circle experiment on virtual subjects.

#include "app/cli/cli_args.h"
#include "app/cli/cli_output.h"
#include "app/cli/report_folder.h"
#include "app/cli/commands.h"
#include "widgets/plots/motion_plots.h"
#include "widgets/plots/plot_canvas.h"
#include "core/common/atomic_file.h"
#include "core/common/input_limits.h"
#include "core/common/version.h"
#include "core/motion/arm_scene_loader.h"
#include "core/experiments/human_like_ik_study.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace sinergia::cli {
namespace {
namespace fs = std::filesystem;
using experiments::kHumanLikeIkMethods;

// the seed's Table 6 means, for the report
const std::vector<std::vector<double>> kSeedTable6 = {{0.9763, 0.9725, 0.9821, 0.9719, 0.9804},
                                                      {0.9378, 0.9368, 0.9384, 0.9406, 0.9356},
                                                      {0.9067, 0.9105, 0.9136, 0.9161, 0.9089},
                                                      {0.8623, 0.6823, 0.6845, 0.6851, 0.6739}};

void writeFigures(const std::string& out, const motion::ArmModel& arm, const experiments::HumanLikeIkStudyResult& r, size_t shownTrial)
{
    // Fig. 10: mean similarity per subject and method, SD whiskers
    std::vector<std::string> names;
    for (const auto& s : r.subjects) names.push_back(s.name);
    std::vector<std::vector<double>> means(kHumanLikeIkMethods.size()), sds(kHumanLikeIkMethods.size());
    double lowest = 1.0;
    for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m)
        for (size_t s = 0; s < r.subjects.size(); ++s) {
            means[m].push_back(r.similarity[s][m].mean);
            sds[m].push_back(r.similarity[s][m].sd);
            lowest = std::min(lowest, r.similarity[s][m].mean - r.similarity[s][m].sd);
        }
    const double yMin = std::max(0.0, std::floor(lowest * 20.0) / 20.0);
    plots::savePng(1000, 520, QString::fromStdString((fs::path(out) / "fig10_similarity.png").string()), [&](QPaintDevice& d) {
        plots::paintGroupedBars(d, "Posture similarity per subject (mean, SD whiskers)", names, kHumanLikeIkMethods, means, sds,
                                "similarity S", yMin, 1.0);
    });
    // Fig. 11: one trial, the similarity over the motion and each joint against the human
    const motion::HumanTrial& trial = r.trials[shownTrial];
    std::vector<double> times;
    for (const auto& t : trial.targets) times.push_back(t.time);
    std::vector<std::vector<double>> similarity;
    for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m) similarity.push_back(r.runs[m][shownTrial].similarity);
    const std::string label = r.subjects[size_t(trial.subject)].name + ", trial " + std::to_string(trial.trial + 1);
    plots::savePng(1000, 520, QString::fromStdString((fs::path(out) / "fig11_similarity.png").string()), [&](QPaintDevice& d) {
        plots::paintLineChart(d, QString::fromStdString("Similarity over the motion: " + label), times, similarity, kHumanLikeIkMethods,
                              "time [s]", "similarity S");
    });
    for (int j = 0; j < motion::kArmDof; ++j) {
        std::vector<std::vector<double>> curves(1);
        for (const auto& q : trial.joints) curves[0].push_back(q[j]);
        std::vector<std::string> legend = {"human"};
        for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m) {
            curves.emplace_back();
            for (const auto& f : r.runs[m][shownTrial].result.frames) curves.back().push_back(f.q[j]);
            legend.push_back(kHumanLikeIkMethods[m]);
        }
        const std::string file = "fig11_theta" + std::to_string(j + 1) + ".png";
        plots::savePng(1000, 420, QString::fromStdString((fs::path(out) / file).string()), [&](QPaintDevice& d) {
            plots::paintLineChart(d, QString::fromStdString("theta" + std::to_string(j + 1) + " (" + arm.joints()[size_t(j)].name + "): " + label),
                                  times, curves, legend, "time [s]", "rad");
        });
    }
    // the shown trial as numbers
    std::ostringstream csv;
    csv << std::setprecision(8) << "time";
    for (const auto& m : kHumanLikeIkMethods) csv << ",S_" << m;
    for (int j = 0; j < motion::kArmDof; ++j) {
        csv << ",human_theta" << j + 1;
        for (const auto& m : kHumanLikeIkMethods) csv << "," << m << "_theta" << j + 1;
    }
    csv << "\n";
    for (size_t k = 0; k < times.size(); ++k) {
        csv << times[k];
        for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m) csv << "," << similarity[m][k];
        for (int j = 0; j < motion::kArmDof; ++j) {
            csv << "," << trial.joints[k][j];
            for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m) csv << "," << r.runs[m][shownTrial].result.frames[k].q[j];
        }
        csv << "\n";
    }
    writeFileAtomically((fs::path(out) / "fig11_trial.csv").string(), csv.str());
}

}  // namespace

int runReproduceHumanLikeIk(const std::vector<std::string>& args)
{
    CliArgs cli(args, {{"out", "subjects", "trials", "seed", "epochs"}, {}, {}, 0, 1,
                       "sinergia-cli reproduce [SCENE] --study human-like-ik --out DIR [--subjects 5] [--trials 5] [--seed 1] "
                       "[--epochs 5000]"});
    const std::string scenePath = cli.positionals().empty() ? std::string(SINERGIA_ARM_SCENE) : cli.positionals()[0];
    const std::string out = cli.required("out");
    const motion::ArmScene scene = motion::loadArmScene(scenePath);
    experiments::HumanLikeIkStudyOptions options;
    options.human.subjects = int(cli.integer("subjects", 5, 1, 100));
    options.human.trials = int(cli.integer("trials", 5, 2, 100));
    options.human.seed = std::uint32_t(cli.integer("seed", 1, 0, limits::kMaxSeed));
    options.training.network.seed = options.human.seed;
    options.training.network.maxEpochs = int(cli.integer("epochs", options.training.network.maxEpochs, 1, 1000000));
    ReportFolder folder(out);
    const experiments::HumanLikeIkStudyResult r =
        experiments::runHumanLikeIkStudy(scene, options, [](const std::string& s) { std::cerr << "reproduce: " << s << "\n"; });
    const experiments::HumanLikeIkSummary summary = experiments::summariseHumanLikeIkStudy(r);
    const motion::ArmModel& arm = scene.model;
    const size_t nSubjects = r.subjects.size();
    const size_t shownSubject = summary.shownSubject;
    writeFigures(out, arm, r, summary.shownTrial);
    const double drawingMean = summary.drawingMean, drawingMax = summary.drawingMax;
    std::ostringstream md;
    md << "# Seed 002 reproduced: human-like motion of a 5-DOF arm\n\n"
       << "Made by sinergia-cli " << kVersion << " on `" << scenePath << "`: " << nSubjects << " virtual subjects x "
       << options.human.trials << " trials (seed " << options.human.seed << "), the circle on the wall at "
       << fixed(scene.circle.wallDistance, 3) << " m, radius " << fixed(scene.circle.radius, 3) << " m, " << r.frames
       << " targets per method at " << fixed(scene.circle.rate, 0) << " Hz. IHMP and CMMP are trained leave-one-trial-out: "
       << "trial k of every subject is solved by the models trained on the other trials. Training: "
       << fixed(r.trainingSeconds, 1) << " s for " << r.folds.size() << " folds (the networks: "
       << fixed(r.trainingCpuSeconds, 1) << " s of processor time on one core); the four methods: "
       << fixed(summary.ikMsPerTarget, 3) << " ms per target on average. "
       << "The subjects' hands are " << fixed(1e3 * drawingMean, 1) << " mm from where they aim on average ("
       << fixed(1e3 * drawingMax, 1) << " mm at worst); every method is given the hand poses they reached (FK of their "
       << "measured joints, tremor included).\n\n";

    // Table 6
    md << "## Table 6: posture similarity S (mean / SD over each subject's frames)\n\n| method |";
    for (const auto& s : r.subjects) md << " " << s.name << " |";
    md << " mean of the subjects |\n|---|";
    for (size_t s = 0; s <= nSubjects; ++s) md << "---|";
    md << "\n";
    std::ostringstream csv6;
    csv6 << "method,subject,mean,sd,frames\n";
    for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m) {
        md << "| " << kHumanLikeIkMethods[m] << " |";
        for (size_t s = 0; s < nSubjects; ++s) {
            md << " " << fixed(r.similarity[s][m].mean, 4) << " / " << fixed(r.similarity[s][m].sd, 4) << " |";
            csv6 << kHumanLikeIkMethods[m] << "," << r.subjects[s].name << "," << r.similarity[s][m].mean << "," << r.similarity[s][m].sd
                 << "," << r.similarity[s][m].count << "\n";
        }
        const motion::MeanSd& across = summary.acrossSubjects[m];
        md << " " << fixed(across.mean, 4) << " (SD " << fixed(across.sd, 4) << ") |\n";
    }
    writeFileAtomically((fs::path(out) / "table6_similarity.csv").string(), csv6.str());
    md << "\nThe seed's means (subjects 1-5): ";
    for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m) {
        md << kHumanLikeIkMethods[m] << " ";
        for (size_t s = 0; s < 5; ++s) md << fixed(kSeedTable6[m][s], 4) << (s < 4 ? ", " : "");
        md << (m + 1 < kHumanLikeIkMethods.size() ? "; " : ".\n\n");
    }
    // S scores the postures; whether they put the hand where the subject's was is another question
    md << "Where the hands went (every frame, against the subjects' hand positions; reached: within "
       << fixed(1e3 * options.tolerance, 1) << " mm):\n\n| method | reached | mean error [mm] | largest [mm] |\n|---|---|---|---|\n";
    nlohmann::json reach = nlohmann::json::object();
    for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m) {
        const auto& h = summary.reach[m];
        md << "| " << kHumanLikeIkMethods[m] << " | " << fixed(100 * h.reachedShare, 1) << " % | " << fixed(1e3 * h.meanError, 1) << " | "
           << fixed(1e3 * h.maxError, 1) << " |\n";
        reach[kHumanLikeIkMethods[m]] = {{"reached_share", h.reachedShare}, {"mean_error_m", h.meanError}, {"max_error_m", h.maxError}};
    }
    md << "\nIHMP's joints come from its coupling network and are not corrected onto the target (CMMP, TPE and LNA "
          "hold the hand position as a constraint): S scores its postures whether or not the hand is on the target.\n\n";
    md << "Ordering IHMP > CMMP > TPE > LNA per subject:";
    nlohmann::json subjects = nlohmann::json::array();
    for (size_t s = 0; s < nSubjects; ++s) {
        const auto& breaks = summary.orderingBreaks[s];
        md << " " << r.subjects[s].name << " " << (breaks.empty() ? "holds" : "breaks (" + [&] {
            std::string t;
            for (const auto& b : breaks) t += (t.empty() ? "" : ", ") + b;
            return t;
        }() + ")") << (s + 1 < nSubjects ? ";" : ".\n\n");
        nlohmann::json similarity = nlohmann::json::object();
        for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m)
            similarity[kHumanLikeIkMethods[m]] = {{"mean", r.similarity[s][m].mean}, {"sd", r.similarity[s][m].sd}};
        subjects.push_back({{"name", r.subjects[s].name}, {"similarity", similarity}, {"ordering_holds", breaks.empty()},
                            {"ordering_breaks", breaks}});
    }

    // Table 5
    md << "## Table 5: curve distance D_E per joint (IHMP against the subject, range-normalised)\n\n| joint |";
    for (const auto& s : r.subjects) md << " " << s.name << " |";
    md << " mean |\n|---|";
    for (size_t s = 0; s <= nSubjects; ++s) md << "---|";
    md << "\n";
    std::ostringstream csv5;
    csv5 << "method,subject";
    for (int j = 0; j < motion::kArmDof; ++j) csv5 << ",theta" << j + 1;
    csv5 << "\n";
    nlohmann::json deSubjects = nlohmann::json::array();
    const std::vector<double>& jointMeans = summary.curveDistanceMean[0];
    for (int j = 0; j < motion::kArmDof; ++j) {
        md << "| theta" << j + 1 << " (" << arm.joints()[size_t(j)].name << ") |";
        for (size_t s = 0; s < nSubjects; ++s) md << " " << fixed(r.curveDistance[s][0][j], 4) << " |";
        md << " " << fixed(jointMeans[size_t(j)], 4) << " |\n";
    }
    for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m)
        for (size_t s = 0; s < nSubjects; ++s) {
            csv5 << kHumanLikeIkMethods[m] << "," << r.subjects[s].name;
            for (int j = 0; j < motion::kArmDof; ++j) csv5 << "," << r.curveDistance[s][m][j];
            csv5 << "\n";
        }
    writeFileAtomically((fs::path(out) / "table5_de.csv").string(), csv5.str());
    for (size_t s = 0; s < nSubjects; ++s)
        deSubjects.push_back({{"name", r.subjects[s].name},
                              {"values", std::vector<double>(r.curveDistance[s][0].data(), r.curveDistance[s][0].data() + motion::kArmDof)}});
    md << "\nThe other methods' D_E, mean over the subjects:";
    nlohmann::json deMethods = nlohmann::json::object();
    for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m) {
        const std::vector<double>& mean = summary.curveDistanceMean[m];
        deMethods[kHumanLikeIkMethods[m]] = mean;
        if (m == 0) continue;
        md << " " << kHumanLikeIkMethods[m];
        for (double v : mean) md << " " << fixed(v, 4);
        md << (m + 1 < kHumanLikeIkMethods.size() ? ";" : ".\n\n");
    }

    // diagnostics: the decisions
    md << "## Where the methods lose: the decisions\n\nIHMP and CMMP again, their decisions replaced by the subject's own "
          "labels (level by the HPS on the subject's hand, primitive by the joint groups that move):\n\n"
          "| method | ";
    for (const auto& s : r.subjects) md << s.name << " | ";
    md << "\n|---|";
    for (size_t s = 0; s < nSubjects; ++s) md << "---|";
    md << "\n";
    nlohmann::json labelled = nlohmann::json::object();
    for (size_t k = 0; k < 2; ++k) {
        md << "| " << kHumanLikeIkMethods[k] << " with the labels |";
        nlohmann::json values = nlohmann::json::array();
        for (size_t s = 0; s < nSubjects; ++s) {
            md << " " << fixed(r.labelledSimilarity[s][k].mean, 4) << " / " << fixed(r.labelledSimilarity[s][k].sd, 4) << " |";
            values.push_back({{"mean", r.labelledSimilarity[s][k].mean}, {"sd", r.labelledSimilarity[s][k].sd}});
        }
        labelled[kHumanLikeIkMethods[k]] = values;
        md << "\n";
    }
    // what the labelled runs say about a broken ordering
    md << "\nCMMP with the labels against TPE:";
    for (size_t s = 0; s < nSubjects; ++s)
        md << " " << r.subjects[s].name << " " << (r.labelledSimilarity[s][1].mean >= r.similarity[s][2].mean ? "+" : "")
           << fixed(r.labelledSimilarity[s][1].mean - r.similarity[s][2].mean, 4) << (s + 1 < nSubjects ? ";" : ".");
    md << " IHMP with the labels against IHMP:";
    for (size_t s = 0; s < nSubjects; ++s)
        md << " " << r.subjects[s].name << " " << (r.labelledSimilarity[s][0].mean >= r.similarity[s][0].mean ? "+" : "")
           << fixed(r.labelledSimilarity[s][0].mean - r.similarity[s][0].mean, 4) << (s + 1 < nSubjects ? ";" : ".\n");
    md << "\n| fold (test trial) | IHMP (level, primitive) = label | CMMP primitive = label | epochs (best) | train loss first -> last | "
          "test loss | test hand error [mm] | training [s] |\n|---|---|---|---|---|---|---|---|\n";
    nlohmann::json folds = nlohmann::json::array();
    for (const auto& f : r.folds) {
        const auto& t = f.training;
        md << "| " << f.trial + 1 << " | " << fixed(100 * f.decisionAgreement, 1) << "% | " << fixed(100 * f.pooledAgreement, 1)
           << "% | " << t.epochs << " (" << t.bestEpoch << ") | " << fixed(t.trainLoss.empty() ? 0.0 : t.trainLoss.front(), 4)
           << " -> " << fixed(t.trainLoss.empty() ? 0.0 : t.trainLoss.back(), 5) << " | " << fixed(t.testLoss, 5) << " | "
           << fixed(1e3 * t.testPoseError, 1) << " | " << fixed(t.seconds, 1) << " (CPU " << fixed(t.cpuSeconds, 1) << ") |\n";
        folds.push_back({{"test_trial", f.trial + 1}, {"decision_agreement", f.decisionAgreement},
                         {"pooled_decision_agreement", f.pooledAgreement}, {"epochs", t.epochs}, {"best_epoch", t.bestEpoch},
                         {"train_samples", t.trainSamples}, {"validation_samples", t.validationSamples},
                         {"test_samples", t.testSamples}, {"first_loss", t.trainLoss.empty() ? 0.0 : t.trainLoss.front()},
                         {"last_loss", t.trainLoss.empty() ? 0.0 : t.trainLoss.back()}, {"test_loss", t.testLoss},
                         {"test_hand_error_m", t.testPoseError}, {"seconds", t.seconds}, {"cpu_seconds", t.cpuSeconds},
                         {"labelled_frames", f.labelledFrames}, {"loo_rate_spread", f.looRateSpread}, {"frames_per_model", f.framesPerModel},
                         {"sets_per_model", f.setsPerModel}});
    }
    md << "\nThe decision model's exponential densities (maximum likelihood), checked by leave-one-out: leaving one "
          "frame out moves a rate by at most "
       << fixed(100 * r.folds.front().looRateSpread, 2) << "% in fold 1 (smallest fit: " << r.folds.front().smallestFit
       << " frames).\n";
    md << "\nSets per HPS-MP model in fold 1 (frames labelled with it in brackets):";
    for (int m = 0; m < motion::kModelCount; ++m)
        md << " " << motion::levelName(motion::modelLevel(m)) << "-" << motion::primitiveName(motion::modelPrimitive(m)) << " "
           << r.folds.front().setsPerModel[size_t(m)] << " (" << r.folds.front().framesPerModel[size_t(m)] << ")"
           << (m + 1 < motion::kModelCount ? "," : ".\n\n");

    md << "## Figures\n\nFig. 10, the similarity per subject:\n\n![fig10](fig10_similarity.png)\n\nFig. 11, "
       << r.subjects[shownSubject].name << ", trial 1: the similarity of each method over the motion, then each joint against "
       << "the subject (numbers in `fig11_trial.csv`):\n\n![fig11](fig11_similarity.png)\n\n";
    for (int j = 1; j <= motion::kArmDof; ++j) md << "![theta" << j << "](fig11_theta" << j << ".png)\n";
    md << "\n## Table 7\n\nThe subjects' ratings of Pepper's motion: not reproduced (no people here).\n";

    nlohmann::json summaryJson = {
        {"study", "human-like-ik"},
        {"version", kVersion},
        {"scene", scenePath},
        {"config", {{"subjects", nSubjects}, {"trials", options.human.trials}, {"seed", options.human.seed},
                    {"max_epochs", options.training.network.maxEpochs}, {"tolerance_m", options.tolerance}}},
        {"methods", kHumanLikeIkMethods},
        {"subjects", subjects},
        {"d_e", {{"method", "IHMP"}, {"joints", arm.jointNames()}, {"subjects", deSubjects}, {"mean", jointMeans},
                 {"mean_by_method", deMethods}}},
        {"with_labelled_decisions", labelled},
        {"folds", folds},
        {"training_seconds", r.trainingSeconds},
        {"training_cpu_seconds", r.trainingCpuSeconds},
        {"drawing_error_m", {{"mean", drawingMean}, {"max", drawingMax}}},
        {"ik_ms_per_target", summary.ikMsPerTarget},
        {"reach", reach},
        {"table7", "not reproduced"}};
    writeFileAtomically((fs::path(out) / "summary.json").string(), summaryJson.dump(2) + "\n");
    folder.finish(md.str());
    printJson({{"out", out}, {"report", (fs::path(out) / "README.md").string()}, {"summary", (fs::path(out) / "summary.json").string()},
               {"training_seconds", r.trainingSeconds}, {"training_cpu_seconds", r.trainingCpuSeconds}});
    return kExitSuccess;
}

}  // namespace sinergia::cli
