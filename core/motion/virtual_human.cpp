#include "core/motion/virtual_human.h"

#include "core/motion/planning_levels.h"
#include "core/motion/seeded_random.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace sinergia::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;

// the virtual human's own posture choice, all [C] (S6.12): weights of a per-frame least-squares
// compromise between the hand's position, its orientation, the comfort posture and the motion
struct HumanWeights {
    double position = 1e4;     // [1/m^2]
    double orientation = 0.0;  // [1/rad^2]
    double comfort = 0.0;      // [1/rad^2]
    double motion = 2e-3;      // [1/rad^2], times the joint weights
    ArmVector jointWeights = ArmVector::Ones();
};

const ArmVector kReachWeights = (ArmVector() << 1.0, 1.0, 0.5, 2.0, 5.0).finished();  // the shoulder favoured
const ArmVector kNearWeights = (ArmVector() << 4.0, 4.0, 2.0, 1.0, 1.0).finished();   // the elbow and wrist favoured
const ArmVector kComfortBase = (ArmVector() << 0.8, -0.3, 1.3, 1.4, 0.0).finished();  // [rad]

ArmVector humanSolve(const ArmModel& model, const Eigen::Vector3d& position, const Eigen::Matrix3d& orientation,
                     const ArmVector& comfort, const ArmVector& previous, const HumanWeights& w, int iterations)
{
    ArmVector q = previous;
    for (int it = 0; it < iterations; ++it) {
        const ArmFrames f = model.frames(q);
        const ArmJacobian j = model.jacobian(f);
        const Eigen::Vector3d ep = position - f.tool().translation();
        const Eigen::Vector3d eo = rotationError(f.tool().linear(), orientation);
        Eigen::Matrix<double, kArmDof, kArmDof> h = w.position * j.topRows<3>().transpose() * j.topRows<3>() +
                                                    w.orientation * j.bottomRows<3>().transpose() * j.bottomRows<3>();
        h.diagonal() += w.comfort * ArmVector::Ones() + w.motion * w.jointWeights;
        const ArmVector g = -w.position * j.topRows<3>().transpose() * ep - w.orientation * j.bottomRows<3>().transpose() * eo +
                            w.comfort * (q - comfort) + w.motion * w.jointWeights.cwiseProduct(q - previous);
        ArmVector step = -h.ldlt().solve(g);
        const double largest = step.cwiseAbs().maxCoeff();
        if (largest > 0.2) step *= 0.2 / largest;
        q = model.clamped(q + step);
        if (largest < 1e-10) break;
    }
    return q;
}

double minimumJerk(double s)
{
    s = std::clamp(s, 0.0, 1.0);
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

double smoothStep(double s)
{
    s = std::clamp(s, 0.0, 1.0);
    return s * s * (3.0 - 2.0 * s);
}

}  // namespace

double HumanTrial::meanDrawingError() const
{
    double sum = 0.0;
    for (size_t k = 0; k < intended.size() && k < targets.size(); ++k) sum += (targets[k].pose.translation() - intended[k]).norm();
    return intended.empty() ? 0.0 : sum / double(intended.size());
}

double HumanTrial::maxDrawingError() const
{
    double worst = 0.0;
    for (size_t k = 0; k < intended.size() && k < targets.size(); ++k)
        worst = std::max(worst, (targets[k].pose.translation() - intended[k]).norm());
    return worst;
}

std::vector<VirtualSubject> makeVirtualSubjects(const VirtualHumanOptions& o)
{
    SeededRandom rng(o.seed);
    std::vector<VirtualSubject> subjects;
    for (int s = 0; s < o.subjects; ++s) {
        VirtualSubject v;
        v.name = "subject " + std::to_string(s + 1);
        for (int j = 0; j < kArmDof; ++j) v.comfort[j] = kComfortBase[j] + rng.uniform(-o.comfortSpread, o.comfortSpread);
        v.fittsA = 0.10 * (1.0 + rng.uniform(-o.fittsSpread, o.fittsSpread));
        v.fittsB = 0.15 * (1.0 + rng.uniform(-o.fittsSpread, o.fittsSpread));
        v.armScale = 1.0 + rng.uniform(-o.armScaleSpread, o.armScaleSpread);
        v.reachBulge = rng.uniform(0.015, 0.045);
        v.tremorFrequency = rng.uniform(8.0, 12.0);
        subjects.push_back(v);
    }
    return subjects;
}

HumanTrial recordCircleTrial(const ArmScene& scene, const VirtualSubject& subject, int subjectIndex, int trialIndex,
                             const VirtualHumanOptions& o)
{
    const ArmModel& model = scene.model;
    SeededRandom rng(o.seed * 7919u + std::uint32_t(subjectIndex) * 104729u + std::uint32_t(trialIndex) * 1299709u + 17u);
    HumanTrial trial;
    trial.subject = subjectIndex;
    trial.trial = trialIndex;
    trial.period = rng.uniform(o.periodMin, o.periodMax);
    const double dt = 1.0 / scene.circle.rate;

    // this trial's circle: the task scaled by the subject's arm, with a little jitter of the centre
    const double radius = scene.circle.radius * subject.armScale * (1.0 + rng.uniform(-0.03, 0.03));
    Eigen::Vector3d centre = scene.circle.centre;
    centre.x() = scene.circle.wallDistance * (1.0 + 0.5 * (subject.armScale - 1.0));
    centre.y() += rng.uniform(-0.01, 0.01);
    centre.z() += rng.uniform(-0.01, 0.01);
    const Eigen::Vector3d lateral(0.0, -1.0, 0.0), up(0.0, 0.0, 1.0);
    auto circlePoint = [&](double phase) { return Eigen::Vector3d(centre + radius * (std::cos(phase) * lateral + std::sin(phase) * up)); };
    const Eigen::Vector3d circleStart = circlePoint(-kPi / 2);

    // the posture the subject finds comfortable at the circle's start gives the hand orientation it holds
    HumanWeights settle;
    settle.comfort = 1.0;
    settle.motion = 0.0;
    const ArmVector startPosture =
        humanSolve(model, circleStart, Eigen::Matrix3d::Identity(), subject.comfort, subject.comfort, settle, 200);
    const Eigen::Matrix3d held = model.toolPose(startPosture).linear();

    // the reach: minimum jerk along a bulged path, Fitts timing
    ArmVector q = scene.hanging;
    for (int j = 0; j < kArmDof; ++j) q[j] += rng.uniform(-0.03, 0.03);
    q = model.clamped(q);
    const Eigen::Vector3d handStart = model.toolPose(q).translation();
    const double distance = (circleStart - handStart).norm();
    HpsParameters fitts;
    fitts.fittsA = subject.fittsA;
    fitts.fittsB = subject.fittsB;
    const double reachTime = fittsDuration(distance, fitts);
    const Eigen::Vector3d chord = circleStart - handStart;
    const Eigen::Vector3d bulge = chord.cross(up).normalized() * subject.reachBulge;  // to the side
    std::vector<ArmVector> clean;
    const int reachFrames = int(std::ceil(reachTime / dt));
    for (int k = 0; k <= reachFrames; ++k) {
        const double s = minimumJerk(double(k) / reachFrames);
        const Eigen::Vector3d p = handStart + s * chord + std::sin(kPi * s) * bulge;
        const double near = smoothStep((double(k) / reachFrames - 0.55) / 0.45);
        HumanWeights w;
        w.orientation = 0.02 * near;
        w.comfort = 0.005 * near;
        w.jointWeights = (1.0 - near) * kReachWeights + near * kNearWeights;
        q = humanSolve(model, p, held, subject.comfort, q, w, 6);
        clean.push_back(q);
        trial.intended.push_back(p);
    }
    trial.reachFrames = clean.size();

    // the circle: minimum-jerk phase over one period, orientation held, drawn to comfort
    const int circleFrames = int(std::round(trial.period / dt));
    HumanWeights w;
    w.orientation = 0.02;
    w.comfort = 0.005;
    w.jointWeights = kNearWeights;
    for (int k = 1; k <= circleFrames; ++k) {
        const double phase = -kPi / 2 + 2.0 * kPi * minimumJerk(double(k) / circleFrames);
        q = humanSolve(model, circlePoint(phase), held, subject.comfort, q, w, 6);
        clean.push_back(q);
        trial.intended.push_back(circlePoint(phase));
    }

    // what the capture measures: tremor on every joint, then the hand poses by FK
    std::array<double, kArmDof> phase{}, amplitude{};
    for (int j = 0; j < kArmDof; ++j) {
        phase[size_t(j)] = rng.uniform(0.0, 2.0 * kPi);
        amplitude[size_t(j)] = o.tremor * rng.uniform(0.7, 1.3);
    }
    for (size_t k = 0; k < clean.size(); ++k) {
        const double t = double(k) * dt;
        ArmVector measured = clean[k];
        for (int j = 0; j < kArmDof; ++j)
            measured[j] += amplitude[size_t(j)] * std::sin(2.0 * kPi * subject.tremorFrequency * t + phase[size_t(j)]);
        measured = model.clamped(measured);
        trial.joints.push_back(measured);
        trial.targets.push_back({t, model.toolPose(measured), true});
    }
    return trial;
}

std::vector<HumanTrial> recordCircleStudy(const ArmScene& scene, const std::vector<VirtualSubject>& subjects,
                                          const VirtualHumanOptions& options)
{
    std::vector<HumanTrial> trials;
    for (size_t s = 0; s < subjects.size(); ++s)
        for (int t = 0; t < options.trials; ++t) trials.push_back(recordCircleTrial(scene, subjects[s], int(s), t, options));
    return trials;
}

}  // namespace sinergia::motion
