#pragma once

#include "core/scene/hand_chains.h"
#include "core/demos/recording.h"
#include "core/scene/scene.h"
#include "core/synergy/joint_table.h"

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace sinergia::collision {
class CollisionWorld;
}

namespace sinergia::demos {

struct MappingOptions {
    double rate = 50.0;         ///< [Hz] the recording's, where its time column does not tell
    bool circularAdjust = true; ///< seed 000's joint-angle adjustment by circular mean, run by run
    /// [rad/s] Within a run no joint moves faster: between two samples dt apart, at most
    /// maxJointSpeed * dt (0.5 rad at 50 Hz). Where an arm would, the run ends.
    double maxJointSpeed = kMaxJointSpeed;
    /// When given, each execution's IK branches are chosen to collide least in this world;
    /// mapped samples still in collision are counted.
    const collision::CollisionWorld* world = nullptr;
    /// With a world: leave out the samples still in collision (counted in `inCollision`).
    bool dropColliding = false;
};

/// Why a run ended before its execution did.
enum class SplitReason {
    Limits,       ///< the arm's branch went on beyond a joint limit: staying within them is a flip
    Jump,         ///< the nearest solution is further than the bound even without limits (a wrist
                  ///< singularity, or a recorded pose that jumps)
    Unreachable,  ///< samples no IK solution within limits reaches were left out
    Collision,    ///< samples in collision were left out (dropColliding)
};
constexpr int kSplitReasons = 4;
const char* splitReasonName(SplitReason reason);

/// One split: where a new run of an execution starts, and why.
struct RunSplit {
    long long sampleId = 0;  ///< the recording's id of the new run's first sample
    int operatorId = 0;
    int execution = 0;
    SplitReason reason = SplitReason::Jump;
    int hand = -1;           ///< the arm that could not go on (0 left, 1 right); -1 for both
    std::string joint;       ///< Limits: the joint that would have left its limits; Jump: the one that jumps furthest
    double step = 0.0;       ///< Limits/Jump: the largest joint change of the nearest solution within limits [rad]
};

struct MappingResult {
    synergy::JointTable joints;  ///< one row per mapped sample, the scene's joint names, time and run identity
    long long samples = 0;
    long long mapped = 0;
    long long unreachable = 0;   ///< samples with a wrist that no IK solution within limits reaches
    std::vector<long long> unreachableIds;
    long long adjusted = 0;      ///< joint values shifted by 2 pi by the circular-mean adjustment
    long long inCollision = 0;   ///< samples with no collision-free solution (world given); left out when dropColliding
    long long dropped = 0;       ///< samples left out: the unreachable ones, and those in collision when dropColliding
    long long runs = 0;          ///< continuous runs in the joint table
    long long splits = 0;        ///< runs that begin inside an execution (runs - executions with a run)
    std::array<long long, kSplitReasons> splitsBy{};  ///< indexed by SplitReason
    std::vector<RunSplit> splitList;                   ///< every split, in order
    double largestStep = 0.0;    ///< the largest joint change between consecutive samples of a run [rad]
};

/// Maps a recording onto the scene's left and right UR5s (seed 001 §V-C, seed 000): each
/// wrist's hand pose (tracker pose and glove angles) becomes the arm's tool0 pose, solved
/// with the analytic IK (all solutions within limits). In each execution each arm follows
/// one branch continuously (every sample takes the solution nearest the previous one); the
/// branch starts from the first sample's solution nearest `reference` (the rest posture,
/// "home"), or, with a world, from the nearest one whose samples collide in at most a tenth
/// of the checked ones (contacts with the other arm count for the right arm only), else the
/// one that collides least (a person's arm goes around the table, not through it).
///
/// A run is continuous or it is split: where the solution nearest the previous one moves a
/// joint further than maxJointSpeed * dt (the branch left the limits, or the pose jumped), or
/// where samples are left out (unreachable, or in collision with dropColliding), the run ends
/// and the next one starts on the solution nearest the last good sample. Every split is
/// counted with its reason. The joint table's time is the recording's (from each execution's
/// start) and its run identity is (operator, execution, run).
///
/// Then seed 000's adjustment, made run by run so that it never creates a jump
/// (adjustRunsAroundCircularMean).
/// Samples that cannot be mapped are counted and listed, never invented; the rows of the
/// joint table are the mapped samples only. Joints of other robots keep `reference` values.
MappingResult mapRecording(const scene::Scene& scene, const Recording& recording, const Eigen::VectorXd& reference,
                           const MappingOptions& options = {});

/// Seed 000's joint-angle adjustment, run by run (as mapRecording applies it): per joint j,
/// theta_bar = atan2(sum sin, sum cos) over every sample, and each run whose mean lies more than
/// pi from theta_bar is shifted as a whole by the multiple of 2 pi that brings it nearest, when
/// all its shifted values stay within [lower_j, upper_j]. Shifting values one by one, as the
/// seed states it, would tear a run that crosses theta_bar +- pi. Returns the values shifted.
long long adjustRunsAroundCircularMean(synergy::JointTable& table, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

/// Fills a mapping's joint table run by run (the demonstrations' mapping and the markers'
/// alike): every kept sample continues the current run, or starts the next one, which ends
/// the current run with the split that says why.
class RunTableBuilder {
public:
    /// `result.joints.jointNames` is the scene's; the table's rows have `dofCount` columns.
    RunTableBuilder(MappingResult& result, int dofCount) : m_result(result), m_dofCount(dofCount) {}
    /// A new execution: its first run is no split.
    void beginExecution() { m_run = -1; }
    /// Ends the current run, if the execution has one, with `split` (counted, with this
    /// operator and execution), and starts the next.
    void newRun(RunSplit split, int operatorId, int execution);
    /// A kept sample of the current run.
    void add(const Eigen::VectorXd& q, double time, int operatorId, int execution);
    /// The table's samples and the counts of kept samples and splits, once every sample is in.
    void finish();

private:
    MappingResult& m_result;
    int m_dofCount;
    std::vector<Eigen::VectorXd> m_rows;
    int m_run = -1;
};

}  // namespace sinergia::demos
