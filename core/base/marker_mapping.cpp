#include "core/base/marker_mapping.h"

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/synergy/joint_table.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

namespace sinergia::base {
namespace {

double median(std::vector<double> v)
{
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v[v.size() / 2];
}

/// A sample's markers turned about the table centre (the world's z axis) by `angle`.
MarkerSample turned(const MarkerSample& s, double angle)
{
    if (angle == 0.0) return s;
    const Eigen::AngleAxisd r(angle, Eigen::Vector3d::UnitZ());
    MarkerSample out = s;
    for (auto& a : out.arms) {
        a.shoulder = r * a.shoulder;
        a.elbow = r * a.elbow;
        a.wrist = r * a.wrist;
        a.palm = Eigen::Quaterniond(r) * a.palm;
    }
    return out;
}

/// One mapped sample, or why it could not be.
struct Mapped {
    bool reachable = false;
    int unreachableArm = -1;  ///< 0, 1, or -1 for both / the base
    BasePose pose;
    std::array<model::Ur5Joints, 2> arms{};
};

}  // namespace

bool baseFromShoulders(const MobileDualArm& robot, const Eigen::Vector3d& left, const Eigen::Vector3d& right, BasePose& pose)
{
    const Eigen::Vector2d lateral = (left - right).head<2>();
    if (lateral.norm() < 0.01) return false;
    pose.yaw = std::atan2(-lateral.x(), lateral.y());
    const Eigen::Vector2d middle = 0.5 * (left + right).head<2>();
    const Eigen::Vector2d offset = Eigen::Rotation2Dd(pose.yaw) * robot.shoulderMidpoint().head<2>();
    pose.x = middle.x() - offset.x();
    pose.y = middle.y() - offset.y();
    return true;
}

demos::MappingResult mapMarkers(const MobileDualArm& robot, const MarkerRecording& input, const Eigen::VectorXd& reference,
                                const MarkerMappingOptions& options)
{
    const scene::Scene& scene = robot.scene();
    if (reference.size() != scene.dofCount()) throw InputError("", 0, "reference", "has the wrong number of joints");
    if (!(options.maxJointSpeed > 0) || !(options.maxBaseSpeed > 0)) throw InputError("", 0, "max speed", "must be positive");
    if (!(options.rate > 0 && options.rate <= kMaxMarkerRate)) throw InputError("", 0, "rate", "must be in (0, 2000] Hz");
    const MarkerRecording recording = resampleMarkers(input, options.rate);
    std::unique_ptr<collision::CollisionContext> context;
    if (options.world) context = std::make_unique<collision::CollisionContext>(*options.world);

    demos::MappingResult result;
    result.samples = static_cast<long long>(recording.samples.size());
    synergy::JointTable& table = result.joints;
    table.jointNames = scene.jointNames();
    demos::RunTableBuilder runs(result, scene.dofCount());
    const std::array<model::Ur5Joints, 2> restArms = {robot.armJoints(reference, 0), robot.armJoints(reference, 1)};

    for (size_t begin = 0; begin < recording.samples.size();) {
        size_t end = begin;
        while (end < recording.samples.size() && recording.samples[end].operatorId == recording.samples[begin].operatorId &&
               recording.samples[end].execution == recording.samples[begin].execution)
            ++end;
        // the person's upper arm, per arm, over the execution
        std::array<double, 2> scale{};
        for (int side = 0; side < 2; ++side) {
            std::vector<double> lengths;
            for (size_t k = begin; k < end; ++k)
                lengths.push_back((recording.samples[k].arms[size_t(side)].elbow - recording.samples[k].arms[size_t(side)].shoulder).norm());
            const double upper = median(lengths);
            if (upper < 0.05)
                throw InputError("", 0, std::string(side == 0 ? "left" : "right") + "_elbow",
                                 "operator " + std::to_string(recording.samples[begin].operatorId) + ", execution " +
                                     std::to_string(recording.samples[begin].execution) +
                                     ": the elbow marker is within 5 cm of the shoulder (no arm length)");
            scale[size_t(side)] = robot.upperArmLength() / upper;
        }
        runs.beginExecution();
        bool gap = true;
        demos::RunSplit pending;
        std::optional<Mapped> last;
        for (size_t k = begin; k < end; ++k) {
            const MarkerSample s = turned(recording.samples[k], options.normaliseTargets ? -recording.samples[k].thetaT : 0.0);
            const double dt = k > begin ? recording.samples[k].time - recording.samples[k - 1].time : 1.0 / options.rate;
            const double step = dt > 0 ? dt : 1.0 / options.rate;
            // 1-3: base, then each arm chosen by its elbow
            Mapped m;
            m.reachable = baseFromShoulders(robot, s.arms[0].shoulder, s.arms[1].shoulder, m.pose);
            for (int side = 0; side < 2 && m.reachable; ++side) {
                const ArmMarkers& a = s.arms[size_t(side)];
                const Eigen::Vector3d shoulder = robot.shoulder(m.pose, side);
                Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
                wrist.linear() = a.palm.toRotationMatrix();
                wrist.translation() = shoulder + scale[size_t(side)] * (a.wrist - a.shoulder);
                const Eigen::Vector3d elbow = shoulder + scale[size_t(side)] * (a.elbow - a.shoulder);
                const model::Ur5Joints& near = last ? last->arms[size_t(side)] : restArms[size_t(side)];
                const auto solution = robot.solveWithElbow(m.pose, side, wrist, elbow, near);
                if (!solution) {
                    m.reachable = false;
                    m.unreachableArm = side;
                    break;
                }
                m.arms[size_t(side)] = *solution;
            }
            if (!m.reachable) {
                ++result.unreachable;
                ++result.dropped;
                result.unreachableIds.push_back(s.id);
                if (!gap) pending = {s.id, 0, 0, demos::SplitReason::Unreachable, m.unreachableArm, "", 0.0};
                gap = true;
                continue;
            }
            Eigen::VectorXd q = reference;
            robot.setBasePose(q, m.pose);
            robot.setArmJoints(q, 0, m.arms[0]);
            robot.setArmJoints(q, 1, m.arms[1]);
            if (context && context->inCollision(q)) ++result.inCollision;
            // 4: a jump ends the run
            demos::RunSplit split{s.id, s.operatorId, s.execution, demos::SplitReason::Jump, -1, "", 0.0};
            bool breaks = false;
            if (!gap && last) {
                const double bound = options.maxJointSpeed * step;
                double worst = 0.0;
                for (int side = 0; side < 2; ++side) {
                    const double armStep = model::largestJointStep(m.arms[size_t(side)], last->arms[size_t(side)]);
                    if (armStep > bound && armStep > worst) {
                        worst = armStep;
                        breaks = true;
                        int joint = 0;
                        for (int j = 1; j < 6; ++j)
                            if (std::abs(m.arms[size_t(side)][size_t(j)] - last->arms[size_t(side)][size_t(j)]) >
                                std::abs(m.arms[size_t(side)][size_t(joint)] - last->arms[size_t(side)][size_t(joint)]))
                                joint = j;
                        // would the branch have gone on without the limits?
                        Eigen::Isometry3d wrist = robot.wrist(m.pose, side, m.arms[size_t(side)]);
                        const auto free = robot.arm(side).solveUnlimited(robot.armBase(m.pose, side).inverse() * wrist, last->arms[size_t(side)]);
                        const model::Ur5Joints* nearest = model::nearestSolution(free, last->arms[size_t(side)]);
                        const bool limits = nearest && model::largestJointStep(*nearest, last->arms[size_t(side)]) <= bound;
                        split.reason = limits ? demos::SplitReason::Limits : demos::SplitReason::Jump;
                        split.hand = side;
                        split.joint = scene.jointNames()[size_t(robot.armDofs()[size_t(6 * side + joint)])];
                        split.step = armStep;
                    }
                }
                const double yawRaw = std::abs(m.pose.yaw - last->pose.yaw);
                const double baseStep = std::hypot(m.pose.x - last->pose.x, m.pose.y - last->pose.y);
                if (!breaks && (yawRaw > bound || baseStep > options.maxBaseSpeed * step)) {
                    breaks = true;
                    const bool yaw = yawRaw > bound;
                    split.joint = scene.jointNames()[size_t(robot.baseDofs()[yaw ? 2 : 0])];
                    split.step = yaw ? yawRaw : baseStep;
                }
            }
            if (gap || breaks) {
                runs.newRun(gap ? pending : split, s.operatorId, s.execution);
                gap = false;
            }
            last = m;
            runs.add(q, s.time, s.operatorId, s.execution);
        }
        begin = end;
    }
    runs.finish();

    // 5: seed 000's adjustment on the angles (the arms and the yaw; not the base's metres)
    if (options.circularAdjust && result.mapped > 0) {
        std::vector<int> angles(robot.armDofs().begin(), robot.armDofs().end());
        angles.push_back(robot.baseDofs()[2]);
        synergy::JointTable part;
        part.times = table.times;
        part.runs = table.runs;
        part.samples.resize(table.samples.rows(), Eigen::Index(angles.size()));
        Eigen::VectorXd lower(angles.size()), upper(angles.size());
        for (size_t c = 0; c < angles.size(); ++c) {
            part.jointNames.push_back(table.jointNames[size_t(angles[c])]);
            part.samples.col(Eigen::Index(c)) = table.samples.col(angles[c]);
            lower[Eigen::Index(c)] = scene.lowerLimits()[angles[c]];
            upper[Eigen::Index(c)] = scene.upperLimits()[angles[c]];
        }
        result.adjusted = demos::adjustRunsAroundCircularMean(part, lower, upper);
        for (size_t c = 0; c < angles.size(); ++c) table.samples.col(angles[c]) = part.samples.col(Eigen::Index(c));
    }
    result.largestStep = synergy::largestStepWithinRuns(table);
    return result;
}

}  // namespace sinergia::base
