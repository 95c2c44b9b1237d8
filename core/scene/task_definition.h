#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace sinergia::scene {

/// Hand indices of the two-handed tasks: 0 left, 1 right.
inline constexpr int kLeft = 0;
inline constexpr int kRight = 1;

/// A demonstration task of the scene (seed 001, §V-B), as the virtual demonstrator and the
/// task-query sampler read it. Positions in the world frame [m], angles [rad].
struct TaskDefinition {
    std::string name;
    std::string description;
    /// Named configurations where the hands hold the objects at the start and at the goal.
    std::string startConfiguration;
    std::string goalConfiguration;
    /// Full side lengths of the box in which each hand's start (the object's start position)
    /// varies around the start configuration's hand position; likewise for the goal.
    std::array<Eigen::Vector3d, 2> startArea{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    std::array<Eigen::Vector3d, 2> goalArea{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    /// Spread of each hand's orientation about the vertical at start and goal (+- half) [rad].
    double rotationSpread = 0.0;
    /// Seconds per execution: drawn uniformly in [min, max].
    double minDuration = 2.0;
    double maxDuration = 3.5;
    /// Free movement: the hands sweep `workspace` boxes (centre, full sides) instead of going
    /// from start to goal; `minDuration` is then the length of the whole sweep.
    bool freeMovement = false;
    std::array<Eigen::Vector3d, 2> workspaceCentre{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    std::array<Eigen::Vector3d, 2> workspaceSize{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    /// The scene objects the hands grasp or move in this task. Their poses in the scene file
    /// are only where they usually stand: while the task runs they move with the hands, so
    /// the task's collision checks leave them out (see Scene::forTask).
    std::vector<std::string> objects;
    /// False for tasks planned without demonstrations (the Bottle task of §VI-B).
    bool demonstrated = true;
};

}  // namespace sinergia::scene
