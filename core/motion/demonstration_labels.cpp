#include "core/motion/demonstration_labels.h"

#include <cassert>

namespace sinergia::motion {

HpsGoal pathGoal(const std::vector<ArmTarget>& targets)
{
    HpsGoal goal;
    if (targets.empty()) return goal;
    goal.pose = targets.back().pose;
    goal.initialDistance = (targets.front().pose.translation() - goal.pose.translation()).norm();
    return goal;
}

std::vector<LabelledFrame> labelDemonstration(const ArmModel& model, int trial, const std::vector<ArmVector>& joints,
                                              const std::vector<ArmTarget>& targets, const HpsParameters& hps,
                                              double threshold)
{
    assert(joints.size() == targets.size());
    const auto moving = movingJoints(joints, threshold);
    const HpsGoal goal = pathGoal(targets);
    std::vector<LabelledFrame> frames;
    for (size_t k = 1; k < joints.size(); ++k) {
        LabelledFrame f;
        f.trial = trial;
        f.frame = k;
        f.target = targets[k];
        f.previous = joints[k - 1];
        f.joints = joints[k];
        f.features = motionFeatures(model, f.previous, f.target.pose);
        // the level where the hand was before the step, as the planner sees it
        f.level = planningLevel(model.toolPose(f.previous), goal, hps);
        f.primitive = nearestPrimitive(moving[k], f.level);
        f.pooledPrimitive = nearestPrimitive(moving[k]);
        frames.push_back(f);
    }
    return frames;
}

}  // namespace sinergia::motion
