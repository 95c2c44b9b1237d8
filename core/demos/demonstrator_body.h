#pragma once

#include "core/collision/collision_context.h"
#include "core/collision/collision_world.h"
#include "core/scene/hand_chains.h"
#include "core/scene/scene.h"

#include <Eigen/Geometry>
#include <limits>
#include <memory>

namespace sinergia::demos {

/// The virtual demonstrator's body: the scene's two UR5 arms, each following one IK branch
/// continuously from the posture at rest (as mapRecording follows a recording), checked
/// against the task's scene. A person moving at a table does not put an arm through it, the
/// torso or the other arm: the demonstrator asks the body whether a motion it is about to
/// record is one the arms can make, and draws another when it is not.
class DemonstratorBody {
public:
    /// @param rest the posture both arms start from (the scene's "home", else the task's start).
    DemonstratorBody(const scene::Scene& scene, const scene::TaskDefinition& task, const Eigen::VectorXd& rest);

    /// Both arms back at rest.
    void reset();
    /// Moves `hand`'s tool0 to `pose` (world frame) on the IK solution nearest the arm's
    /// current joints; false (the arm unchanged) when no solution within limits reaches it, or
    /// when that solution is more than `maxStep` [rad] away in some joint (the branch left the
    /// limits: the arm would flip, which a person's arm does not).
    bool follow(int hand, const Eigen::Isometry3d& pose, double maxStep = std::numeric_limits<double>::infinity());
    /// True when the current posture collides. With hand >= 0, only contacts of that arm with
    /// the scene count (the other arm is ignored: it may be elsewhere at that moment).
    bool collides(int hand = -1);

    const Eigen::VectorXd& configuration() const { return m_q; }
    void setConfiguration(const Eigen::VectorXd& q) { m_q = q; }
    /// `hand`'s arm joints set to their values in `q` (a scene configuration).
    void copyArm(int hand, const Eigen::VectorXd& q);

private:
    const scene::Scene& m_scene;
    scene::HandChains m_chains;
    collision::CollisionWorld m_world;
    std::unique_ptr<collision::CollisionContext> m_context;
    Eigen::VectorXd m_rest, m_q;
};

}  // namespace sinergia::demos
