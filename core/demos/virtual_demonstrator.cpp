#include "core/demos/virtual_demonstrator.h"

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/demos/demonstrator_body.h"
#include "core/scene/hand_chains.h"

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <random>

namespace sinergia::demos {
namespace {

/// How one person moves.
struct OperatorStyle {
    double pace = 1.0;          ///< duration factor
    double bulge = 0.05;        ///< [m] mid-path deviation from the straight line
    double bulgeTilt = 0.0;     ///< [rad] turns the deviation from "up" towards the outside
    double lag = 0.05;          ///< [s] the right hand's delay behind the left
    double flexion = 0.0;       ///< [rad] wrist posture bias
    double tremor = 0.001;      ///< [m] amplitude of small oscillations
};

double minimumJerk(double tau)
{
    tau = std::clamp(tau, 0.0, 1.0);
    return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}

/// A wrist sample for a hand pose: the glove angles given, the tracker pose such that
/// handPose() of the sample equals `hand`.
WristSample wristFor(const Eigen::Isometry3d& hand, double flexion, double abduction)
{
    WristSample w;
    w.flexion = flexion;
    w.abduction = abduction;
    w.position = hand.translation();
    const Eigen::Matrix3d glove = (Eigen::AngleAxisd(flexion, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(abduction, Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
    w.orientation = Eigen::Quaterniond(hand.linear() * glove.transpose()).normalized();
    return w;
}

/// One minimum-jerk motion between two poses with a curved path.
struct Stroke {
    Eigen::Isometry3d from, to;
    Eigen::Vector3d bulge = Eigen::Vector3d::Zero();
    double begin = 0.0, duration = 1.0;

    Eigen::Isometry3d at(double t) const
    {
        const double s = minimumJerk((t - begin) / duration);
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = (1.0 - s) * from.translation() + s * to.translation() + std::sin(M_PI * s) * bulge;
        pose.linear() = Eigen::Quaterniond(from.linear()).slerp(s, Eigen::Quaterniond(to.linear())).toRotationMatrix();
        return pose;
    }
};

Eigen::Vector3d bulgeDirection(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int hand, double tilt)
{
    // up, tilted outwards (away from the body's midline), orthogonal to the motion
    Eigen::Vector3d direction = Eigen::AngleAxisd(hand == scene::kLeft ? -tilt : tilt, Eigen::Vector3d::UnitY()) *
                                Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d along = to - from;
    if (along.norm() > 1e-9) direction -= direction.dot(along.normalized()) * along.normalized();
    return direction.norm() > 1e-9 ? Eigen::Vector3d(direction.normalized()) : Eigen::Vector3d::UnitZ();
}

/// The stroke of `list` under way at time t.
const Stroke& strokeAt(const std::vector<Stroke>& list, double t)
{
    size_t k = 0;
    while (k + 1 < list.size() && t >= list[k + 1].begin) ++k;
    return list[k];
}

/// Draws of an execution (or of a free-movement stroke) before the demonstrator gives up
/// looking for one the body can make and keeps the last.
constexpr int kAttempts = 40;

}  // namespace

void checkDemonstratorCounts(const DemonstratorOptions& options, const std::string& field)
{
    if (double(options.operators) * double(options.executions) > double(limits::kMaxExecutions))
        throw InputError("", 0, field,
                         std::to_string(options.operators) + " operators x " + std::to_string(options.executions) + " executions is more than " +
                             std::to_string(limits::kMaxExecutions) + " executions (the limit)");
}

Recording recordDemonstrations(const scene::Scene& scene, const scene::TaskDefinition& task,
                               const DemonstratorOptions& options)
{
    if (!task.demonstrated) throw InputError(scene.sourcePath(), 0, "tasks." + task.name, "the task has no demonstrations");
    if (options.operators < 1 || options.executions < 1) throw InputError("", 0, "operators", "need at least 1 operator and 1 execution");
    if (!(options.rate > 0)) throw InputError("", 0, "rate", "must be positive");
    const scene::HandChains chains(scene);
    const Eigen::VectorXd rest = scene.namedConfiguration("home").value_or(*scene.namedConfiguration(task.startConfiguration));
    std::unique_ptr<DemonstratorBody> body;
    if (options.avoidCollisions) body = std::make_unique<DemonstratorBody>(scene, task, rest);
    const Eigen::VectorXd startQ = *scene.namedConfiguration(task.startConfiguration);
    const Eigen::VectorXd goalQ = task.freeMovement ? startQ : *scene.namedConfiguration(task.goalConfiguration);
    std::array<Eigen::Isometry3d, 2> startPose, goalPose;
    for (int h = 0; h < 2; ++h) {
        startPose[size_t(h)] = chains.handPose(h, startQ);
        goalPose[size_t(h)] = chains.handPose(h, goalQ);
    }

    // the hand orientations of every named configuration, for free movement
    std::array<std::vector<Eigen::Matrix3d>, 2> postures;
    for (const auto& [name, q] : scene.namedConfigurations())
        for (int h = 0; h < 2; ++h) postures[size_t(h)].push_back(chains.handPose(h, q).linear());

    std::mt19937 rng(options.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto between = [&](double a, double b) { return a + (b - a) * unit(rng); };
    Recording recording;
    recording.task = task.name;
    long long id = 0;
    const double period = 1.0 / options.rate;
    const double hold = 0.3;
    // the body is checked every other sample; an arm that would move a joint faster than a
    // person's cannot follow (its branch left the limits)
    const double checkStep = kMaxJointSpeed * 2.0 * period;

    for (int op = 0; op < options.operators; ++op) {
        OperatorStyle style;
        style.pace = between(0.85, 1.15);
        style.bulge = between(0.02, 0.07);
        style.bulgeTilt = between(-0.3, 0.6);
        style.lag = between(0.0, 0.15);
        style.flexion = between(-0.12, 0.12);
        style.tremor = between(0.0005, 0.0015);
        for (int ex = 0; ex < options.executions; ++ex) {
            // strokes per hand: start -> goal, or a sweep over the workspace
            std::array<std::vector<Stroke>, 2> strokes;
            double end = 0.0;
            if (!task.freeMovement) {
                // object positions and path drawn again until both arms can make the motion;
                // when none is found, the draw that collided least is kept
                std::array<std::vector<Stroke>, 2> best;
                double bestEnd = 0.0;
                int bestCollisions = std::numeric_limits<int>::max();
                for (int attempt = 0; attempt < kAttempts; ++attempt) {
                    const double duration = style.pace * between(task.minDuration, task.maxDuration);
                    for (int h = 0; h < 2; ++h) {
                        Stroke s;
                        s.from = scene::perturbPose(startPose[size_t(h)], task.startArea[size_t(h)], task.rotationSpread, rng);
                        s.to = scene::perturbPose(goalPose[size_t(h)], task.goalArea[size_t(h)], task.rotationSpread, rng);
                        // a path that met something is drawn again higher: people lift a hand over
                        // what is in its way
                        s.bulge = style.bulge * between(0.7, 1.3) * (1.0 + 0.15 * attempt) *
                                  bulgeDirection(s.from.translation(), s.to.translation(), h, style.bulgeTilt);
                        s.begin = hold + (h == scene::kRight ? style.lag : 0.0);
                        s.duration = duration;
                        strokes[size_t(h)] = {s};
                    }
                    end = hold + duration + style.lag + hold;
                    if (!body) break;
                    // both arms from rest through the samples (every other one), together
                    body->reset();
                    int collisions = 0;
                    for (double t = 0.0; t <= end + 1e-9; t += 2.0 * period) {
                        bool reached = true;
                        for (int h = 0; h < 2; ++h) reached = body->follow(h, strokeAt(strokes[size_t(h)], t).at(t), checkStep) && reached;
                        collisions += !reached || body->collides();
                    }
                    if (collisions < bestCollisions) {
                        bestCollisions = collisions;
                        best = strokes;
                        bestEnd = end;
                    }
                    if (collisions == 0) break;
                }
                if (body) {
                    strokes = best;
                    end = bestEnd;
                }
            } else {
                const double total = between(task.minDuration, task.maxDuration);
                if (body) body->reset();
                // the left arm's joints at each checked instant, for checking the right arm against it
                std::map<long, Eigen::VectorXd> leftAt;
                auto instant = [period](double u) { return std::lround(u / (2.0 * period)); };
                for (int h = 0; h < 2; ++h) {
                    Eigen::Isometry3d current = startPose[size_t(h)];
                    double t = hold + (h == scene::kRight ? style.lag : 0.0);
                    if (body) body->follow(h, current);
                    while (t < total) {
                        // a target drawn again until the arm reaches it without touching the scene
                        // (the other arm at rest: it is elsewhere at that moment)
                        Stroke s;
                        const Eigen::VectorXd before = body ? body->configuration() : Eigen::VectorXd();
                        for (int attempt = 0; attempt < kAttempts; ++attempt) {
                            s = Stroke{};
                            s.from = current;
                            s.to = Eigen::Isometry3d::Identity();
                            Eigen::Vector3d target = task.workspaceCentre[size_t(h)];
                            for (int k = 0; k < 3; ++k) target[k] += task.workspaceSize[size_t(h)][k] * (unit(rng) - 0.5);
                            s.to.translation() = target;
                            // natural wrist postures: those the hand takes in the scene's named
                            // configurations (rest and the tasks' grasps), turned a little
                            const Eigen::Matrix3d& posture = postures[size_t(h)][std::uniform_int_distribution<size_t>(
                                0, postures[size_t(h)].size() - 1)(rng)];
                            s.to.linear() = (Eigen::AngleAxisd(between(-0.3, 0.3), Eigen::Vector3d::UnitZ()) *
                                             Eigen::AngleAxisd(between(-0.2, 0.2), Eigen::Vector3d::UnitX()))
                                                .toRotationMatrix() *
                                            posture;
                            s.bulge = style.bulge * between(0.5, 1.5) * bulgeDirection(s.from.translation(), target, h, style.bulgeTilt);
                            s.begin = t;
                            s.duration = style.pace * between(0.8, 1.6);
                            if (!body) break;
                            body->setConfiguration(before);
                            bool feasible = true;
                            std::vector<std::pair<long, Eigen::VectorXd>> visited;
                            for (double u = s.begin; u <= s.begin + s.duration + 1e-9 && feasible; u += 2.0 * period) {
                                feasible = body->follow(h, s.at(u), checkStep);
                                if (!feasible) break;
                                if (h == scene::kLeft) {
                                    feasible = !body->collides(h);  // the right arm is not drawn yet
                                    visited.emplace_back(instant(u), body->configuration());
                                } else {
                                    // the left arm where it is at that instant
                                    const Eigen::VectorXd own = body->configuration();
                                    const auto left = leftAt.find(instant(u));
                                    if (left != leftAt.end()) body->copyArm(scene::kLeft, left->second);
                                    feasible = !body->collides();
                                    body->setConfiguration(own);
                                }
                            }
                            if (feasible) {
                                for (auto& [k, q] : visited) leftAt[k] = std::move(q);
                                break;
                            }
                            if (attempt + 1 == kAttempts) {  // none found: the hand rests where it is
                                s.to = s.from;
                                s.bulge.setZero();
                                body->setConfiguration(before);
                            }
                        }
                        strokes[size_t(h)].push_back(s);
                        current = s.to;
                        t += s.duration;
                    }
                    end = std::max(end, t);
                }
            }
            // sample both hands at the rig's rate
            const double phase = between(0.0, 2.0 * M_PI);
            for (double t = 0.0; t <= end + 1e-9; t += period) {
                RecordingSample sample;
                sample.id = id++;
                sample.time = t;
                sample.operatorId = op;
                sample.execution = ex;
                for (int h = 0; h < 2; ++h) {
                    const Stroke& stroke = strokeAt(strokes[size_t(h)], t);
                    Eigen::Isometry3d pose = stroke.at(t);
                    pose.translation() += style.tremor * Eigen::Vector3d(std::sin(9.0 * t + phase), std::sin(7.0 * t + 2 * phase),
                                                                         std::sin(11.0 * t + 3 * phase));
                    const double progress = minimumJerk((t - stroke.begin) / stroke.duration);
                    sample.wrists[size_t(h)] = wristFor(pose, style.flexion + 0.1 * std::sin(M_PI * progress),
                                                        0.05 * std::sin(2.0 * M_PI * progress));
                }
                recording.samples.push_back(sample);
            }
            if (options.progress) options.progress(op * options.executions + ex + 1, options.operators * options.executions);
            if (options.stop.stopRequested()) return recording;
        }
    }
    return recording;
}

}  // namespace sinergia::demos
