#include "core/motion/ihmp.h"

#include "core/motion/seeded_random.h"

namespace sinergia::motion {

bool isSimpleModel(int model)
{
    const Primitive p = modelPrimitive(model);
    return p == Primitive::ERWP || p == Primitive::SRWP || p == Primitive::ERWPR || p == Primitive::SRWPR;
}

IhmpModel trainIhmp(const ArmModel& arm, const std::vector<Demonstration>& demonstrations, const IhmpTrainOptions& o,
                    const std::function<void(int, double)>& progress, const StopToken& stop)
{
    IhmpModel result;
    result.hps = o.hps;
    std::vector<LabelledFrame> frames;
    for (size_t d = 0; d < demonstrations.size(); ++d) {
        auto labelled = labelDemonstration(arm, int(d), demonstrations[d].joints, demonstrations[d].targets, o.hps,
                                           o.movingThreshold);
        frames.insert(frames.end(), labelled.begin(), labelled.end());
    }
    result.labelledFrames = frames.size();
    result.decision = DecisionModel::fit(frames, false, o.decision);
    result.pooledDecision = DecisionModel::fit(frames, true, o.decision);

    // the training sets: 100 or 300 per HPS-MP model, drawn from its frames
    std::array<std::vector<size_t>, kModelCount> byModel;
    for (size_t i = 0; i < frames.size(); ++i) byModel[size_t(modelIndex(frames[i].level, frames[i].primitive))].push_back(i);
    SeededRandom rng(o.network.seed * 2654435761u + 7u);
    std::vector<CouplingSample> samples;
    for (int m = 0; m < kModelCount; ++m) {
        const auto& pool = byModel[size_t(m)];
        result.framesPerModel[size_t(m)] = int(pool.size());
        if (pool.empty()) continue;
        const int sets = isSimpleModel(m) ? o.simpleModelSets : o.otherModelSets;
        std::vector<size_t> chosen = pool;
        if (int(pool.size()) >= sets) {
            // without replacement: a seeded partial shuffle
            for (int i = 0; i < sets; ++i) std::swap(chosen[size_t(i)], chosen[size_t(i) + rng.below(std::uint32_t(chosen.size() - size_t(i)))]);
            chosen.resize(size_t(sets));
        } else {
            while (int(chosen.size()) < sets) chosen.push_back(pool[rng.below(std::uint32_t(pool.size()))]);
        }
        result.setsPerModel[size_t(m)] = sets;
        for (size_t i : chosen) samples.push_back({m, frames[i].target.pose, frames[i].previous, frames[i].joints});
    }
    auto network = std::make_shared<CouplingNetwork>(arm, CouplingLayout::standard(), o.network.seed);
    result.training = network->train(samples, o.network, progress, stop);
    result.network = network;
    return result;
}

std::vector<ForcedDecision> labelledDecisions(const ArmModel& arm, const Demonstration& demonstration,
                                              const IhmpTrainOptions& options, bool pooled)
{
    const auto labels =
        labelDemonstration(arm, 0, demonstration.joints, demonstration.targets, options.hps, options.movingThreshold);
    std::vector<ForcedDecision> decisions;
    for (const auto& l : labels) decisions.push_back({l.level, pooled ? l.pooledPrimitive : l.primitive});
    if (!decisions.empty()) decisions.insert(decisions.begin(), decisions.front());
    return decisions;
}

ArmIkResult solveIhmp(const ArmModel& arm, const IhmpModel& model, const std::vector<ArmTarget>& targets,
                      const ArmVector& start, double tolerance, const std::vector<ForcedDecision>* forced)
{
    ArmIkResult result;
    result.method = "IHMP";
    const HpsGoal goal = pathGoal(targets);
    ArmVector previous = arm.clamped(start);
    for (size_t k = 0; k < targets.size(); ++k) {
        const ArmTarget& target = targets[k];
        const Eigen::Isometry3d pose = modelPose(arm, target, previous);
        const bool given = forced && k < forced->size();
        const PlanningLevel level = given ? (*forced)[k].level : planningLevel(arm.toolPose(previous), goal, model.hps);
        const Primitive p = given ? (*forced)[k].primitive : model.decision.decide(level, motionFeatures(arm, previous, pose));
        ArmIkFrame frame;
        frame.q = model.network->predict(modelIndex(level, p), pose, previous);
        frame.level = int(level);
        frame.primitive = int(p);
        measureFrame(arm, target, tolerance, frame);
        result.frames.push_back(frame);
        previous = frame.q;
    }
    return result;
}

ArmIkResult solveCmmp(const ArmModel& arm, const DecisionModel& pooled, const std::vector<ArmTarget>& targets,
                      const ArmVector& start, const PotentialEnergyOptions& options, const std::vector<ForcedDecision>* forced)
{
    ArmIkResult result;
    result.method = "CMMP";
    ArmVector previous = arm.clamped(start);
    for (size_t k = 0; k < targets.size(); ++k) {
        const ArmTarget& target = targets[k];
        const Primitive p = forced && k < forced->size()
                                ? (*forced)[k].primitive
                                : pooled.decide(PlanningLevel::Reaching, motionFeatures(arm, previous, modelPose(arm, target, previous)));
        ArmIkFrame frame = solvePotentialEnergyFrame(arm, target, previous, activeJoints(p), options);
        frame.primitive = int(p);
        result.frames.push_back(frame);
        previous = frame.q;
    }
    return result;
}

}  // namespace sinergia::motion
