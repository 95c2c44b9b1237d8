#include "core/experiments/grasp_goals.h"

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/common/error.h"
#include "core/hands/grasp_taxonomy.h"
#include "core/hands/virtual_glove.h"
#include "core/model/kinematics.h"
#include "core/model/ur5_ik.h"
#include "core/scene/scene.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace sinergia::experiments {

hands::HandVector meanHandPosture(const hands::GraspMapping& mapping, const std::vector<int>& types, double from, double until)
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
    return count > 0 ? hands::HandVector(sum / double(count)) : sum;
}

std::vector<GraspGoal> graspGoals(const scene::Scene& scene, const std::string& robotName, const std::string& objectName,
                                  const hands::GraspMapping& mapping, const hands::GraspFamilies& families,
                                  const Eigen::VectorXd& reference)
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
        goals.push_back(goal);
    }
    return goals;
}

}  // namespace sinergia::experiments
