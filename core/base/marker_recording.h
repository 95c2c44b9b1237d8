#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace sinergia::base {

/// The markers of one arm at one instant (seed 000, "Motion capture": the 3-D positions of the
/// shoulders, elbows and wrists and the palm orientation), in the world frame at the table centre.
struct ArmMarkers {
    Eigen::Vector3d shoulder = Eigen::Vector3d::Zero();  ///< [m]
    Eigen::Vector3d elbow = Eigen::Vector3d::Zero();     ///< [m]
    Eigen::Vector3d wrist = Eigen::Vector3d::Zero();     ///< [m]
    Eigen::Quaterniond palm = Eigen::Quaterniond::Identity();  ///< unit; the hand frame (z along the fingers, y the palm normal)
};

/// One frame of a capture: both arms' markers and where the targets stood.
struct MarkerSample {
    long long id = 0;
    double time = 0.0;       ///< [s] from the execution's start
    int operatorId = 0;
    int execution = 0;
    double thetaT = 0.0;     ///< [rad] the targets' azimuth about the table (SEED_SPECS S5.3)
    std::array<ArmMarkers, 2> arms;  ///< left, right
};

/// A marker capture: executions of walking to the table and grasping, at a stated rate.
struct MarkerRecording {
    double rate = 50.0;      ///< [Hz] the capture's frame rate, as the file states it
    std::vector<MarkerSample> samples;
};

/// Bounds on what a marker file may ask for.
constexpr double kMaxMarkerRate = 2000.0;        ///< [Hz]
constexpr size_t kMaxMarkerSamples = 20000000;   ///< rows
constexpr double kMaxMarkerCoordinate = 1000.0;  ///< [m] from the table centre

/// CSV: a first line `# rate_hz: R`, then the columns sample, time, operator, execution,
/// theta_t and, per arm (left_, right_), shoulder_x/y/z, elbow_x/y/z, wrist_x/y/z [m],
/// palm_qw/qx/qy/qz. Units m, rad, s. Written atomically.
void writeMarkerCsv(const std::string& path, const MarkerRecording& recording);

/// @throws InputError naming the file, the line and the field: no stated rate or one outside
///         (0, 2000] Hz, a missing marker column, a value that is not a finite number, a
///         position beyond 1 km, a palm quaternion whose norm is not 1 (within 1e-3), an
///         operator or execution that is not an integer, a time that goes backwards within an
///         execution, no samples, more than 2e7 rows.
MarkerRecording readMarkerCsv(const std::string& path);

/// The recording resampled at `rate` [Hz] per execution: positions interpolated linearly, palm
/// orientations by slerp, theta_t held (SEED_SPECS S5.4: optical capture resampled to 50 Hz).
/// The same recording when it is at that rate already.
MarkerRecording resampleMarkers(const MarkerRecording& recording, double rate);

}  // namespace sinergia::base
