#pragma once

#include "core/motion/arm_scene.h"

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace sinergia::model {
class RobotModel;
}
namespace sinergia::scene {
class Scene;
}

namespace sinergia::motion {

/// One arm of a display scene: its robot name and colour.
struct ArmDisplayArm {
    std::string name;
    Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};
};

/// How the arms of a display scene stand.
struct ArmDisplayOptions {
    double shoulderHeight = 0.9;  ///< the shoulders above the floor [m] (Pepper's are about 0.9 m up)
    double spacing = 0.45;        ///< between neighbouring shoulders, along the world's y [m]
};

/// An arm scene as something the workbench's 3-D view draws: a scene::Scene with one robot per
/// arm (the DH chain with capsule links and spheres at the joints), a torso beside each shoulder
/// and the wall as a box obstacle. The arms stand in a row along y before one wall, the first
/// at +y (on the left seen from behind the arms).
struct ArmDisplayScene {
    std::shared_ptr<const scene::Scene> scene;
    std::vector<Eigen::Isometry3d> placements;  ///< world <- arm frame (at the shoulder) of each arm

    /// The scene configuration [rad] (size 5 * arms) of one posture per arm, in arm order.
    std::vector<double> configuration(const std::vector<ArmVector>& postures) const;
    /// A point of arm `arm`'s frame [m] in the scene's world frame.
    Eigen::Vector3d toWorld(size_t arm, const Eigen::Vector3d& point) const;
};

/// The 5-DOF chain as a robot model: links "frame0" (the root, DH frame 0) to "frame5" and
/// "hand" (the tool), revolute joints named as the arm's, about the DH z axes with the offsets
/// in their origins, so that its joint values are the arm's. Primitive geometry (visual and
/// collision the same) in `rgba`.
std::shared_ptr<const model::RobotModel> armRobotModel(const ArmModel& arm, const Eigen::Vector4f& rgba);

/// The display scene of `arms.size()` copies of the scene's arm (at least one).
ArmDisplayScene makeArmDisplayScene(const ArmScene& scene, const std::vector<ArmDisplayArm>& arms,
                                    const ArmDisplayOptions& options = {});

}  // namespace sinergia::motion
