#pragma once

#include "core/geometry/shape.h"
#include "core/model/model_edit.h"
#include "core/model/robot_model.h"
#include "core/scene/task_definition.h"

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sinergia::scene {

/// A robot placed in the scene. Its joints occupy [dofOffset, dofOffset + dofCount) of the
/// scene configuration.
struct SceneRobot {
    std::string name;
    std::shared_ptr<const model::RobotModel> model;
    std::string urdfPath;
    model::RobotEdits edits;  ///< what the scene changes in the URDF's model (already in `model`)
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< world <- root link
    int dofOffset = 0;
};

/// A fixed obstacle or a graspable object; `shape.origin` is world <- shape.
struct SceneBody {
    std::string name;
    geometry::PlacedShape shape;
    bool graspable = false;
};

/// Everything a scene file describes, constant once loaded. Joint names are qualified by
/// the robot name ("left/shoulder_pan_joint"); so are link names ("left/wrist_3_link").
class Scene : public std::enable_shared_from_this<Scene> {
public:
    struct Description {
        std::string name;
        std::string sourcePath;
        std::vector<SceneRobot> robots;
        std::vector<SceneBody> obstacles;
        std::vector<SceneBody> objects;
        std::vector<std::pair<std::string, std::string>> allowedCollisions;
        std::vector<std::pair<std::string, Eigen::VectorXd>> configurations;  ///< in file order
        std::vector<TaskDefinition> tasks;
        double motionResolution = 0.02;
        std::string velocityPartitionPath;  ///< the Free-movement velocity partition, or ""
        std::vector<std::string> warnings;  ///< what the reader did not understand ("file:line: ...")
    };

    /// @throws InputError when names clash or a configuration has the wrong size.
    explicit Scene(Description description);

    /// Everything the scene was built from (what writeSceneYaml() writes).
    const Description& description() const { return m_d; }
    const std::string& name() const { return m_d.name; }
    const std::string& sourcePath() const { return m_d.sourcePath; }
    const std::vector<SceneRobot>& robots() const { return m_d.robots; }
    const std::vector<SceneBody>& obstacles() const { return m_d.obstacles; }
    const std::vector<SceneBody>& objects() const { return m_d.objects; }
    /// Pairs of link or body names that are never checked against each other.
    const std::vector<std::pair<std::string, std::string>>& allowedCollisions() const
    {
        return m_d.allowedCollisions;
    }
    const std::vector<std::pair<std::string, Eigen::VectorXd>>& namedConfigurations() const
    {
        return m_d.configurations;
    }

    const std::vector<TaskDefinition>& tasks() const { return m_d.tasks; }
    /// The scene's reference velocity partition (Free movement) for the human-likeness index,
    /// or "" when the scene names none.
    const std::string& velocityPartitionPath() const { return m_d.velocityPartitionPath; }
    /// What the scene's reader did not understand and left out (Kautham problems).
    const std::vector<std::string>& warnings() const { return m_d.warnings; }
    /// The task with this name, or nullptr.
    const TaskDefinition* task(const std::string& name) const;

    /// The scene as a task sees it: without the objects the task moves (they travel with the
    /// hands), and without allowed pairs that name them. The same scene when it moves none.
    std::shared_ptr<const Scene> forTask(const TaskDefinition& task) const;

    /// Largest change of any joint between two states checked along a motion [rad or m].
    double motionResolution() const { return m_d.motionResolution; }
    /// The same scene with motions checked at `resolution` [rad or m] (this one when it is already).
    /// @throws InputError for a resolution that is not positive.
    std::shared_ptr<const Scene> withMotionResolution(double resolution) const;

    int dofCount() const { return m_dofCount; }
    const std::vector<std::string>& jointNames() const { return m_jointNames; }
    const Eigen::VectorXd& lowerLimits() const { return m_lower; }
    const Eigen::VectorXd& upperLimits() const { return m_upper; }
    const Eigen::VectorXd& velocityLimits() const { return m_velocity; }

    /// Index of a robot by name, or -1.
    int robotIndex(const std::string& name) const;
    std::optional<Eigen::VectorXd> namedConfiguration(const std::string& name) const;
    /// Where a session starts: "home", else the first named configuration (a Kautham problem's
    /// query1_init), else all zeros.
    Eigen::VectorXd restConfiguration() const;

    /// A configuration from text: a named configuration or comma-separated values
    /// (dofCount of them). @throws InputError naming `field` otherwise.
    Eigen::VectorXd parseConfiguration(const std::string& text, const std::string& field) const;

    /// True when every joint is within its limits (inclusive, with a 1e-9 tolerance).
    bool withinLimits(const Eigen::VectorXd& q) const;

private:
    Description m_d;
    int m_dofCount = 0;
    std::vector<std::string> m_jointNames;
    Eigen::VectorXd m_lower, m_upper, m_velocity;
};

}  // namespace sinergia::scene
