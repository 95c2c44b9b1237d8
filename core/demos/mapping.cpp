#include "core/demos/mapping.h"

#include "core/common/error.h"
#include "core/collision/collision_context.h"
#include "core/scene/hand_chains.h"

#include <cmath>
#include <algorithm>
#include <limits>
#include <memory>
#include <optional>

namespace sinergia::demos {

namespace {

/// One sample of one arm: the solution it follows, and whether it had to leave its branch.
struct ArmSample {
    std::optional<model::Ur5Joints> joints;  ///< empty: unreachable within limits
    bool breaks = false;                     ///< further than the bound from the previous solution
    SplitReason reason = SplitReason::Jump;
    int joint = -1;                          ///< when it breaks: the joint out of limits, or the one that jumps furthest
    double step = 0.0;
};
using Track = std::vector<ArmSample>;

/// Share of an execution's checked samples a branch may collide in and still be taken.
constexpr double kGrazingShare = 0.1;

double squaredDistance(const model::Ur5Joints& a, const model::Ur5Joints& b)
{
    double d = 0.0;
    for (int i = 0; i < 6; ++i) d += (a[size_t(i)] - b[size_t(i)]) * (a[size_t(i)] - b[size_t(i)]);
    return d;
}

int largestJoint(const model::Ur5Joints& a, const model::Ur5Joints& b)
{
    int joint = 0;
    for (int i = 1; i < 6; ++i)
        if (std::abs(a[size_t(i)] - b[size_t(i)]) > std::abs(a[size_t(joint)] - b[size_t(joint)])) joint = i;
    return joint;
}

/// One arm through the samples [begin, end) of an execution: from `initial` (a solution of the
/// first reachable sample), each sample takes the solution nearest the previous one; a step
/// over maxJointSpeed * dt is marked as a break, with why.
Track followArm(const scene::Scene& scene, const scene::HandChains& chains, int hand, const Recording& recording, size_t begin,
                size_t end, const model::Ur5Joints& initial, const MappingOptions& options)
{
    const auto& robot = scene.robots()[size_t(chains.robot(hand))];
    const auto& arm = chains.arm(hand);
    Track track;
    model::Ur5Joints previous = initial;
    for (size_t k = begin; k < end; ++k) {
        ArmSample sample;
        const Eigen::Isometry3d target = robot.base.inverse() * recording.samples[k].wrists[size_t(hand)].handPose();
        const auto solutions = arm.solve(target, previous);
        if (const model::Ur5Joints* best = model::nearestSolution(solutions, previous)) {
            const double dt = k > begin ? recording.samples[k].time - recording.samples[k - 1].time : 0.0;
            const double bound = options.maxJointSpeed * (dt > 0 ? dt : 1.0 / options.rate);
            sample.step = model::largestJointStep(*best, previous);
            if (sample.step > bound) {
                // would the branch have gone on without the limits?
                const auto unlimited = arm.solveUnlimited(target, previous);
                const model::Ur5Joints* free = model::nearestSolution(unlimited, previous);
                sample.breaks = true;
                sample.reason = free && model::largestJointStep(*free, previous) <= bound ? SplitReason::Limits : SplitReason::Jump;
                // the joint that would have left its limits, or the one that jumps furthest
                sample.joint = largestJoint(*best, previous);
                if (sample.reason == SplitReason::Limits)
                    for (int i = 0; i < 6; ++i) {
                        const int dof = robot.dofOffset + arm.dofIndices()[size_t(i)];
                        if ((*free)[size_t(i)] < scene.lowerLimits()[dof] || (*free)[size_t(i)] > scene.upperLimits()[dof]) {
                            sample.joint = i;
                            break;
                        }
                    }
            }
            sample.joints = *best;
            previous = *best;
        }
        track.push_back(sample);
    }
    return track;
}

void place(const scene::Scene& scene, const scene::HandChains& chains, int hand, const model::Ur5Joints& joints, Eigen::VectorXd& q)
{
    const auto& robot = scene.robots()[size_t(chains.robot(hand))];
    for (int i = 0; i < 6; ++i) q[robot.dofOffset + chains.arm(hand).dofIndices()[size_t(i)]] = joints[size_t(i)];
}

model::Ur5Joints armOf(const scene::Scene& scene, const scene::HandChains& chains, int hand, const Eigen::VectorXd& q)
{
    const auto& robot = scene.robots()[size_t(chains.robot(hand))];
    model::Ur5Joints joints;
    for (int i = 0; i < 6; ++i) joints[size_t(i)] = q[robot.dofOffset + chains.arm(hand).dofIndices()[size_t(i)]];
    return joints;
}

}  // namespace

const char* splitReasonName(SplitReason reason)
{
    switch (reason) {
    case SplitReason::Limits: return "limits";
    case SplitReason::Jump: return "jump";
    case SplitReason::Unreachable: return "unreachable";
    case SplitReason::Collision: return "collision";
    }
    return "?";
}

namespace {

/// Each arm's track through one execution [begin, end): the branch it starts on, chosen as
/// mapRecording says, followed continuously.
std::array<Track, 2> followExecution(const scene::Scene& scene, const scene::HandChains& chains, const Recording& recording,
                                     size_t begin, size_t end, const Eigen::VectorXd& reference,
                                     const MappingOptions& options, collision::CollisionContext* context)
{
    std::array<Track, 2> tracks;
    for (int h = 0; h < 2; ++h) {
        const auto& robot = scene.robots()[size_t(chains.robot(h))];
        const model::Ur5Joints rest = armOf(scene, chains, h, reference);
        // the first sample this arm reaches, and its solutions: the candidate branches
        std::vector<model::Ur5Joints> starts;
        for (size_t first = begin; first < end && starts.empty(); ++first)
            starts = chains.arm(h).solve(robot.base.inverse() * recording.samples[first].wrists[size_t(h)].handPose(), rest);
        if (starts.empty()) {
            tracks[size_t(h)] = Track(end - begin);
            continue;
        }
        std::sort(starts.begin(), starts.end(),
                  [&](const auto& a, const auto& b) { return squaredDistance(a, rest) < squaredDistance(b, rest); });
        // without a world: the branch nearest the rest posture; with one, the branch whose
        // samples collide least (every 4th checked, the other arm at rest), nearest on ties
        int bestCollisions = std::numeric_limits<int>::max();
        for (const auto& start : starts) {
            Track track = followArm(scene, chains, h, recording, begin, end, start, options);
            if (!context) {
                tracks[size_t(h)] = std::move(track);
                break;
            }
            int collisions = 0;
            Eigen::VectorXd q = reference;
            if (h == 1) {
                // the left arm's chosen track is known
                for (size_t k = 0; k < track.size(); k += 4) {
                    if (!track[k].joints) continue;
                    if (tracks[0][k].joints) place(scene, chains, 0, *tracks[0][k].joints, q);
                    place(scene, chains, h, *track[k].joints, q);
                    collisions += context->inCollision(q) ? 1 : 0;
                }
            } else {
                // contacts of this arm with the scene; not with the other arm, which is not
                // at rest meanwhile (its branch is chosen next, against this one's track)
                const std::string own = robot.name + "/";
                const std::string other = scene.robots()[size_t(chains.robot(1))].name + "/";
                auto is = [](const std::string& body, const std::string& prefix) { return body.rfind(prefix, 0) == 0; };
                for (size_t k = 0; k < track.size(); k += 4) {
                    if (!track[k].joints) continue;
                    place(scene, chains, h, *track[k].joints, q);
                    const auto report = context->check(q);
                    for (const auto& [a, b] : report.pairs)
                        if ((is(a, own) || is(b, own)) && !is(a, other) && !is(b, other)) {
                            ++collisions;
                            break;
                        }
                }
            }
            const double checked = double(track.size() / 4 + 1);
            if (collisions < bestCollisions) {
                bestCollisions = collisions;
                tracks[size_t(h)] = std::move(track);
            }
            // a branch that grazes something in a few samples is kept (those samples are
            // counted, or dropped, below): a person does not flip the arm for a brush
            if (collisions <= kGrazingShare * checked) break;
        }
    }
    return tracks;
}

}  // namespace

MappingResult mapRecording(const scene::Scene& scene, const Recording& recording, const Eigen::VectorXd& reference,
                           const MappingOptions& options)
{
    if (reference.size() != scene.dofCount()) throw InputError("", 0, "reference", "has the wrong number of joints");
    if (!(options.maxJointSpeed > 0)) throw InputError("", 0, "max joint speed", "must be positive");
    if (!(options.rate > 0)) throw InputError("", 0, "rate", "must be positive");
    const scene::HandChains chains(scene);
    std::unique_ptr<collision::CollisionContext> context;
    if (options.world) context = std::make_unique<collision::CollisionContext>(*options.world);
    MappingResult result;
    result.samples = static_cast<long long>(recording.samples.size());
    synergy::JointTable& table = result.joints;
    table.jointNames = scene.jointNames();
    RunTableBuilder runs(result, scene.dofCount());

    // execution by execution: each arm follows one IK branch continuously from its first
    // sample; the execution's kept samples form runs, split where an arm could not go on
    for (size_t begin = 0; begin < recording.samples.size();) {
        size_t end = begin;
        while (end < recording.samples.size() && recording.samples[end].operatorId == recording.samples[begin].operatorId &&
               recording.samples[end].execution == recording.samples[begin].execution)
            ++end;
        const std::array<Track, 2> tracks = followExecution(scene, chains, recording, begin, end, reference, options, context.get());
        runs.beginExecution();
        bool gap = true;  // samples were left out since the last kept one (or none kept yet)
        RunSplit pending;
        for (size_t k = begin; k < end; ++k) {
            const RecordingSample& sample = recording.samples[k];
            const ArmSample& left = tracks[0][k - begin];
            const ArmSample& right = tracks[1][k - begin];
            if (!left.joints || !right.joints) {
                ++result.unreachable;
                ++result.dropped;
                result.unreachableIds.push_back(sample.id);
                if (!gap) pending = {sample.id, 0, 0, SplitReason::Unreachable, left.joints ? 1 : right.joints ? 0 : -1, "", 0.0};
                gap = true;
                continue;
            }
            Eigen::VectorXd q = reference;
            place(scene, chains, 0, *left.joints, q);
            place(scene, chains, 1, *right.joints, q);
            if (context && context->inCollision(q)) {
                ++result.inCollision;
                if (options.dropColliding) {
                    ++result.dropped;
                    if (!gap) pending = {sample.id, 0, 0, SplitReason::Collision, -1, "", 0.0};
                    gap = true;
                    continue;
                }
            }
            // a new run: the execution's first, after left-out samples, or where an arm jumps
            if (gap || left.breaks || right.breaks) {
                RunSplit split = pending;
                if (!gap) {
                    const int hand = left.breaks && right.breaks ? (left.step >= right.step ? 0 : 1) : left.breaks ? 0 : 1;
                    const ArmSample& arm = hand == 0 ? left : right;
                    const auto& robot = scene.robots()[size_t(chains.robot(hand))];
                    split = {sample.id, 0, 0, arm.reason, left.breaks && right.breaks ? -1 : hand,
                             scene.jointNames()[size_t(robot.dofOffset + chains.arm(hand).dofIndices()[size_t(arm.joint)])], arm.step};
                }
                runs.newRun(split, sample.operatorId, sample.execution);
                gap = false;
            }
            runs.add(q, sample.time, sample.operatorId, sample.execution);
        }
        begin = end;
    }
    runs.finish();

    // seed 000, "joint angle adjustment": consistent angles around the circular mean
    if (options.circularAdjust && result.mapped > 0)
        result.adjusted = adjustRunsAroundCircularMean(table, scene.lowerLimits(), scene.upperLimits());
    result.largestStep = synergy::largestStepWithinRuns(table);
    return result;
}

void RunTableBuilder::newRun(RunSplit split, int operatorId, int execution)
{
    if (m_run >= 0) {
        split.operatorId = operatorId;
        split.execution = execution;
        ++m_result.splitsBy[size_t(split.reason)];
        m_result.splitList.push_back(split);
    }
    ++m_run;
    ++m_result.runs;
}

void RunTableBuilder::add(const Eigen::VectorXd& q, double time, int operatorId, int execution)
{
    m_rows.push_back(q);
    m_result.joints.times.push_back(time);
    m_result.joints.runs.push_back({operatorId, execution, m_run});
}

void RunTableBuilder::finish()
{
    m_result.mapped = static_cast<long long>(m_rows.size());
    m_result.splits = static_cast<long long>(m_result.splitList.size());
    m_result.joints.samples.resize(static_cast<Eigen::Index>(m_rows.size()), m_dofCount);
    for (size_t r = 0; r < m_rows.size(); ++r) m_result.joints.samples.row(Eigen::Index(r)) = m_rows[r].transpose();
}

long long adjustRunsAroundCircularMean(synergy::JointTable& table, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper)
{
    long long adjusted = 0;
    const auto runs = synergy::tableRuns(table);
    for (Eigen::Index j = 0; j < table.samples.cols(); ++j) {
        const double mean = std::atan2(table.samples.col(j).array().sin().sum(), table.samples.col(j).array().cos().sum());
        for (const auto& run : runs) {
            auto values = table.samples.col(j).segment(run.begin, run.size());
            const double shift = -2.0 * M_PI * std::round((values.mean() - mean) / (2.0 * M_PI));
            if (shift == 0.0 || values.minCoeff() + shift < lower[j] || values.maxCoeff() + shift > upper[j]) continue;
            values.array() += shift;
            adjusted += run.size();
        }
    }
    return adjusted;
}

}  // namespace sinergia::demos
