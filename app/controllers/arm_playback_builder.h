#pragma once

#include "core/experiments/human_like_ik_study.h"
#include "core/motion/arm_display_scene.h"
#include "widgets/arm_playback.h"

#include <memory>
#include <string>

namespace sinergia::app {

/// The arm workspace's two display scenes of one arm scene (core's conversion): the arm alone,
/// and the subject's arm followed by one per compared method, side by side.
struct ArmViews {
    motion::ArmDisplayScene single;
    motion::ArmDisplayScene row;
};

/// Builds both display scenes (the methods' arms in their plot colours, the subject's dark grey).
ArmViews makeArmViews(const motion::ArmScene& scene);

/// What the arm panel shows of a scene: both views, the hanging posture and the scene's circle.
widgets::ArmSceneDisplay makeArmSceneDisplay(const motion::ArmScene& scene, const ArmViews& views);

/// One trial replayed: the subject's joints, the methods' (experiments::solveStudyTrial's runs, in
/// kHumanLikeIkMethods order), S and the decisions per frame, the targets and hand paths in both views.
widgets::ArmPlayback makeArmPlayback(const motion::ArmScene& scene, const ArmViews& views, const motion::HumanTrial& trial,
                                     const std::vector<experiments::StudyRun>& runs, const std::string& title);

}  // namespace sinergia::app
