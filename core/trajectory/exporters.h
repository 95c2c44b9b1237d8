#pragma once

#include "core/trajectory/trajectory.h"

#include <string>
#include <vector>

namespace sinergia::trajectory {

/// What an export says about where the trajectory came from (header comments, metadata).
struct ExportInfo {
    std::string source;   ///< the path file
    std::string planner;
    std::string seed;
    std::string limits;   ///< how the limits were set
};

/// The joints of one robot: names starting with "robot/" (all joints when robot is empty).
std::vector<int> jointsOf(const Trajectory& trajectory, const std::string& robot);

/// JSON: joint_names, time_from_start, positions, velocities, accelerations, units, method; atomic.
void writeTrajectoryJson(const std::string& file, const Trajectory& trajectory, const ExportInfo& info);
Trajectory readTrajectoryJson(const std::string& file);

/// CSV: time_from_start, the positions, then (with `derivatives`) <joint>_vel and <joint>_acc
/// columns; units in a "# units:" first line; atomic.
void writeTrajectoryCsv(const std::string& file, const Trajectory& trajectory, bool derivatives);
Trajectory readTrajectoryCsv(const std::string& file);

/// ROS trajectory_msgs/JointTrajectory as YAML: joint_names and points with positions,
/// velocities, accelerations and time_from_start {sec, nanosec}; one message for the joints
/// of `robot` (all when empty); atomic.
void writeRosJointTrajectoryYaml(const std::string& file, const Trajectory& trajectory, const std::string& robot);
Trajectory readRosJointTrajectoryYaml(const std::string& file);

/// URScript for one arm (its 6 joints, chosen by the robot name): a safe movej to the start,
/// then servoj at the trajectory's period (with lookahead_time and gain) or movej through
/// the samples with a blend radius; a header comment with the source, planner, seed and
/// limits; atomic. @throws InputError when the robot does not have exactly 6 joints.
struct UrScriptOptions {
    bool servo = true;
    double lookahead = 0.1;  ///< servoj lookahead_time [s], 0.03..0.2
    double gain = 300.0;     ///< servoj gain, 100..2000
    double blend = 0.01;     ///< movej blend radius [m]; under half the tool's travel between targets (the UR manual)
    /// movej: the joint speed [rad/s] and acceleration [rad/s^2] of every move (the arm's
    /// slowest limit, scaled), and the targets: the path's waypoints (empty: the samples)
    double speed = 0.5, acceleration = 1.0;
    std::vector<Eigen::VectorXd> targets;
};

/// The six joints of a UR arm in `trajectory`, in the order URScript takes them: `arm` is a
/// robot (its joints ending in shoulder_pan_joint ... wrist_3_joint: a robot with a hand drives
/// its arm) or ROBOT/PREFIX for a robot with two arms (`mobile/left_`).
/// @throws InputError naming --arm when there is not exactly one such arm, listing the choices.
std::vector<int> urArmJoints(const Trajectory& trajectory, const std::string& arm);
void writeUrScript(const std::string& file, const Trajectory& trajectory, const std::string& robot, const ExportInfo& info,
                   const UrScriptOptions& options = {});

}  // namespace sinergia::trajectory
