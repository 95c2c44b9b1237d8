#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace sinergia::demos {

/// [rad/s] No joint of a person's arm, nor of an arm following one, moves faster within one
/// continuous run: 0.5 rad between two samples at 50 Hz. Mapping splits a run where an arm
/// would (demos::mapRecording); the virtual demonstrator draws such a motion again.
constexpr double kMaxJointSpeed = 25.0;

/// One wrist at one instant, as the rig measures it (seed 001, §V-C): the tracker's position
/// and orientation in the world frame, and the glove's two wrist angles.
struct WristSample {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m]
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< unit
    double flexion = 0.0;    ///< [rad], about the hand's y (thumb) axis
    double abduction = 0.0;  ///< [rad], about the hand's x axis (palm normal)

    /// The hand frame: world <- hand = world <- sensor * Ry(flexion) * Rx(abduction).
    Eigen::Isometry3d handPose() const;
};

/// One sample of both hands, 50 Hz in the seeds' rig.
struct RecordingSample {
    long long id = 0;
    double time = 0.0;  ///< [s] from the execution's start
    int operatorId = 0;
    int execution = 0;
    std::array<WristSample, 2> wrists;  ///< left, right
};

/// A recording: executions of one task by one or more operators, in time order per execution.
struct Recording {
    std::string task;
    std::vector<RecordingSample> samples;
};

/// CSV columns: sample, time, operator, execution, then per hand (left_, right_) x, y, z,
/// qw, qx, qy, qz, flexion, abduction. Units m, rad, s. Written atomically.
void writeRecordingCsv(const std::string& path, const Recording& recording);

/// @throws InputError naming the file and line: a missing column, a value that is not a
///         finite number (NaN), a quaternion whose norm differs from 1 by more than 1e-3, or
///         a time that goes backwards within an execution.
Recording readRecordingCsv(const std::string& path);

}  // namespace sinergia::demos
