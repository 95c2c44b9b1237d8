#include "core/hands/glove_mapping.h"

#include "core/common/error.h"
#include "core/demos/mapping.h"
#include "core/model/ur5_ik.h"
#include "core/scene/scene.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace sinergia::hands {
namespace {

constexpr int kFree[5] = {0, 4, 8, 12, 13};  // the fingertip-mapped joints

Eigen::Matrix<double, 12, 1> tipResidual(const AllegroHand& allegro, const HandVector& h, const std::array<Eigen::Vector3d, kDigits>& target)
{
    const auto tips = allegro.fingertips(h);
    Eigen::Matrix<double, 12, 1> r;
    for (int d = 0; d < kDigits; ++d) r.segment<3>(3 * d) = tips[size_t(d)] - target[size_t(d)];
    return r;
}

}  // namespace

HandVector mapHandSample(const AllegroHand& allegro, const HumanHandModel& human, const GloveSensors& a, const HandVector& previous,
                         const GloveMappingOptions& options, int* clamped)
{
    HandVector h = previous;
    // joint-to-joint flexion (SEED_SPECS S4.3): index, middle, ring MCP/PIP/DIP, thumb MCP/IP
    const int pairs[11][2] = {{1, IndexMcp},  {2, IndexPip},  {3, IndexDip},  {5, MiddleMcp},  {6, MiddlePip}, {7, MiddleDip},
                              {9, RingMcp},   {10, RingPip},  {11, RingDip},  {14, ThumbMcp},  {15, ThumbIp}};
    int outside = 0;
    for (const auto& [joint, sensor] : pairs) {
        const double v = a[size_t(sensor)];
        outside += v < allegro.lower()[joint] || v > allegro.upper()[joint];
        h[joint] = std::clamp(v, allegro.lower()[joint], allegro.upper()[joint]);
    }
    if (clamped) *clamped = outside;
    // fingertip-position mapping of the rest: Gauss-Newton with a numerical Jacobian, projected on the limits
    std::array<Eigen::Vector3d, kDigits> target = human.fingertips(a);
    for (auto& p : target) p *= kHandScale;
    const double w = std::sqrt(options.fingertipRegularisation);
    for (int iteration = 0; iteration < options.fingertipIterations; ++iteration) {
        const Eigen::Matrix<double, 12, 1> r = tipResidual(allegro, h, target);
        Eigen::Matrix<double, 12, 5> J;
        for (int k = 0; k < 5; ++k) {
            HandVector hk = h;
            const double eps = 1e-6;
            hk[kFree[k]] += eps;
            J.col(k) = (tipResidual(allegro, hk, target) - r) / eps;
        }
        Eigen::Matrix<double, 5, 5> A = J.transpose() * J + (w * w + 1e-9) * Eigen::Matrix<double, 5, 5>::Identity();
        Eigen::Matrix<double, 5, 1> g = J.transpose() * r;
        for (int k = 0; k < 5; ++k) g[k] += w * w * (h[kFree[k]] - previous[kFree[k]]);
        const Eigen::Matrix<double, 5, 1> step = -A.ldlt().solve(g);
        double largest = 0.0;
        for (int k = 0; k < 5; ++k) {
            const int j = kFree[k];
            double next = std::clamp(h[j] + std::clamp(step[k], -0.3, 0.3), allegro.lower()[j], allegro.upper()[j]);
            if (options.fingertipStepLimit > 0.0)
                next = std::clamp(next, previous[j] - options.fingertipStepLimit, previous[j] + options.fingertipStepLimit);
            largest = std::max(largest, std::abs(next - h[j]));
            h[j] = next;
        }
        if (largest < 1e-7) break;
    }
    return h;
}

GraspMapping mapGloveRecording(const scene::Scene& scene, const std::string& robotName, const GloveRecording& recording,
                               const Eigen::VectorXd& reference, const GloveMappingOptions& options)
{
    const int r = scene.robotIndex(robotName);
    if (r < 0) throw InputError(scene.sourcePath(), 0, "robot", "the scene has no robot '" + robotName + "'");
    const scene::SceneRobot& robot = scene.robots()[size_t(r)];
    const AllegroHand allegro(*robot.model);
    const HumanHandModel human(allegro);
    const model::Ur5Arm arm(*robot.model, robot.model->links()[0].name, "tool0");
    const int n = robot.model->dofCount();

    GraspMapping out;
    for (int i = 0; i < n; ++i) out.joints.jointNames.push_back(scene.jointNames()[size_t(robot.dofOffset + i)]);
    for (int j = 0; j < kHandJoints; ++j) out.handColumns.push_back(allegro.dof(j));
    for (int j = 0; j < 6; ++j) out.armColumns.push_back(arm.dofIndices()[size_t(j)]);
    const Eigen::VectorXd robotReference = reference.segment(robot.dofOffset, n);
    Eigen::VectorXd lower(n), upper(n);
    for (int i = 0; i < n; ++i) {
        lower[i] = scene.lowerLimits()[robot.dofOffset + i];
        upper[i] = scene.upperLimits()[robot.dofOffset + i];
    }
    const double period = 1.0 / recording.rate;
    out.splitsByColumn.assign(size_t(n), 0);
    std::vector<Eigen::VectorXd> rows;
    int clampedSample = 0;

    // one demonstration after another: consecutive samples of one (operator, type, repetition)
    const auto& samples = recording.samples;
    out.samples = (long long)samples.size();
    std::array<double, kDigits> errorSum{};
    int execution = -1;
    for (size_t begin = 0; begin < samples.size();) {
        size_t end = begin + 1;
        auto same = [&](const GloveSample& a, const GloveSample& b) {
            return a.operatorId == b.operatorId && a.graspType == b.graspType && a.repetition == b.repetition;
        };
        while (end < samples.size() && same(samples[end], samples[begin]) && samples[end].time >= samples[end - 1].time) ++end;
        ++execution;
        out.executionType.push_back(samples[begin].graspType);
        const double t0 = samples[begin].time, duration = std::max(samples[end - 1].time - t0, 1e-9);
        int run = 0;
        bool haveLast = false;
        Eigen::VectorXd last = robotReference;
        double lastTime = t0;
        HandVector hand = allegro.fromRobot(robotReference);
        for (size_t i = begin; i < end; ++i) {
            const GloveSample& s = samples[i];
            const GloveSensors angles = calibratedAngles(s.sensors, options.calibration);
            hand = mapHandSample(allegro, human, angles, hand, options, &clampedSample);
            out.clampedFlexions += clampedSample;
            // the arm: the wrist as the tool0 pose
            demos::WristSample wrist;
            wrist.position = s.position;
            wrist.orientation = s.orientation;
            wrist.flexion = angles[WristFlexion];
            wrist.abduction = angles[WristAbduction];
            const Eigen::Isometry3d target = robot.base.inverse() * wrist.handPose();
            model::Ur5Joints previousArm{};
            for (int j = 0; j < 6; ++j) previousArm[size_t(j)] = last[arm.dofIndices()[size_t(j)]];
            const auto solutions = arm.solve(target, previousArm);
            const model::Ur5Joints* best = model::nearestSolution(solutions, previousArm);
            if (!best) {
                ++out.unreachable;
                if (haveLast) ++run, haveLast = false;
                continue;
            }
            Eigen::VectorXd q = last;
            for (int j = 0; j < 6; ++j) q[arm.dofIndices()[size_t(j)]] = (*best)[size_t(j)];
            allegro.toRobot(hand, q);
            if (haveLast) {
                Eigen::Index joint = 0;
                const double step = (q - last).cwiseAbs().maxCoeff(&joint);
                if (step > options.maxJointSpeed * std::max(s.time - lastTime, period)) ++run, ++out.splitsByColumn[size_t(joint)];
            }
            const auto tips = allegro.fingertips(hand);
            const auto humanTips = human.fingertips(angles);
            for (int d = 0; d < kDigits; ++d) {
                const double e = (tips[size_t(d)] - kHandScale * humanTips[size_t(d)]).norm();
                errorSum[size_t(d)] += e;
                out.tipErrorMax[size_t(d)] = std::max(out.tipErrorMax[size_t(d)], e);
            }
            rows.push_back(q);
            out.joints.times.push_back(s.time - t0);
            out.joints.runs.push_back({s.operatorId, execution, run});
            out.graspType.push_back(s.graspType);
            out.phaseTime.push_back((s.time - t0) / duration);
            last = q;
            lastTime = s.time;
            haveLast = true;
        }
        begin = end;
    }
    out.mapped = (long long)rows.size();
    out.joints.samples.resize(Eigen::Index(rows.size()), n);
    for (size_t i = 0; i < rows.size(); ++i) out.joints.samples.row(Eigen::Index(i)) = rows[i].transpose();
    if (options.circularAdjust && !rows.empty()) out.adjusted = demos::adjustRunsAroundCircularMean(out.joints, lower, upper);
    const auto runs = synergy::tableRuns(out.joints);
    out.splits = (long long)runs.size() - (long long)out.executionType.size();
    out.splits = std::max<long long>(0, out.splits);
    out.largestStep = rows.empty() ? 0.0 : synergy::largestStepWithinRuns(out.joints);
    for (int d = 0; d < kDigits; ++d) out.tipErrorMean[size_t(d)] = rows.empty() ? 0.0 : errorSum[size_t(d)] / double(rows.size());
    return out;
}

}  // namespace sinergia::hands
