#include "core/experiments/grasp_goals.h"

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/common/named_values.h"
#include "core/hands/grasp_taxonomy.h"
#include "core/hands/virtual_glove.h"
#include "core/model/kinematics.h"
#include "core/model/ur5_ik.h"
#include "core/scene/scene.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>

namespace sinergia::experiments {

const char* graspHandName(GraspHand hand)
{
    return hand == GraspHand::Contact ? "contact" : "mean";
}

GraspHand graspHandFromName(const std::string& name, const std::string& field)
{
    return valueFromName(name, {GraspHand::Contact, GraspHand::Mean}, graspHandName, field);
}

namespace {

/// The digit (0 index ... 3 thumb) of a body "<robot>/link_N.0" or "<robot>/link_N.0_tip", else -1.
int digitOf(const std::string& body, const std::string& prefix)
{
    const std::string link = prefix + "link_";
    if (body.compare(0, link.size(), link) != 0) return -1;
    int n = 0;
    size_t i = link.size();
    for (; i < body.size() && std::isdigit(static_cast<unsigned char>(body[i])); ++i) n = 10 * n + (body[i] - '0');
    if (i == link.size() || n >= hands::kHandJoints) return -1;
    return n / 4;
}

/// GraspHand::Contact: the digits of a valid goal (the mean posture `mean`) closed further
/// along (mean - open), all at once, each stopping at the last free step before it touches
/// something; those that stop at the object keep it, the others go back to the mean.
void closeOntoObject(GraspGoal& goal, collision::CollisionContext& context, const hands::AllegroHand& hand,
                     const scene::SceneRobot& robot, const std::string& object, const hands::HandVector& open,
                     const hands::HandVector& mean)
{
    using Steps = std::array<int, hands::kDigits>;
    const std::string prefix = robot.name + "/";
    const hands::HandVector step = (mean - open) / double(kGraspClosingSteps);
    Eigen::VectorXd q = goal.q;
    const auto pose = [&](const Steps& k) {
        hands::HandVector h = mean;
        for (int j = 0; j < hands::kHandJoints; ++j) h[j] += double(k[size_t(j / 4)]) * step[j];
        Eigen::VectorXd robotQ = q.segment(robot.dofOffset, robot.model->dofCount());
        hand.toRobot(hand.clamp(h), robotQ);
        q.segment(robot.dofOffset, robot.model->dofCount()) = robotQ;
        return context.check(q);
    };
    Steps at{};
    std::array<bool, hands::kDigits> moving{true, true, true, true}, onObject{};
    for (int i = 1; i <= kGraspClosingSteps;) {
        Steps trial = at;
        bool any = false;
        for (int d = 0; d < hands::kDigits; ++d)
            if (moving[size_t(d)]) trial[size_t(d)] = i, any = true;
        if (!any) break;
        const auto report = pose(trial);
        if (!report.inCollision) {
            at = trial;
            ++i;
            continue;
        }
        // the digits in the contact stop where they were; the others try step i again
        bool stopped = false;
        for (const auto& [a, b] : report.pairs)
            for (const auto& [body, other] : {std::pair{a, b}, std::pair{b, a}})
                if (const int d = digitOf(body, prefix); d >= 0 && moving[size_t(d)]) {
                    moving[size_t(d)] = false;
                    onObject[size_t(d)] = other == object;
                    stopped = true;
                }
        if (!stopped) break;  // a contact no digit is in: cannot come from closing them
    }
    // a digit that reaches nothing on the object goes back to the mean, unless that touches
    // something (another digit closed past it): each kept configuration is free
    Steps kept = at;
    for (int d = 0; d < hands::kDigits; ++d) {
        if (onObject[size_t(d)] || kept[size_t(d)] == 0) continue;
        kept[size_t(d)] = 0;
        if (pose(kept).inCollision) kept[size_t(d)] = at[size_t(d)];
    }
    pose(kept);
    goal.q = q;
    for (int d = 0; d < hands::kDigits; ++d) {
        goal.closedPast[size_t(d)] = double(kept[size_t(d)]) / double(kGraspClosingSteps);
        goal.onObject[size_t(d)] = onObject[size_t(d)] && kept[size_t(d)] == at[size_t(d)];
    }
}

}  // namespace

hands::HandVector meanHandPosture(const hands::GraspMapping& mapping, const std::vector<int>& types, double from, double until,
                                  long long* samples)
{
    hands::HandVector sum = hands::HandVector::Zero();
    long long count = 0;
    for (Eigen::Index r = 0; r < mapping.joints.samples.rows(); ++r) {
        const double t = mapping.phaseTime[size_t(r)];
        if (t < from || t >= until) continue;
        if (std::find(types.begin(), types.end(), mapping.graspType[size_t(r)]) == types.end()) continue;
        for (int j = 0; j < hands::kHandJoints; ++j) sum[j] += mapping.joints.samples(r, mapping.handColumns[size_t(j)]);
        ++count;
    }
    if (samples) *samples = count;
    return count > 0 ? hands::HandVector(sum / double(count)) : sum;
}

std::vector<GraspGoal> graspGoals(const scene::Scene& scene, const std::string& robotName, const std::string& objectName,
                                  const hands::GraspMapping& mapping, const hands::GraspFamilies& families,
                                  const Eigen::VectorXd& reference, GraspHand handPose)
{
    const int r = scene.robotIndex(robotName);
    if (r < 0) throw InputError(scene.sourcePath(), 0, "robot", "the scene has no robot '" + robotName + "'");
    const scene::SceneBody* object = nullptr;
    for (const auto& o : scene.objects())
        if (o.name == objectName) object = &o;
    if (!object) throw InputError(scene.sourcePath(), 0, "object", "the scene has no object '" + objectName + "'");
    const auto& robot = scene.robots()[size_t(r)];
    const hands::AllegroHand hand(*robot.model);
    const model::Ur5Arm arm(*robot.model, robot.model->links()[0].name, "tool0");
    const int tool0 = robot.model->linkIndex("tool0"), tcp = robot.model->linkIndex("tcp");
    const Eigen::VectorXd q0 = reference.segment(robot.dofOffset, robot.model->dofCount());
    const Eigen::Isometry3d tcpInTool =
        model::linkPose(*robot.model, robot.base, q0, tool0).inverse() * model::linkPose(*robot.model, robot.base, q0, tcp);
    const double width = 2.0 * object->shape.shape.radius;
    const Eigen::Matrix3d grasp = hands::graspOrientation();  // as the virtual glove's demonstrations approach
    const collision::CollisionWorld world(scene.shared_from_this());
    collision::CollisionContext context(world);
    model::Ur5Joints referenceArm{};
    for (int j = 0; j < 6; ++j) referenceArm[size_t(j)] = q0[arm.dofIndices()[size_t(j)]];

    std::vector<GraspGoal> goals;
    for (size_t f = 0; f < families.names.size(); ++f) {
        GraspGoal goal;
        goal.family = int(f);
        const std::vector<int> members = families.members(int(f));
        goal.graspType = members.empty() ? 0 : members.front();
        goal.standoff = hands::graspStandoff(goal.graspType, width);
        const hands::HandVector h = hand.clamp(meanHandPosture(mapping, members, 0.95, 1.01));
        long long preShapeSamples = 0;
        const hands::HandVector open =
            hand.clamp(meanHandPosture(mapping, members, kGraspPreShape.first, kGraspPreShape.second, &preShapeSamples));
        goal.why = "no IK solution within the limits";
        bool collided = false;
        // the object is a body of revolution about its vertical axis: the approach turned about
        // that axis is the same grasp; the demonstrations' azimuth first, then further from it;
        // then the fingers tilted down about the palm normal (the wrist higher above the table)
        for (int tilt = 0; tilt < kGraspTilts && !goal.valid; ++tilt)
        for (int turn = 0; turn < kGraspAzimuthTurns && !goal.valid; ++turn)
        for (double back = 0.0; back <= 0.08 + 1e-9; back += 0.01) {
            const double azimuth = kGraspAzimuthStep * double((turn + 1) / 2) * (turn % 2 ? 1.0 : -1.0) + 0.0;
            const double down = kGraspAzimuthStep * double(tilt);
            const Eigen::Matrix3d turned = Eigen::AngleAxisd(azimuth, Eigen::Vector3d::UnitZ()).toRotationMatrix() * grasp *
                                           Eigen::AngleAxisd(-down, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
            target.linear() = turned;
            target.translation() = object->shape.origin.translation() + Eigen::Vector3d(0.0, 0.0, hands::kGraspHeight) -
                                   turned.col(2) * (goal.standoff + back);
            auto solutions = arm.solve(robot.base.inverse() * target * tcpInTool.inverse(), referenceArm);
            std::sort(solutions.begin(), solutions.end(), [&](const model::Ur5Joints& a, const model::Ur5Joints& b) {
                return model::largestJointStep(a, referenceArm) < model::largestJointStep(b, referenceArm);
            });
            for (const auto& s : solutions) {
                Eigen::VectorXd q = reference;
                Eigen::VectorXd robotQ = q0;
                for (int j = 0; j < 6; ++j) robotQ[arm.dofIndices()[size_t(j)]] = s[size_t(j)];
                hand.toRobot(h, robotQ);
                q.segment(robot.dofOffset, robot.model->dofCount()) = robotQ;
                if (!scene.withinLimits(q)) continue;
                const auto report = context.check(q);
                if (report.inCollision) {
                    // why the solution nearest `reference` at the grasp itself fails (the first tried)
                    if (!collided) goal.why = "in collision: " + report.pairs.front().first + " - " + report.pairs.front().second;
                    collided = true;
                    continue;
                }
                goal.q = q;
                goal.backedOff = back;
                goal.azimuth = azimuth;
                goal.tilt = down;
                goal.valid = true;
                break;
            }
            if (goal.valid) break;
        }
        if (goal.valid) goal.why.clear();
        // no pre-shape samples (an imported recording without them): no closing motion to follow
        if (goal.valid && handPose == GraspHand::Contact && preShapeSamples > 0)
            closeOntoObject(goal, context, hand, robot, objectName, open, h);
        goals.push_back(goal);
    }
    return goals;
}

}  // namespace sinergia::experiments
