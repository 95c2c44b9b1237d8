#pragma once

#include "core/motion/ihmp.h"
#include "core/motion/least_norm_ik.h"
#include "core/motion/similarity.h"
#include "core/motion/virtual_human.h"

#include <functional>
#include <string>
#include <vector>

namespace sinergia::motion {

/// The circle experiment of seed 002 S5.2-5.3 on virtual subjects (SEED_SPECS S6.8-6.13).
struct HumanLikeStudyOptions {
    VirtualHumanOptions human;
    IhmpTrainOptions training;
    PotentialEnergyOptions energy;   ///< TPE and CMMP; `rest` is set to the scene's hanging posture
    LeastNormOptions leastNorm;
    double tolerance = 5e-3;         ///< a target is reached within this distance, every method [m]
};

/// The compared methods, in the order of Table 6.
inline const std::vector<std::string> kStudyMethods = {"IHMP", "CMMP", "TPE", "LNA"};

/// One method on one trial.
struct StudyRun {
    ArmIkResult result;
    std::vector<double> similarity;  ///< S per frame (eq. 23)
};

/// One leave-one-trial-out fold: trained on every subject's other trials, tested on trial `trial`.
struct StudyFold {
    int trial = 0;
    CouplingTrainReport training;
    size_t labelledFrames = 0;
    std::array<int, kModelCount> framesPerModel{};
    std::array<int, kModelCount> setsPerModel{};
    double decisionAgreement = 0.0;  ///< share of test frames where IHMP's (level, primitive) is the human's label
    double pooledAgreement = 0.0;    ///< the same for CMMP's primitive against the eight-primitive label
    /// The leave-one-out check of the decision model's marginals: the largest relative change of a
    /// rate when one frame is left out, and the smallest sample a marginal was fitted on.
    double looRateSpread = 0.0;
    size_t smallestFit = 0;
};

struct HumanLikeStudyResult {
    std::vector<VirtualSubject> subjects;
    std::vector<HumanTrial> trials;                 ///< subject-major
    std::vector<std::vector<StudyRun>> runs;        ///< [method][trial], methods as kStudyMethods
    std::vector<StudyFold> folds;
    /// [subject][method]: mean and SD of the per-frame S over the subject's trials (Table 6).
    std::vector<std::vector<MeanSd>> similarity;
    /// Diagnostics, [subject][0: IHMP, 1: CMMP]: S with the human's own labels as the decisions.
    std::vector<std::vector<MeanSd>> labelledSimilarity;
    /// [subject][method]: D_E per joint over the subject's frames (Table 5 is IHMP's).
    std::vector<std::vector<ArmVector>> curveDistance;
    double trainingSeconds = 0.0;     ///< all folds, wall clock (labels, decision models, network)
    double trainingCpuSeconds = 0.0;  ///< the networks' training, processor time
    double ikSeconds = 0.0;        ///< all methods on all trials
    size_t frames = 0;             ///< targets solved per method
};

/// Records the virtual subjects, trains IHMP (and CMMP's pooled network) per fold, runs the four
/// methods on every trial from its hanging start and scores them against the subject.
/// @throws InputError when there are fewer than two trials per subject (nothing to train on).
HumanLikeStudyResult runHumanLikeStudy(const ArmScene& scene, const HumanLikeStudyOptions& options,
                                       const std::function<void(const std::string&)>& progress = {});

}  // namespace sinergia::motion
