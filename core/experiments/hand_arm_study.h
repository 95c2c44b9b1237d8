#pragma once

#include "core/common/stop_token.h"
#include "core/experiments/case_figures.h"
#include "core/experiments/grasp_goals.h"
#include "core/experiments/plan_query.h"
#include "core/hands/glove_mapping.h"
#include "core/hands/grasp_synergies.h"
#include "core/hands/virtual_glove.h"
#include "core/synergy/velocity_partition.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sinergia::planning {
class PlannerRegistry;
}

namespace sinergia::experiments {

/// Seed 000's "Including hand movements" study (SEED_SPECS S4.8): grasp demonstrations mapped onto
/// the right UR5 + Allegro, phases and families, their synergies, and the planning comparison of
/// classic RRT-Connect against SynergyRRTConnect with the proper and with mismatched grasp
/// synergies, on the same multi-goal queries (`sinergia-cli reproduce --study hand-arm`).
struct HandArmStudyOptions {
    hands::VirtualGloveOptions glove;            ///< the virtual demonstrations (when no recording is given)
    std::optional<hands::GloveRecording> recording;  ///< imported glove demonstrations instead
    hands::GraspFamilies families = hands::defaultGraspFamilies();
    hands::PhaseSplitOptions phases;
    std::string robot = "right";
    std::string object = "soda_can";             ///< the object the goals grasp
    GraspHand goalHand = GraspHand::Contact;     ///< how the goals' hands are posed
    int runs = 20;                               ///< per case, seeds 1 ... runs
    double timeLimit = 60.0;                     ///< [s] per run
    double range = 0.2;                          ///< [rad] extension of every planner (epsilon)
    double steer = 0.5;                          ///< SynergyRRTConnect's gamma
    planning::MotionCheckOrder motionOrder = planning::MotionCheckOrder::Halving;  ///< every case
    planning::JointMetric metric = planning::JointMetric::Radians;                ///< every case; `range` is in it
    int partitionMinSamples = 500;               ///< the velocity partition of Q_P
    /// Also run kHandArmAblationCases after the three (where the proposed planner's samples
    /// and checks go: its multi-goal alternating connect alone, and its guidance without the
    /// samples drawn in B_q).
    bool ablation = false;
};

/// The three cases of seed 000's results table.
inline const std::vector<std::string> kHandArmCases = {"classic", "proper", "mismatched"};
/// The ablation: `unguided` is SynergyRRTConnect without synergies (one tree per goal, the
/// alternating connect, uniform samples); `proper_uniform` is the proper guidance with uniform
/// samples (the pull alone, synergy_sampling off); `proper_in_turn` has the goal trees extend in
/// turn instead of the one nearest each sample (nearest_goal_tree off); `proper_fail_trapped`
/// ends a connection when either tree is trapped instead of letting the other go on alone
/// (alone_when_trapped off); `proper_s47` has both, SEED_SPECS S4.7's planner as written.
inline const std::vector<std::string> kHandArmAblationCases = {"unguided", "proper_uniform", "proper_in_turn", "proper_fail_trapped", "proper_s47"};

/// One case's figures over its runs: means and medians over the solved runs (success over all).
struct HandArmCase : RunFigures {
    std::string name;
    std::string planner;
    int runs = 0, solved = 0;
    double successRate = 0.0;
    Spread validRate;          ///< [%] collision-free local motions
    Spread humanLikeness;      ///< Q_P in [0, 1]
    Spread handLikeness;       ///< Q_P of the hand's 16 joints alone
    Spread pathChecks;         ///< the configurations checking the returned path takes (metric path_collision_checks)
    std::vector<int> goalsReached;                        ///< per goal: solved runs ending there
    std::vector<nlohmann::json> records;                  ///< per run: seed, status and metrics
};

/// What the study stands on before it plans: the grasp demonstrations, their mapping onto the
/// arm-hand, phases, families and synergies, the Q_P partition, and the multi-goal query (the
/// start and one grasp goal per family). The window's grasp analysis is this too.
struct HandArmSetup {
    hands::GloveRecording recording;
    hands::GraspMapping mapping;
    hands::GraspSynergies synergies;
    synergy::VelocityPartition partition;
    Eigen::VectorXd start;
    std::vector<GraspGoal> goals;
    double demonstrationSeconds = 0.0;
    bool cancelled = false;  ///< stopped between two stages: what follows the last one done is empty

    /// GraspGoal::straightChecks of the nearest valid goal (0 without one): no path to a goal
    /// checks fewer configurations, so it bounds what any planner can save on this query.
    std::uint64_t straightChecksToNearestGoal() const;
};

struct HandArmStudyResult : HandArmSetup {
    /// `partition` over the hand's 16 joints alone (SEED_SPECS S4.8's option, "hand-only Q_P"):
    /// the 22-D partition mixes the arm's velocities into every cell.
    synergy::VelocityPartition handPartition;
    std::vector<HandArmCase> cases;   ///< kHandArmCases' order, then kHandArmAblationCases' when asked
    double planningSeconds = 0.0;
};

/// The study's demonstration stage on a hand-arm scene: records (or takes options.recording),
/// maps, splits the phases, computes the synergies and the partition, and finds the start (home
/// with the hand at its rest posture) and the grasp goals on options.object (invalid ones too,
/// with why). Only options.glove, recording, families, phases, robot, object, goalHand
/// and partitionMinSamples are used. `stop` is asked between the stages (then `cancelled`).
/// @throws InputError for a scene without the robot, its `home` or the object, a start that
///         collides, or demonstrations that cannot be mapped or split.
HandArmSetup prepareHandArm(const scene::Scene& scene, const HandArmStudyOptions& options,
                            const std::function<void(const std::string&)>& progress = {}, const StopToken& stop = {});

/// Runs the study on a hand-arm scene (scenes/hand_arm). `progress` gets a line per step.
/// @throws InputError for a scene without the robot or object, or options out of range.
HandArmStudyResult runHandArmStudy(const scene::Scene& scene, const planning::PlannerRegistry& registry,
                                   const HandArmStudyOptions& options, const std::function<void(const std::string&)>& progress = {});

/// The guidance of a case: the pre-grasp box for the start tree and, for goal k, its family's
/// grasp box (proper) or the next family's (mismatched, (f + 1) mod F).
std::shared_ptr<const planning::SynergyGuidance> handArmGuidance(const hands::GraspSynergies& synergies,
                                                                 const hands::GraspMapping& mapping,
                                                                 const std::vector<GraspGoal>& goals, bool mismatched);

}  // namespace sinergia::experiments
