#include "core/experiments/human_like_ik_study.h"

#include "core/common/error.h"
#include "core/motion/demonstration_labels.h"

#include <algorithm>
#include <chrono>
#include <limits>

namespace sinergia::experiments {
namespace {

using namespace sinergia::motion;

double secondsSince(std::chrono::steady_clock::time_point begin)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

std::vector<ArmVector> jointsOf(const ArmIkResult& r)
{
    std::vector<ArmVector> q;
    for (const auto& f : r.frames) q.push_back(f.q);
    return q;
}

IhmpTrainOptions foldTraining(const HumanLikeIkStudyOptions& options, int fold)
{
    IhmpTrainOptions training = options.training;
    training.network.seed = options.training.network.seed + std::uint32_t(std::max(fold, 0));
    return training;
}

PotentialEnergyOptions energyOf(const ArmScene& scene, const HumanLikeIkStudyOptions& options)
{
    PotentialEnergyOptions energy = options.energy;
    energy.rest = scene.hanging;
    energy.tolerance = options.tolerance;
    return energy;
}

}  // namespace

std::vector<Demonstration> foldDemonstrations(const std::vector<HumanTrial>& trials, int fold)
{
    std::vector<Demonstration> demonstrations;
    for (const auto& t : trials)
        if (t.trial != fold) demonstrations.push_back({t.joints, t.targets});
    return demonstrations;
}

IhmpModel trainStudyFold(const ArmScene& scene, const std::vector<HumanTrial>& trials, int fold,
                         const HumanLikeIkStudyOptions& options, const std::function<void(int, double)>& progress,
                         const StopToken& stop)
{
    return trainIhmp(scene.model, foldDemonstrations(trials, fold), foldTraining(options, fold), progress, stop);
}

std::vector<StudyRun> solveStudyTrial(const ArmScene& scene, const IhmpModel& model, const HumanTrial& t,
                                      const HumanLikeIkStudyOptions& options)
{
    const ArmModel& arm = scene.model;
    const PotentialEnergyOptions energy = energyOf(scene, options);
    LeastNormOptions leastNorm = options.leastNorm;
    leastNorm.tolerance = options.tolerance;
    const ArmVector start = t.joints.front();
    const std::vector<ArmIkResult> results = {solveIhmp(arm, model, t.targets, start, options.tolerance),
                                              solveCmmp(arm, model.pooledDecision, t.targets, start, energy),
                                              solvePotentialEnergy(arm, t.targets, start, energy),
                                              solveLeastNorm(arm, t.targets, start, leastNorm)};
    std::vector<StudyRun> runs(results.size());
    for (size_t m = 0; m < results.size(); ++m) {
        runs[m].result = results[m];
        runs[m].similarity = similarityCurve(jointsOf(results[m]), t.joints, arm.ranges());
    }
    return runs;
}

HumanLikeIkStudyResult runHumanLikeIkStudy(const ArmScene& scene, const HumanLikeIkStudyOptions& options,
                                           const std::function<void(const std::string&)>& progress)
{
    if (options.human.trials < 2)
        throw InputError("", 0, "trials", "the study needs at least 2 trials per subject (leave-one-trial-out)");
    if (options.human.subjects < 1) throw InputError("", 0, "subjects", "the study needs at least one subject");
    auto say = [&](const std::string& s) {
        if (progress) progress(s);
    };
    const ArmModel& arm = scene.model;
    HumanLikeIkStudyResult r;
    r.subjects = makeVirtualSubjects(options.human);
    r.trials = recordCircleStudy(scene, r.subjects, options.human);
    say("recorded " + std::to_string(r.trials.size()) + " trials of " + std::to_string(r.subjects.size()) + " virtual subjects");
    r.runs.assign(kHumanLikeIkMethods.size(), std::vector<StudyRun>(r.trials.size()));
    std::vector<std::vector<std::vector<double>>> labelledRuns(2, std::vector<std::vector<double>>(r.trials.size()));
    const PotentialEnergyOptions energy = energyOf(scene, options);

    for (int fold = 0; fold < options.human.trials; ++fold) {
        // leave-one-trial-out: train on every subject's other trials
        const IhmpTrainOptions training = foldTraining(options, fold);
        const auto begin = std::chrono::steady_clock::now();
        const IhmpModel model = trainStudyFold(scene, r.trials, fold, options);
        r.trainingSeconds += secondsSince(begin);
        r.trainingCpuSeconds += model.training.cpuSeconds;
        StudyFold f;
        f.trial = fold;
        f.training = model.training;
        f.labelledFrames = model.labelledFrames;
        f.framesPerModel = model.framesPerModel;
        f.setsPerModel = model.setsPerModel;
        f.smallestFit = std::numeric_limits<size_t>::max();
        for (const DecisionModel* d : {&model.decision, &model.pooledDecision})
            for (int level = 1; level <= kLevelCount; ++level)
                for (const auto& n : d->networks(PlanningLevel(level)))
                    for (const auto& m : n.marginals) {
                        f.looRateSpread = std::max(f.looRateSpread, m.looRateSpread);
                        f.smallestFit = std::min(f.smallestFit, m.samples);
                    }
        const size_t trained = r.trials.size() - size_t(std::count_if(r.trials.begin(), r.trials.end(),
                                                                      [&](const HumanTrial& t) { return t.trial == fold; }));
        say("fold " + std::to_string(fold + 1) + ": trained on " + std::to_string(trained) + " trials, " +
            std::to_string(model.training.epochs) + " epochs, " + std::to_string(model.training.seconds).substr(0, 5) + " s");

        size_t agree = 0, agreePooled = 0, labelled = 0;
        const auto ikBegin = std::chrono::steady_clock::now();
        for (size_t i = 0; i < r.trials.size(); ++i) {
            const HumanTrial& t = r.trials[i];
            if (t.trial != fold) continue;
            const ArmVector start = t.joints.front();
            std::vector<StudyRun> runs = solveStudyTrial(scene, model, t, options);
            // diagnostics: the same IHMP and CMMP with the subject's own labels as their decisions
            const Demonstration demonstration{t.joints, t.targets};
            const auto labelsPerLevel = labelledDecisions(arm, demonstration, training, false);
            const auto labelsPooled = labelledDecisions(arm, demonstration, training, true);
            labelledRuns[0][i] = similarityCurve(
                jointsOf(solveIhmp(arm, model, t.targets, start, options.tolerance, &labelsPerLevel)), t.joints, arm.ranges());
            labelledRuns[1][i] = similarityCurve(
                jointsOf(solveCmmp(arm, model.pooledDecision, t.targets, start, energy, &labelsPooled)), t.joints, arm.ranges());
            // how often the decisions meet the human's labels
            const auto labels = labelDemonstration(arm, 0, t.joints, t.targets, training.hps, training.movingThreshold);
            for (const auto& l : labels) {
                const ArmIkFrame& ih = runs[0].result.frames[l.frame];
                agree += ih.level == int(l.level) && ih.primitive == int(l.primitive);
                agreePooled += runs[1].result.frames[l.frame].primitive == int(l.pooledPrimitive);
                ++labelled;
            }
            for (size_t m = 0; m < runs.size(); ++m) r.runs[m][i] = std::move(runs[m]);
            r.frames += t.targets.size();
        }
        r.ikSeconds += secondsSince(ikBegin);
        f.decisionAgreement = labelled ? double(agree) / double(labelled) : 0.0;
        f.pooledAgreement = labelled ? double(agreePooled) / double(labelled) : 0.0;
        r.folds.push_back(f);
    }

    // Table 6 and Table 5: per subject, pooled over its trials
    for (size_t s = 0; s < r.subjects.size(); ++s) {
        std::vector<MeanSd> sims;
        std::vector<ArmVector> distances;
        for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m) {
            std::vector<double> all;
            std::vector<ArmVector> robot, human;
            for (size_t i = 0; i < r.trials.size(); ++i) {
                if (r.trials[i].subject != int(s)) continue;
                all.insert(all.end(), r.runs[m][i].similarity.begin(), r.runs[m][i].similarity.end());
                const auto q = jointsOf(r.runs[m][i].result);
                robot.insert(robot.end(), q.begin(), q.end());
                human.insert(human.end(), r.trials[i].joints.begin(), r.trials[i].joints.end());
            }
            sims.push_back(meanSd(all));
            distances.push_back(curveDistancePerJoint(robot, human, arm.ranges()));
        }
        r.similarity.push_back(sims);
        std::vector<MeanSd> labelled;
        for (const auto& runs : labelledRuns) {
            std::vector<double> all;
            for (size_t i = 0; i < r.trials.size(); ++i)
                if (r.trials[i].subject == int(s)) all.insert(all.end(), runs[i].begin(), runs[i].end());
            labelled.push_back(meanSd(all));
        }
        r.labelledSimilarity.push_back(labelled);
        r.curveDistance.push_back(distances);
    }
    return r;
}

HumanLikeIkSummary summariseHumanLikeIkStudy(const HumanLikeIkStudyResult& r)
{
    HumanLikeIkSummary s;
    const size_t nSubjects = r.subjects.size();
    s.shownSubject = nSubjects > 1 ? 1 : 0;  // the seed's Fig. 11 shows subject 2
    for (size_t i = 0; i < r.trials.size(); ++i)
        if (r.trials[i].subject == int(s.shownSubject) && r.trials[i].trial == 0) s.shownTrial = i;
    for (const auto& t : r.trials) {
        s.drawingMean += t.meanDrawingError() / double(r.trials.size());
        s.drawingMax = std::max(s.drawingMax, t.maxDrawingError());
    }
    for (size_t m = 0; m < kHumanLikeIkMethods.size(); ++m) {
        std::vector<double> subjectMeans;
        for (size_t k = 0; k < nSubjects; ++k) subjectMeans.push_back(r.similarity[k][m].mean);
        s.acrossSubjects.push_back(meanSd(subjectMeans));
        std::vector<double> mean(kArmDof, 0.0);
        for (size_t k = 0; k < nSubjects; ++k)
            for (int j = 0; j < kArmDof; ++j) mean[size_t(j)] += r.curveDistance[k][m][j] / double(nSubjects);
        s.curveDistanceMean.push_back(mean);
    }
    for (size_t k = 0; k < nSubjects; ++k) {
        std::vector<std::string> breaks;
        for (size_t m = 0; m + 1 < r.similarity[k].size(); ++m)
            if (!(r.similarity[k][m].mean > r.similarity[k][m + 1].mean))
                breaks.push_back(kHumanLikeIkMethods[m] + " <= " + kHumanLikeIkMethods[m + 1]);
        s.orderingBreaks.push_back(breaks);
    }
    s.ikMsPerTarget = 1e3 * r.ikSeconds / double(std::max<size_t>(r.frames, 1)) / 4.0;
    for (const auto& runs : r.runs) {
        HumanLikeIkSummary::Reach reach;
        size_t frames = 0, reached = 0;
        for (const auto& run : runs)
            for (const auto& f : run.result.frames) {
                ++frames;
                reached += f.reached;
                reach.meanError += f.positionError;
                reach.maxError = std::max(reach.maxError, f.positionError);
            }
        if (frames > 0) reach.meanError /= double(frames), reach.reachedShare = double(reached) / double(frames);
        s.reach.push_back(reach);
    }
    return s;
}

}  // namespace sinergia::experiments
