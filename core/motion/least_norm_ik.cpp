#include "core/motion/least_norm_ik.h"

#include <algorithm>
#include <cmath>

namespace sinergia::motion {
namespace {

// integrates the rate law for `duration` towards a target moving at `velocity`
ArmVector integrate(const ArmModel& model, ArmVector q, const Eigen::Vector3d& goal, const Eigen::Vector3d& velocity,
                    double duration, const LeastNormOptions& o)
{
    const int steps = std::max(1, int(std::ceil(duration / o.substep - 1e-9)));
    const double h = duration / steps;
    for (int s = 0; s < steps; ++s) {
        const ArmFrames f = model.frames(q);
        const PointJacobian j = model.jacobian(f).topRows<3>();
        // the target point at the end of this substep
        const Eigen::Vector3d x = f.tool().translation();
        const Eigen::Vector3d goalNow = goal - velocity * (duration - (s + 1) * h);
        const Eigen::Vector3d rate = velocity + o.gain * (goalNow - x);
        const Eigen::Matrix3d jjt = j * j.transpose() + o.damping * o.damping * Eigen::Matrix3d::Identity();
        const ArmVector qdot = j.transpose() * jjt.ldlt().solve(rate);
        q = model.clamped(q + h * qdot);
    }
    return q;
}

}  // namespace

ArmIkResult solveLeastNorm(const ArmModel& model, const std::vector<ArmTarget>& targets, const ArmVector& start,
                           const LeastNormOptions& options)
{
    ArmIkResult result;
    result.method = "LNA";
    ArmVector q = model.clamped(start);
    for (size_t k = 0; k < targets.size(); ++k) {
        const Eigen::Vector3d goal = targets[k].pose.translation();
        if (k == 0) {
            q = integrate(model, q, goal, Eigen::Vector3d::Zero(), options.settleTime, options);
        } else {
            double dt = targets[k].time - targets[k - 1].time;
            if (!(dt > 0.0)) dt = options.defaultStep;
            const Eigen::Vector3d velocity = (goal - targets[k - 1].pose.translation()) / dt;
            q = integrate(model, q, goal, velocity, dt, options);
        }
        ArmIkFrame frame;
        frame.q = q;
        measureFrame(model, targets[k], options.tolerance, frame);
        result.frames.push_back(frame);
    }
    return result;
}

}  // namespace sinergia::motion
