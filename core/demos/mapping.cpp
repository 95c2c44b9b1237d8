#include "core/demos/mapping.h"

#include "core/common/error.h"
#include "core/collision/collision_context.h"
#include "core/demos/hand_chains.h"

#include <cmath>
#include <algorithm>
#include <limits>
#include <memory>
#include <optional>

namespace sinergia::demos {

namespace {

using Track = std::vector<std::optional<model::Ur5Joints>>;

/// Share of an execution's checked samples a branch may collide in and still be taken.
constexpr double kGrazingShare = 0.1;

double squaredDistance(const model::Ur5Joints& a, const model::Ur5Joints& b)
{
    double d = 0.0;
    for (int i = 0; i < 6; ++i) d += (a[size_t(i)] - b[size_t(i)]) * (a[size_t(i)] - b[size_t(i)]);
    return d;
}

/// One arm through the samples [begin, end) of an execution: from `initial` (a solution of the
/// first reachable sample), each sample takes the solution nearest the previous one.
Track followArm(const scene::Scene& scene, const HandChains& chains, int hand, const Recording& recording, size_t begin,
                size_t end, const model::Ur5Joints& initial)
{
    const auto& robot = scene.robots()[size_t(chains.robot(hand))];
    const auto& arm = chains.arm(hand);
    Track track;
    model::Ur5Joints previous = initial;
    for (size_t k = begin; k < end; ++k) {
        const Eigen::Isometry3d target = robot.base.inverse() * recording.samples[k].wrists[size_t(hand)].handPose();
        const auto solutions = arm.solve(target, previous);
        if (solutions.empty()) {
            track.emplace_back();
            continue;
        }
        const model::Ur5Joints* best = &solutions.front();
        for (const auto& s : solutions)
            if (squaredDistance(s, previous) < squaredDistance(*best, previous)) best = &s;
        track.emplace_back(*best);
        previous = *best;
    }
    return track;
}

void place(const scene::Scene& scene, const HandChains& chains, int hand, const model::Ur5Joints& joints, Eigen::VectorXd& q)
{
    const auto& robot = scene.robots()[size_t(chains.robot(hand))];
    for (int i = 0; i < 6; ++i) q[robot.dofOffset + chains.arm(hand).dofIndices()[size_t(i)]] = joints[size_t(i)];
}

model::Ur5Joints armOf(const scene::Scene& scene, const HandChains& chains, int hand, const Eigen::VectorXd& q)
{
    const auto& robot = scene.robots()[size_t(chains.robot(hand))];
    model::Ur5Joints joints;
    for (int i = 0; i < 6; ++i) joints[size_t(i)] = q[robot.dofOffset + chains.arm(hand).dofIndices()[size_t(i)]];
    return joints;
}

}  // namespace

MappingResult mapRecording(const scene::Scene& scene, const Recording& recording, const Eigen::VectorXd& reference,
                           const MappingOptions& options)
{
    if (reference.size() != scene.dofCount()) throw InputError("", 0, "reference", "has the wrong number of joints");
    const HandChains chains(scene);
    std::unique_ptr<collision::CollisionContext> context;
    if (options.world) context = std::make_unique<collision::CollisionContext>(*options.world);
    MappingResult result;
    result.samples = static_cast<long long>(recording.samples.size());
    result.joints.jointNames = scene.jointNames();
    std::vector<Eigen::VectorXd> rows;
    std::vector<double> times;

    // execution by execution: each arm follows one IK branch continuously from its first sample
    for (size_t begin = 0; begin < recording.samples.size();) {
        size_t end = begin;
        while (end < recording.samples.size() && recording.samples[end].operatorId == recording.samples[begin].operatorId &&
               recording.samples[end].execution == recording.samples[begin].execution)
            ++end;
        std::array<Track, 2> tracks;
        for (int h = 0; h < 2; ++h) {
            const auto& robot = scene.robots()[size_t(chains.robot(h))];
            const model::Ur5Joints rest = armOf(scene, chains, h, reference);
            // the first sample this arm reaches, and its solutions: the candidate branches
            std::vector<model::Ur5Joints> starts;
            size_t first = begin;
            for (; first < end && starts.empty(); ++first)
                starts = chains.arm(h).solve(robot.base.inverse() * recording.samples[first].wrists[size_t(h)].handPose(), rest);
            if (starts.empty()) {
                tracks[size_t(h)] = Track(end - begin);
                continue;
            }
            std::sort(starts.begin(), starts.end(), [&](const auto& a, const auto& b) {
                return squaredDistance(a, rest) < squaredDistance(b, rest);
            });
            // without a world: the branch nearest the rest posture; with one, the branch whose
            // samples collide least (every 4th checked, the other arm at rest), nearest on ties
            int bestCollisions = std::numeric_limits<int>::max();
            for (const auto& start : starts) {
                Track track = followArm(scene, chains, h, recording, begin, end, start);
                if (!context) {
                    tracks[size_t(h)] = std::move(track);
                    break;
                }
                int collisions = 0;
                Eigen::VectorXd q = reference;
                if (h == 1) {
                    // the left arm's chosen track is known
                    for (size_t k = 0; k < track.size(); k += 4) {
                        if (!track[k]) continue;
                        if (tracks[0][k]) place(scene, chains, 0, *tracks[0][k], q);
                        place(scene, chains, h, *track[k], q);
                        collisions += context->inCollision(q) ? 1 : 0;
                    }
                } else {
                    // contacts of this arm with the scene; not with the other arm, which is not
                    // at rest meanwhile (its branch is chosen next, against this one's track)
                    const std::string own = robot.name + "/";
                    const std::string other = scene.robots()[size_t(chains.robot(1))].name + "/";
                    auto is = [](const std::string& body, const std::string& prefix) { return body.rfind(prefix, 0) == 0; };
                    for (size_t k = 0; k < track.size(); k += 4) {
                        if (!track[k]) continue;
                        place(scene, chains, h, *track[k], q);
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
        for (size_t k = begin; k < end; ++k) {
            const auto& left = tracks[0][k - begin];
            const auto& right = tracks[1][k - begin];
            if (!left || !right) {
                ++result.unreachable;
                result.unreachableIds.push_back(recording.samples[k].id);
                continue;
            }
            Eigen::VectorXd q = reference;
            place(scene, chains, 0, *left, q);
            place(scene, chains, 1, *right, q);
            if (context && context->inCollision(q)) {
                ++result.inCollision;
                if (options.dropColliding) continue;
            }
            rows.push_back(q);
            times.push_back(double(recording.samples[k].id) / options.rate);
        }
        begin = end;
    }
    result.mapped = static_cast<long long>(rows.size());

    // seed 000, "joint angle adjustment": consistent angles around the circular mean
    if (options.circularAdjust && !rows.empty()) {
        for (int j = 0; j < scene.dofCount(); ++j) {
            double s = 0.0, c = 0.0;
            for (const auto& q : rows) {
                s += std::sin(q[j]);
                c += std::cos(q[j]);
            }
            const double mean = std::atan2(s, c);
            for (auto& q : rows) {
                double shifted = q[j];
                if (q[j] - mean > M_PI) shifted -= 2.0 * M_PI;
                else if (mean - q[j] > M_PI) shifted += 2.0 * M_PI;
                if (shifted != q[j] && shifted >= scene.lowerLimits()[j] && shifted <= scene.upperLimits()[j]) {
                    q[j] = shifted;
                    ++result.adjusted;
                }
            }
        }
    }
    result.joints.samples.resize(static_cast<Eigen::Index>(rows.size()), scene.dofCount());
    for (size_t r = 0; r < rows.size(); ++r) result.joints.samples.row(Eigen::Index(r)) = rows[r].transpose();
    result.joints.times = std::move(times);
    return result;
}

}  // namespace sinergia::demos
