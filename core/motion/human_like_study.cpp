#include "core/motion/human_like_study.h"

#include "core/common/error.h"
#include "core/motion/demonstration_labels.h"

#include <algorithm>
#include <chrono>
#include <limits>

namespace sinergia::motion {
namespace {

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

}  // namespace

HumanLikeStudyResult runHumanLikeStudy(const ArmScene& scene, const HumanLikeStudyOptions& options,
                                       const std::function<void(const std::string&)>& progress)
{
    if (options.human.trials < 2)
        throw InputError("", 0, "trials", "the study needs at least 2 trials per subject (leave-one-trial-out)");
    if (options.human.subjects < 1) throw InputError("", 0, "subjects", "the study needs at least one subject");
    auto say = [&](const std::string& s) {
        if (progress) progress(s);
    };
    const ArmModel& arm = scene.model;
    HumanLikeStudyResult r;
    r.subjects = makeVirtualSubjects(options.human);
    r.trials = recordCircleStudy(scene, r.subjects, options.human);
    say("recorded " + std::to_string(r.trials.size()) + " trials of " + std::to_string(r.subjects.size()) + " virtual subjects");
    r.runs.assign(kStudyMethods.size(), std::vector<StudyRun>(r.trials.size()));
    std::vector<std::vector<std::vector<double>>> labelledRuns(2, std::vector<std::vector<double>>(r.trials.size()));
    PotentialEnergyOptions energy = options.energy;
    energy.rest = scene.hanging;
    energy.tolerance = options.tolerance;
    LeastNormOptions leastNorm = options.leastNorm;
    leastNorm.tolerance = options.tolerance;

    for (int fold = 0; fold < options.human.trials; ++fold) {
        // leave-one-trial-out: train on every subject's other trials
        std::vector<Demonstration> demonstrations;
        for (const auto& t : r.trials)
            if (t.trial != fold) demonstrations.push_back({t.joints, t.targets});
        const auto begin = std::chrono::steady_clock::now();
        IhmpTrainOptions training = options.training;
        training.network.seed = options.training.network.seed + std::uint32_t(fold);
        const IhmpModel model = trainIhmp(arm, demonstrations, training);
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
        say("fold " + std::to_string(fold + 1) + ": trained on " + std::to_string(demonstrations.size()) + " trials, " +
            std::to_string(model.training.epochs) + " epochs, " + std::to_string(model.training.seconds).substr(0, 5) + " s");

        size_t agree = 0, agreePooled = 0, labelled = 0;
        const auto ikBegin = std::chrono::steady_clock::now();
        for (size_t i = 0; i < r.trials.size(); ++i) {
            const HumanTrial& t = r.trials[i];
            if (t.trial != fold) continue;
            const ArmVector start = t.joints.front();
            const std::vector<ArmIkResult> results = {solveIhmp(arm, model, t.targets, start, options.tolerance),
                                                      solveCmmp(arm, model.pooledDecision, t.targets, start, energy),
                                                      solvePotentialEnergy(arm, t.targets, start, energy),
                                                      solveLeastNorm(arm, t.targets, start, leastNorm)};
            // diagnostics: the same IHMP and CMMP with the subject's own labels as their decisions
            const Demonstration demonstration{t.joints, t.targets};
            const auto labelsPerLevel = labelledDecisions(arm, demonstration, training, false);
            const auto labelsPooled = labelledDecisions(arm, demonstration, training, true);
            labelledRuns[0][i] = similarityCurve(
                jointsOf(solveIhmp(arm, model, t.targets, start, options.tolerance, &labelsPerLevel)), t.joints, arm.ranges());
            labelledRuns[1][i] = similarityCurve(
                jointsOf(solveCmmp(arm, model.pooledDecision, t.targets, start, energy, &labelsPooled)), t.joints, arm.ranges());
            for (size_t m = 0; m < results.size(); ++m) {
                r.runs[m][i].result = results[m];
                r.runs[m][i].similarity = similarityCurve(jointsOf(results[m]), t.joints, arm.ranges());
            }
            // how often the decisions meet the human's labels
            const auto labels = labelDemonstration(arm, 0, t.joints, t.targets, training.hps, training.movingThreshold);
            for (const auto& l : labels) {
                const ArmIkFrame& ih = results[0].frames[l.frame];
                agree += ih.level == int(l.level) && ih.primitive == int(l.primitive);
                agreePooled += results[1].frames[l.frame].primitive == int(l.pooledPrimitive);
                ++labelled;
            }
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
        for (size_t m = 0; m < kStudyMethods.size(); ++m) {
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

}  // namespace sinergia::motion
