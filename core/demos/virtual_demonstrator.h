#pragma once

#include "core/common/stop_token.h"
#include "core/demos/recording.h"
#include "core/scene/scene.h"

#include <functional>
#include <cstdint>

namespace sinergia::demos {

struct DemonstratorOptions {
    int operators = 3;
    int executions = 10;     ///< per operator
    std::uint32_t seed = 1;
    double rate = 50.0;      ///< [Hz], the rig's
    /// The person's arms are the scene's: motions that would put an arm through the table,
    /// the torso, an object or the other arm are drawn again (see DemonstratorBody).
    bool avoidCollisions = true;
    /// Called after each execution with (executions done, in all); may be empty.
    std::function<void(int, int)> progress;
    /// Requested: the recording ends after the execution under way (the caller sees the request).
    StopToken stop;
};

/// @throws InputError naming `field` when operators x executions is more than
///         limits::kMaxExecutions (the executions of one demonstration set).
void checkDemonstratorCounts(const DemonstratorOptions& options, const std::string& field);

/// A virtual demonstrator: records executions of a scene task as people make them, so that
/// everything works without a motion-capture rig. Each operator has a style (pace, how far
/// the hand path bulges and in which direction, the lag of one hand behind the other, wrist
/// posture, tremor); each execution draws the objects' start and goal positions in the task's
/// areas and orientations within its spread, then moves both wrists start -> goal with
/// minimum-jerk timing (bell-shaped speed) along a curved path, holding briefly at both ends.
/// Free movement sweeps random points of each hand's workspace box instead, with the wrist
/// postures the hands take in the scene's named configurations.
/// With `avoidCollisions`, each execution (each free-movement stroke) is drawn again until
/// the arms, following one IK branch from rest, make it without touching the task's scene and
/// without a joint moving faster than kMaxJointSpeed (a branch that leaves the joint limits);
/// after a few dozen draws the last is kept (a free-movement hand then rests instead).
/// Same seed, same recording. Wrist poses are those of the `tool0` frames, in the world.
/// @throws InputError when the task is not demonstrated or the scene lacks left/right UR5s.
Recording recordDemonstrations(const scene::Scene& scene, const scene::TaskDefinition& task,
                               const DemonstratorOptions& options = {});

}  // namespace sinergia::demos
