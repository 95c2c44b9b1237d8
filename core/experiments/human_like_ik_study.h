#pragma once

#include "core/motion/ihmp.h"
#include "core/motion/least_norm_ik.h"
#include "core/motion/similarity.h"
#include "core/motion/virtual_human.h"

#include <functional>
#include <string>
#include <vector>

namespace sinergia::experiments {

/// The circle experiment of seed 002 S5.2-5.3 on virtual subjects (SEED_SPECS S6.8-6.13):
/// `sinergia-cli reproduce --study human-like-ik` and the window's arm workspace.
struct HumanLikeIkStudyOptions {
    motion::VirtualHumanOptions human;
    motion::IhmpTrainOptions training;
    motion::PotentialEnergyOptions energy;  ///< TPE and CMMP; `rest` is set to the scene's hanging posture
    motion::LeastNormOptions leastNorm;
    double tolerance = 5e-3;                ///< a target is reached within this distance, every method [m]
};

/// The compared methods, in the order of Table 6.
inline const std::vector<std::string> kHumanLikeIkMethods = {"IHMP", "CMMP", "TPE", "LNA"};

/// One method on one trial.
struct StudyRun {
    motion::ArmIkResult result;
    std::vector<double> similarity;  ///< S per frame (eq. 23)
};

/// One leave-one-trial-out fold: trained on every subject's other trials, tested on trial `trial`.
struct StudyFold {
    int trial = 0;
    motion::CouplingTrainReport training;
    size_t labelledFrames = 0;
    std::array<int, motion::kModelCount> framesPerModel{};
    std::array<int, motion::kModelCount> setsPerModel{};
    double decisionAgreement = 0.0;  ///< share of test frames where IHMP's (level, primitive) is the human's label
    double pooledAgreement = 0.0;    ///< the same for CMMP's primitive against the eight-primitive label
    /// The leave-one-out check of the decision model's marginals: the largest relative change of a
    /// rate when one frame is left out, and the smallest sample a marginal was fitted on.
    double looRateSpread = 0.0;
    size_t smallestFit = 0;
};

struct HumanLikeIkStudyResult {
    std::vector<motion::VirtualSubject> subjects;
    std::vector<motion::HumanTrial> trials;          ///< subject-major
    std::vector<std::vector<StudyRun>> runs;         ///< [method][trial], methods as kHumanLikeIkMethods
    std::vector<StudyFold> folds;
    /// [subject][method]: mean and SD of the per-frame S over the subject's trials (Table 6).
    std::vector<std::vector<motion::MeanSd>> similarity;
    /// Diagnostics, [subject][0: IHMP, 1: CMMP]: S with the human's own labels as the decisions.
    std::vector<std::vector<motion::MeanSd>> labelledSimilarity;
    /// [subject][method]: D_E per joint over the subject's frames (Table 5 is IHMP's).
    std::vector<std::vector<motion::ArmVector>> curveDistance;
    double trainingSeconds = 0.0;     ///< all folds, wall clock (labels, decision models, network)
    double trainingCpuSeconds = 0.0;  ///< the networks' training, processor time
    double ikSeconds = 0.0;           ///< all methods on all trials
    size_t frames = 0;                ///< targets solved per method
};

/// Records the virtual subjects, trains IHMP (and CMMP's pooled network) per fold, runs the four
/// methods on every trial from its hanging start and scores them against the subject.
/// @throws InputError when there are fewer than two trials per subject (nothing to train on).
HumanLikeIkStudyResult runHumanLikeIkStudy(const motion::ArmScene& scene, const HumanLikeIkStudyOptions& options,
                                           const std::function<void(const std::string&)>& progress = {});

/// The demonstrations of fold `fold`: every trial whose index is not `fold` (-1: all of them).
std::vector<motion::Demonstration> foldDemonstrations(const std::vector<motion::HumanTrial>& trials, int fold);

/// The models of fold `fold` as the study trains them: on foldDemonstrations(trials, fold), the
/// network seeded options.training.network.seed + fold (fold -1: every trial, the seed itself).
/// `progress` and `stop` as motion::trainIhmp's.
motion::IhmpModel trainStudyFold(const motion::ArmScene& scene, const std::vector<motion::HumanTrial>& trials, int fold,
                                 const HumanLikeIkStudyOptions& options,
                                 const std::function<void(int epoch, double loss)>& progress = {}, const StopToken& stop = {});

/// The four methods (kHumanLikeIkMethods' order) on one trial from its first posture, with the
/// options' tolerances and TPE's rest at the scene's hanging posture, each scored by S per frame.
std::vector<StudyRun> solveStudyTrial(const motion::ArmScene& scene, const motion::IhmpModel& model, const motion::HumanTrial& trial,
                                      const HumanLikeIkStudyOptions& options);

/// What the report says about a study beyond its tables.
struct HumanLikeIkSummary {
    size_t shownSubject = 0;  ///< Fig. 11's subject: the second (the seed's subject 2), or the only one
    size_t shownTrial = 0;    ///< index into the result's trials of that subject's first trial
    double drawingMean = 0.0, drawingMax = 0.0;  ///< the subjects' hands from where they aimed [m]
    /// [method]: mean and SD over the subjects of their mean S (Table 6's last column).
    std::vector<motion::MeanSd> acrossSubjects;
    /// [subject]: the methods out of IHMP > CMMP > TPE > LNA, as "A <= B" (empty: it holds).
    std::vector<std::vector<std::string>> orderingBreaks;
    /// [method][joint]: D_E per joint, mean over the subjects (index 0, IHMP, is Table 5's mean column).
    std::vector<std::vector<double>> curveDistanceMean;
    double ikMsPerTarget = 0.0;  ///< mean over the four methods [ms]
    /// [method]: where its hand went against the subjects' hand positions, over every frame: the
    /// share within the study's tolerance, the mean and the largest position error [m]. S scores
    /// the posture alone; this says whether the posture puts the hand on the target.
    struct Reach {
        double reachedShare = 0.0, meanError = 0.0, maxError = 0.0;
    };
    std::vector<Reach> reach;
};

HumanLikeIkSummary summariseHumanLikeIkStudy(const HumanLikeIkStudyResult& result);

}  // namespace sinergia::experiments
