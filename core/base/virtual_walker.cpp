#include "core/base/virtual_walker.h"

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <random>

namespace sinergia::base {
namespace {

/// The bundled paddle hand (scripts/generate_ur5_hand_urdf.py): half the palm's thickness [m],
/// and how far along the fingers from tool0 the cylinder's axis is held (the tcp) [m].
constexpr double kPalmHalfThickness = 0.0175;
constexpr double kGraspDepth = 0.12;

double minimumJerk(double u)
{
    const double t = std::clamp(u, 0.0, 1.0);
    return t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
}

Eigen::Vector2d direction(double angle) { return {std::cos(angle), std::sin(angle)}; }

/// A cubic Hermite path on the floor from p0 heading h0 to p1 heading h1, tabulated by arc length.
class FloorPath {
public:
    FloorPath(const Eigen::Vector2d& p0, double h0, const Eigen::Vector2d& p1, double h1)
        : m_p0(p0), m_p1(p1)
    {
        const double d = (p1 - p0).norm();
        m_m0 = d * direction(h0);
        m_m1 = d * direction(h1);
        m_length.push_back(0.0);
        Eigen::Vector2d last = p0;
        for (int i = 1; i <= kSteps; ++i) {
            const Eigen::Vector2d p = at(double(i) / kSteps);
            m_length.push_back(m_length.back() + (p - last).norm());
            last = p;
        }
    }
    double length() const { return m_length.back(); }
    /// Position and heading at arc length s.
    void sample(double s, Eigen::Vector2d& p, double& heading) const
    {
        const auto it = std::lower_bound(m_length.begin(), m_length.end(), std::clamp(s, 0.0, length()));
        const int i = std::clamp(int(it - m_length.begin()), 1, kSteps);
        const double span = m_length[size_t(i)] - m_length[size_t(i - 1)];
        const double u = (double(i - 1) + (span > 0 ? (s - m_length[size_t(i - 1)]) / span : 0.0)) / kSteps;
        p = at(std::clamp(u, 0.0, 1.0));
        const Eigen::Vector2d v = tangent(std::clamp(u, 0.0, 1.0));
        heading = std::atan2(v.y(), v.x());
    }

private:
    static constexpr int kSteps = 400;
    Eigen::Vector2d at(double u) const
    {
        const double u2 = u * u, u3 = u2 * u;
        return (2 * u3 - 3 * u2 + 1) * m_p0 + (u3 - 2 * u2 + u) * m_m0 + (-2 * u3 + 3 * u2) * m_p1 + (u3 - u2) * m_m1;
    }
    Eigen::Vector2d tangent(double u) const
    {
        const double u2 = u * u;
        return (6 * u2 - 6 * u) * m_p0 + (3 * u2 - 4 * u + 1) * m_m0 + (-6 * u2 + 6 * u) * m_p1 + (3 * u2 - 2 * u) * m_m1;
    }
    Eigen::Vector2d m_p0, m_p1, m_m0, m_m1;
    std::vector<double> m_length;
};

/// The robot's frame axes at a base pose: forward, left, up (world).
struct Axes {
    Eigen::Vector3d forward, left, up;
};
Axes axesOf(const BasePose& pose)
{
    const Eigen::Vector3d f(std::cos(pose.yaw), std::sin(pose.yaw), 0.0);
    return {f, Eigen::Vector3d(-f.y(), f.x(), 0.0), Eigen::Vector3d::UnitZ()};
}

/// The grasp: the palm facing the cylinder from outside, `gap` from its surface, the fingers
/// forward (the cylinder before the fingers, above the thumb), the hand's x axis vertical.
Eigen::Isometry3d graspPose(const Axes& a, int side, const Eigen::Vector3d& cylinder, double radius, double gap)
{
    const Eigen::Vector3d z = a.forward;
    const Eigen::Vector3d y = side == 0 ? Eigen::Vector3d(-a.left) : a.left;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear().col(0) = y.cross(z);
    t.linear().col(1) = y;
    t.linear().col(2) = z;
    // the palm's lower edge 3.5 cm above the pedestal (the cylinder held 2 cm below the palm's middle)
    t.translation() = cylinder - (kPalmHalfThickness + radius + gap) * y - kGraspDepth * z + 0.02 * a.up;
    return t;
}

/// The pre-grasp: the grasp moved out sideways (away from the cylinder) and back.
Eigen::Isometry3d preGraspPose(const Eigen::Isometry3d& grasp, double side, double back)
{
    Eigen::Isometry3d t = grasp;
    t.translation() -= side * grasp.linear().col(1) + back * grasp.linear().col(2) - Eigen::Vector3d(0, 0, 0.5 * side);
    return t;
}

/// The pre-grasp's IK solution: of those whose wrist turns the same way as at rest (q5 of the
/// same sign: the prepare motion then never turns the wrist through its singularity q5 = 0,
/// where the markers' noise would flip the mapped wrist), the one whose elbow is nearest
/// `elbow`, of its flips the nearest the rest. Empty when there is none.
std::optional<model::Ur5Joints> preGraspSolution(const MobileDualArm& robot, const BasePose& stand, int side, const Eigen::Isometry3d& wrist,
                                                 const Eigen::Vector3d& elbow, const model::Ur5Joints& rest)
{
    const Eigen::Isometry3d base = robot.armBase(stand, side);
    std::vector<model::Ur5Joints> solutions = robot.arm(side).solve(base.inverse() * wrist, rest);
    solutions.erase(std::remove_if(solutions.begin(), solutions.end(), [&](const model::Ur5Joints& j) { return (j[4] >= 0) != (rest[4] >= 0); }),
                    solutions.end());
    if (solutions.empty()) return robot.solveWithElbow(stand, side, wrist, elbow, rest);
    const model::Ur5Joints* best = nullptr;
    double bestDistance = 1e300;
    for (const auto& j : solutions) {
        const double d = (robot.elbow(stand, side, j) - elbow).norm() + 1e-3 * model::largestJointStep(j, rest);
        if (d < bestDistance) {
            bestDistance = d;
            best = &j;
        }
    }
    return *best;
}

void checkOptions(const WalkerOptions& o)
{
    auto fail = [](const std::string& f, const std::string& why) { throw InputError("", 0, f, why); };
    if (!(o.rate > 0 && o.rate <= kMaxMarkerRate)) fail("rate", "must be in (0, 2000] Hz");
    if (!(o.speedMin > 0 && o.speedMax >= o.speedMin && o.speedMax <= 5)) fail("speed", "needs 0 < min <= max <= 5 m/s");
    if (!(o.prepareMin >= 0 && o.prepareMax >= o.prepareMin && o.prepareMax <= 10)) fail("prepare", "needs 0 <= min <= max <= 10 m");
    if (!(o.timingNoise >= 0 && o.timingNoise < 0.5)) fail("timing-noise", "must be in [0, 0.5)");
    if (!(o.postureNoise >= 0 && o.postureNoise <= 0.2)) fail("posture-noise", "must be in [0, 0.2] rad");
    if (!(o.markerNoise >= 0 && o.markerNoise <= 0.05)) fail("marker-noise", "must be in [0, 0.05] m");
    if (!(o.reachDuration > 0.1 && o.reachDuration <= 10 && o.holdDuration >= 0 && o.holdDuration <= 10))
        fail("reach", "reach in (0.1, 10] s, hold in [0, 10] s");
    if (!(o.humanUpperArm > 0.1 && o.humanUpperArm < 0.6)) fail("upper-arm", "must be in (0.1, 0.6) m");
    if (o.firstIndex < 0) fail("first", "must not be negative");
}

}  // namespace

std::vector<WalkParameters> walkParameterGrid()
{
    std::vector<WalkParameters> grid;
    const double third = M_PI / 6, quarter = M_PI / 4;
    for (double thetaT : {-quarter, 0.0, quarter})
        for (double rho : {2.0, 3.0})
            for (double phi : {-third, 0.0, third})
                for (double psi : {-third, 0.0, third})
                    for (double hl : {1.0, 1.5})
                        for (double hr : {1.0, 1.5}) grid.push_back({thetaT, rho, phi, psi, hl, hr});
    return grid;
}

std::array<model::Ur5Joints, 2> restPosture(const MobileDualArm& robot)
{
    const BasePose origin;
    const Axes a = axesOf(origin);
    std::array<model::Ur5Joints, 2> rest{};
    for (int side = 0; side < 2; ++side) {
        const double out = side == 0 ? 1.0 : -1.0;
        const Eigen::Vector3d s = robot.shoulder(origin, side);
        // the hand hangs beside the thigh, fingers down, palm towards the body
        Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
        const Eigen::Vector3d z = -a.up, y = -out * a.left;
        wrist.linear().col(0) = y.cross(z);
        wrist.linear().col(1) = y;
        wrist.linear().col(2) = z;
        wrist.translation() = s + 0.12 * a.forward + out * 0.10 * a.left - 0.55 * a.up;
        const Eigen::Vector3d elbow = s - 0.05 * a.forward + out * 0.14 * a.left - 0.38 * a.up;
        const auto solution = robot.solveWithElbow(origin, side, wrist, elbow, model::Ur5Joints{});
        if (!solution) throw InputError("", 0, "rest posture", "the arms cannot reach their rest posture");
        rest[size_t(side)] = *solution;
        // of the elbow's two wrists, the one that turns as at the pre-grasp (q5 of its sign, the
        // elbow choosing the pre-grasp as it does every posture): the prepare motion between them
        // then never turns the wrist through its singularity q5 = 0
        const TargetLayout layout;
        const BasePose stand = layout.standPose(0.0);
        const Axes at = axesOf(stand);
        const WalkerOptions defaults;
        const Eigen::Isometry3d pre = preGraspPose(graspPose(at, side, layout.cylinderCentre(0.0, side, 1.25), layout.cylinderRadius, defaults.graspGap),
                                                   defaults.preGraspSide, defaults.preGraspBack);
        const Eigen::Vector3d preElbow = robot.shoulder(stand, side) - 0.05 * at.forward + out * 0.15 * at.left - 0.30 * at.up;
        const auto preSolution = robot.solveWithElbow(stand, side, pre, preElbow, rest[size_t(side)]);
        if (preSolution && ((*preSolution)[4] >= 0) != (rest[size_t(side)][4] >= 0)) {
            const Eigen::Isometry3d base = robot.armBase(origin, side);
            double nearest = 1e300;
            for (const auto& j : robot.arm(side).solve(base.inverse() * wrist, rest[size_t(side)])) {
                const double d = (robot.elbow(origin, side, j) - elbow).norm();
                if (((j[4] >= 0) == ((*preSolution)[4] >= 0)) && d < nearest) {
                    nearest = d;
                    rest[size_t(side)] = j;
                }
            }
        }
    }
    return rest;
}

WalkRecording recordWalks(const MobileDualArm& robot, const TargetLayout& layout, const std::vector<WalkParameters>& parameters,
                          const WalkerOptions& options)
{
    checkOptions(options);
    const std::array<model::Ur5Joints, 2> rest = restPosture(robot);
    const scene::Scene& scene = robot.scene();
    Eigen::VectorXd base = Eigen::VectorXd::Zero(scene.dofCount());
    for (int i = 0; i < scene.dofCount(); ++i)
        base[i] = std::clamp(0.0, scene.lowerLimits()[i], scene.upperLimits()[i]);
    const double dt = 1.0 / options.rate;
    WalkRecording out;
    out.markers.rate = options.rate;
    long long id = 0;
    for (size_t k = 0; k < parameters.size(); ++k) {
        const WalkParameters& w = parameters[k];
        // the demonstration's scene: a walk that brushes the table, a pedestal or a cylinder is drawn again
        std::unique_ptr<collision::CollisionWorld> world;
        std::unique_ptr<collision::CollisionContext> context;
        if (options.redrawColliding) {
            world = std::make_unique<collision::CollisionWorld>(layout.placeTargets(scene, w.thetaT, w.heightLeft, w.heightRight));
            context = std::make_unique<collision::CollisionContext>(*world);
        }
        for (int attempt = 0;; ++attempt) {
        const auto index = static_cast<std::uint32_t>(options.firstIndex) + static_cast<std::uint32_t>(k);
        std::mt19937 rng(options.seed * 1000003u + index * 7919u + 17u + 104729u * static_cast<std::uint32_t>(attempt));
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        std::normal_distribution<double> normal(0.0, 1.0);
        auto between = [&](double a, double b) { return a + (b - a) * 0.5 * (unit(rng) + 1.0); };
        const double timing = 1.0 + options.timingNoise * unit(rng);
        const double speed = between(options.speedMin, options.speedMax);
        const double prepare = between(options.prepareMin, options.prepareMax);
        const double upperArm = options.humanUpperArm * (1.0 + 0.05 * unit(rng));
        std::array<double, 12> offset{};
        for (double& o : offset) o = options.postureNoise * normal(rng);
        BasePose stand = layout.standPose(w.thetaT);
        stand.x += options.standJitter * unit(rng);
        stand.y += options.standJitter * unit(rng);
        stand.yaw += 0.5 * options.standJitter * unit(rng);

        // the walk: from the start to the stand point, minimum jerk along a smooth path
        double sx = 0, sy = 0;
        layout.frame(w.thetaT).point(w.rho, w.phi, sx, sy);
        const FloorPath path({sx, sy}, wrapAngle(w.thetaT + w.phi + w.psi), {stand.x, stand.y}, stand.yaw);
        const double walkTime = std::max(1.0, timing * 1.875 * path.length() / speed);
        const double reachTime = timing * options.reachDuration;
        const double total = walkTime + reachTime + timing * options.holdDuration;
        double prepareTime = 0.0;
        for (double t = 0; t < walkTime; t += dt)
            if (path.length() * (1.0 - minimumJerk(t / walkTime)) < prepare) {
                prepareTime = t;
                break;
            }

        // the pre-grasp and grasp wrist poses at the stand, their IK by a human elbow
        const Axes a = axesOf(stand);
        std::array<Eigen::Isometry3d, 2> grasp, preGrasp;
        std::array<model::Ur5Joints, 2> pre{};
        const double heights[2] = {w.heightLeft, w.heightRight};
        for (int side = 0; side < 2; ++side) {
            const double outward = side == 0 ? 1.0 : -1.0;
            grasp[size_t(side)] = graspPose(a, side, layout.cylinderCentre(w.thetaT, side, heights[side]), layout.cylinderRadius,
                                            options.graspGap);
            preGrasp[size_t(side)] = preGraspPose(grasp[size_t(side)], options.preGraspSide, options.preGraspBack);
            const Eigen::Vector3d elbow = robot.shoulder(stand, side) - 0.05 * a.forward + outward * 0.15 * a.left - 0.30 * a.up;
            const auto solution = preGraspSolution(robot, stand, side, preGrasp[size_t(side)], elbow, rest[size_t(side)]);
            if (!solution) throw InputError("", 0, "layout", "the walker cannot reach a pre-grasp pose (the targets are out of reach)");
            pre[size_t(side)] = *solution;
        }

        WalkDemonstration demo;
        demo.parameters = w;
        demo.execution = static_cast<int>(k) + 1;
        demo.prepareTime = prepareTime;
        demo.reachTime = walkTime;
        std::array<model::Ur5Joints, 2> previous = pre;
        std::vector<MarkerSample> markers;
        const int count = static_cast<int>(std::floor(total / dt)) + 1;
        for (int i = 0; i < count; ++i) {
            const double t = i * dt;
            Eigen::VectorXd q = base;
            // base
            BasePose pose = stand;
            double pace = 0.0;
            if (t < walkTime) {
                const double u = t / walkTime;
                Eigen::Vector2d p;
                path.sample(path.length() * minimumJerk(u), p, pose.yaw);
                pose.x = p.x();
                pose.y = p.y();
                pace = 30.0 * u * u * (1 - u) * (1 - u);  // minimum jerk speed / its peak (1.875 * mean)
                pace /= 1.875;
            }
            robot.setBasePose(q, pose);
            // arms
            for (int side = 0; side < 2; ++side) {
                model::Ur5Joints joints{};
                double offsetShare = 1.0;
                if (t < walkTime) {
                    const double blend = t < prepareTime ? 0.0 : minimumJerk((t - prepareTime) / std::max(dt, walkTime - prepareTime));
                    offsetShare = 1.0 - 0.5 * blend;
                    for (int j = 0; j < 6; ++j)
                        joints[size_t(j)] = rest[size_t(side)][size_t(j)] + blend * (pre[size_t(side)][size_t(j)] - rest[size_t(side)][size_t(j)]);
                    const double swing = options.swingAmplitude * pace * (1.0 - blend) * std::sin(2 * M_PI * options.stepFrequency * t);
                    joints[1] += side == 0 ? swing : -swing;
                } else {
                    const double u = minimumJerk((t - walkTime) / reachTime);
                    offsetShare = 0.5 * (1.0 - u);
                    Eigen::Isometry3d target = grasp[size_t(side)];
                    target.translation() = preGrasp[size_t(side)].translation() +
                                           u * (grasp[size_t(side)].translation() - preGrasp[size_t(side)].translation());
                    const auto solutions = robot.arm(side).solve(robot.armBase(stand, side).inverse() * target, previous[size_t(side)]);
                    const model::Ur5Joints* nearest = model::nearestSolution(solutions, previous[size_t(side)]);
                    joints = nearest ? *nearest : previous[size_t(side)];
                    previous[size_t(side)] = joints;
                }
                for (int j = 0; j < 6; ++j) {
                    const int dof = robot.armDofs()[size_t(6 * side + j)];
                    joints[size_t(j)] = std::clamp(joints[size_t(j)] + offsetShare * offset[size_t(6 * side + j)], scene.lowerLimits()[dof],
                                                   scene.upperLimits()[dof]);
                }
                robot.setArmJoints(q, side, joints);
            }
            if (!demo.configurations.empty())
                demo.largestArmStep = std::max(demo.largestArmStep, (q - demo.configurations.back()).cwiseAbs().maxCoeff());
            demo.times.push_back(t);
            demo.configurations.push_back(q);

            // the markers of the person: the robot's points scaled to a human arm, with noise
            MarkerSample s;
            s.id = id + i;
            s.time = t;
            s.operatorId = 1;
            s.execution = demo.execution;
            s.thetaT = w.thetaT;
            const double scale = upperArm / robot.upperArmLength();
            const Eigen::Vector3d middle = robot.baseFrame(pose) * robot.shoulderMidpoint();
            const double widthScale = options.humanShoulderWidth / (robot.shoulder(pose, 0) - robot.shoulder(pose, 1)).norm();
            for (int side = 0; side < 2; ++side) {
                const model::Ur5Joints joints = robot.armJoints(q, side);
                const Eigen::Vector3d shoulder = robot.shoulder(pose, side);
                const Eigen::Isometry3d wrist = robot.wrist(pose, side, joints);
                ArmMarkers& m = s.arms[size_t(side)];
                m.shoulder = middle + widthScale * (shoulder - middle) + Eigen::Vector3d(0, 0, 0.1);
                m.elbow = m.shoulder + scale * (robot.elbow(pose, side, joints) - shoulder);
                m.wrist = m.shoulder + scale * (wrist.translation() - shoulder);
                m.palm = Eigen::Quaterniond(wrist.linear());
                for (Eigen::Vector3d* p : {&m.shoulder, &m.elbow, &m.wrist})
                    for (int c = 0; c < 3; ++c) (*p)[c] += options.markerNoise * normal(rng);
            }
            markers.push_back(s);
        }
        demo.attempts = attempt + 1;
        if (context && attempt + 1 < options.maxAttempts) {
            bool collides = false;
            for (size_t i = 0; i < demo.configurations.size() && !collides; ++i) collides = context->inCollision(demo.configurations[i]);
            if (collides) continue;
        }
        id += static_cast<long long>(markers.size());
        out.markers.samples.insert(out.markers.samples.end(), markers.begin(), markers.end());
        out.demonstrations.push_back(std::move(demo));
        break;
        }
    }
    return out;
}

}  // namespace sinergia::base
