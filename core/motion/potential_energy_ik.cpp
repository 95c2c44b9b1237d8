#include "core/motion/potential_energy_ik.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace sinergia::motion {
namespace {

// centres of mass at mid-link and the link each moves with
struct Centre {
    Eigen::Vector3d point;
    int link;
};

std::array<Centre, 3> centres(const ArmFrames& f)
{
    return {{{0.5 * (f.shoulder() + f.elbow()), 3},
             {0.5 * (f.elbow() + f.wrist()), 4},
             {0.5 * (f.wrist() + f.tool().translation()), 5}}};
}

double energyAt(const ArmModel& model, const ArmFrames& f, const ArmVector& q, const PotentialEnergyOptions& o)
{
    double e = 0.5 * o.stiffness * (q - o.rest).squaredNorm();
    const auto c = centres(f);
    for (size_t i = 0; i < 3; ++i) e += model.linkMasses()[i] * o.gravity * c[i].point.z();
    return e;
}

ArmVector energyGradient(const ArmModel& model, const ArmFrames& f, const ArmVector& q, const PotentialEnergyOptions& o)
{
    ArmVector g = o.stiffness * (q - o.rest);
    const auto c = centres(f);
    for (size_t i = 0; i < 3; ++i)
        g += model.linkMasses()[i] * o.gravity * model.pointJacobian(f, c[i].point, c[i].link).row(2).transpose();
    return g;
}

struct Objective {
    double value = 0.0;
    ArmVector gradient = ArmVector::Zero();
    Eigen::Matrix<double, kArmDof, kArmDof> gaussNewton = Eigen::Matrix<double, kArmDof, kArmDof>::Zero();
};

Objective evaluate(const ArmModel& model, const ArmTarget& target, const ArmVector& q, const PotentialEnergyOptions& o,
                   bool derivatives)
{
    Objective r;
    const ArmFrames f = model.frames(q);
    const Eigen::Vector3d ep = target.pose.translation() - f.tool().translation();
    r.value = energyAt(model, f, q, o) + 0.5 * o.positionPenalty * ep.squaredNorm();
    const double ko = o.orientationStiffness * o.orientationWeight * o.orientationWeight;
    Eigen::Vector3d er = Eigen::Vector3d::Zero();
    if (target.hasOrientation) {
        er = rotationError(f.tool().linear(), target.pose.linear());
        r.value += 0.5 * ko * er.squaredNorm();
    }
    if (!derivatives) return r;
    const ArmJacobian j = model.jacobian(f);
    r.gradient = energyGradient(model, f, q, o) - o.positionPenalty * j.topRows<3>().transpose() * ep;
    r.gaussNewton = o.positionPenalty * j.topRows<3>().transpose() * j.topRows<3>();
    if (target.hasOrientation) {
        r.gradient -= ko * j.bottomRows<3>().transpose() * er;
        r.gaussNewton += ko * j.bottomRows<3>().transpose() * j.bottomRows<3>();
    }
    // the energy's own Hessian by central differences of its analytic gradient
    constexpr double h = 1e-6;
    for (int i = 0; i < kArmDof; ++i) {
        ArmVector a = q, b = q;
        a[i] += h;
        b[i] -= h;
        r.gaussNewton.col(i) +=
            (energyGradient(model, model.frames(a), a, o) - energyGradient(model, model.frames(b), b, o)) / (2 * h);
    }
    return r;
}

}  // namespace

double potentialEnergy(const ArmModel& model, const ArmVector& q, const PotentialEnergyOptions& o)
{
    return energyAt(model, model.frames(q), q, o);
}

ArmIkFrame solvePotentialEnergyFrame(const ArmModel& model, const ArmTarget& target, const ArmVector& start,
                                     const std::array<bool, kArmDof>& free, const PotentialEnergyOptions& o)
{
    ArmVector q = model.clamped(start);
    const ArmVector lo = model.lower(), hi = model.upper();
    for (int it = 0; it < o.maxIterations; ++it) {
        const Objective obj = evaluate(model, target, q, o, true);
        // free variables: marked, and not pressed against a limit by the gradient
        std::array<bool, kArmDof> open{};
        for (int i = 0; i < kArmDof; ++i)
            open[size_t(i)] = free[size_t(i)] && !((q[i] <= lo[i] + 1e-12 && obj.gradient[i] > 0) ||
                                                   (q[i] >= hi[i] - 1e-12 && obj.gradient[i] < 0));
        Eigen::Matrix<double, kArmDof, kArmDof> h = obj.gaussNewton;
        ArmVector g = obj.gradient;
        for (int i = 0; i < kArmDof; ++i) {
            if (open[size_t(i)]) continue;
            h.row(i).setZero();
            h.col(i).setZero();
            h(i, i) = 1.0;
            g[i] = 0.0;
        }
        if (g.norm() < 1e-10) break;
        // Levenberg damping until the model is convex
        ArmVector step;
        double mu = 1e-9 * std::max(1.0, h.diagonal().maxCoeff());
        for (;;) {
            Eigen::LDLT<Eigen::Matrix<double, kArmDof, kArmDof>> ldlt(h + mu * Eigen::Matrix<double, kArmDof, kArmDof>::Identity());
            if (ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0).all()) {
                step = -ldlt.solve(g);
                break;
            }
            mu = std::max(mu * 10, 1e-6);
        }
        // backtracking on the objective, within the limits
        double t = 1.0;
        ArmVector next = q;
        bool improved = false;
        for (int ls = 0; ls < 30; ++ls, t *= 0.5) {
            next = model.clamped(q + t * step);
            if (evaluate(model, target, next, o, false).value <= obj.value + 1e-4 * t * g.dot(step)) {
                improved = true;
                break;
            }
        }
        if (!improved) break;
        const double moved = (next - q).norm();
        q = next;
        if (moved < 1e-9) break;
    }
    ArmIkFrame frame;
    frame.q = q;
    measureFrame(model, target, o.tolerance, frame);
    return frame;
}

ArmIkResult solvePotentialEnergy(const ArmModel& model, const std::vector<ArmTarget>& targets, const ArmVector& start,
                                 const PotentialEnergyOptions& o)
{
    ArmIkResult result;
    result.method = "TPE";
    ArmVector q = start;
    const std::array<bool, kArmDof> all = {true, true, true, true, true};
    for (const auto& target : targets) {
        result.frames.push_back(solvePotentialEnergyFrame(model, target, q, all, o));
        q = result.frames.back().q;
    }
    return result;
}

}  // namespace sinergia::motion
