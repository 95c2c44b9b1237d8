#include "core/demos/mapping.h"

#include "core/common/error.h"
#include "core/demos/hand_chains.h"

#include <cmath>
#include <limits>

namespace sinergia::demos {

MappingResult mapRecording(const scene::Scene& scene, const Recording& recording, const Eigen::VectorXd& reference,
                           const MappingOptions& options)
{
    if (reference.size() != scene.dofCount()) throw InputError("", 0, "reference", "has the wrong number of joints");
    const HandChains chains(scene);
    MappingResult result;
    result.samples = static_cast<long long>(recording.samples.size());
    result.joints.jointNames = scene.jointNames();
    std::vector<Eigen::VectorXd> rows;
    std::vector<double> times;

    Eigen::VectorXd previous = reference;
    int lastOperator = -1, lastExecution = -1;
    for (const auto& sample : recording.samples) {
        if (sample.operatorId != lastOperator || sample.execution != lastExecution) {
            previous = reference;  // a new execution starts from the task's posture
            lastOperator = sample.operatorId;
            lastExecution = sample.execution;
        }
        Eigen::VectorXd q = previous;
        bool reachable = true;
        for (int h = 0; h < 2 && reachable; ++h) {
            const auto& robot = scene.robots()[size_t(chains.robot(h))];
            const auto& arm = chains.arm(h);
            model::Ur5Joints current;
            for (int i = 0; i < 6; ++i) current[size_t(i)] = previous[robot.dofOffset + arm.dofIndices()[size_t(i)]];
            const Eigen::Isometry3d target = robot.base.inverse() * sample.wrists[size_t(h)].handPose();
            // the root link is the arm's base link (HandChains builds them so)
            const auto solutions = arm.solve(target, current);
            if (solutions.empty()) {
                reachable = false;
                break;
            }
            double best = std::numeric_limits<double>::infinity();
            const model::Ur5Joints* chosen = nullptr;
            for (const auto& s : solutions) {
                double distance = 0.0;
                for (int i = 0; i < 6; ++i) distance += (s[size_t(i)] - current[size_t(i)]) * (s[size_t(i)] - current[size_t(i)]);
                if (distance < best) {
                    best = distance;
                    chosen = &s;
                }
            }
            for (int i = 0; i < 6; ++i) q[robot.dofOffset + arm.dofIndices()[size_t(i)]] = (*chosen)[size_t(i)];
        }
        if (!reachable) {
            ++result.unreachable;
            result.unreachableIds.push_back(sample.id);
            continue;
        }
        previous = q;
        rows.push_back(q);
        times.push_back(double(sample.id) / options.rate);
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
