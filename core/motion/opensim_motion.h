#pragma once

#include "core/motion/arm_model.h"

#include <map>
#include <string>
#include <vector>

namespace sinergia::motion {

/// An OpenSim motion or storage file (.mot, .sto) as read: header keys up to `endheader`, the
/// column names, and the numeric rows with their 1-based line numbers.
struct MotionFile {
    std::string path;
    std::string name;                           ///< the first header line
    std::map<std::string, std::string> header;  ///< key=value lines of the header
    bool inDegrees = false;                     ///< `inDegrees=yes`; absent: no, with a warning
    char delimiter = '\t';                      ///< '\t', ',' or ' ' (any whitespace)
    std::vector<std::string> columns;
    int columnsLine = 0;
    std::vector<std::vector<double>> rows;
    std::vector<int> lines;
    std::vector<std::string> warnings;          ///< e.g. an nRows the data do not have
};

/// Reads a motion file; tab-, comma- or whitespace-separated (the column line decides).
/// A header nRows or nColumns that disagrees with the data is a warning; the data are used.
/// @throws InputError naming the file, the line and the field: cannot open, no `endheader`, no
///         `time` column, a row with another number of cells, a cell that is not a finite
///         number, time going backwards, no data, or more than `maxRows` rows.
MotionFile readMotionFile(const std::string& path, size_t maxRows = 1000000);

/// The coordinates of an upper-limb model that drive the 5-DOF arm, and the names accepted for
/// each (case-insensitive; a right-side "r_" prefix or "_r" suffix is allowed, left-side ones are not).
struct MotionCoordinate {
    const char* role;  ///< "elevation_plane", "elevation", "rotation", "elbow_flexion", "pronation"
    std::vector<std::string> names;
    bool required;
};
const std::vector<MotionCoordinate>& armMotionCoordinates();

/// Joint angles of the arm along a motion file.
struct ArmRecording {
    std::vector<double> times;                   ///< [s]
    std::vector<ArmVector> joints;               ///< [rad], within the arm's limits
    std::map<std::string, std::string> columns;  ///< role -> the file's column it came from
    int clampedValues = 0;                       ///< joint values moved into the limits
    std::vector<std::string> warnings;
};

/// Maps a motion file onto the arm (the correspondence is documented in opensim_motion.cpp):
/// the humerus orientation R = Ry(plane) Rx(-elevation) Ry(rotation - plane) in the thorax frame
/// (X forward, Y up, Z right) gives theta1, theta2 (the upper arm's direction) and theta3 (where
/// the elbow flexes); theta4 = elbow_flexion; theta5 = pro_sup. Values are clamped into the
/// limits and counted. A missing pro_sup holds theta5 at 0 with a warning.
/// @throws InputError naming the file, the column line and the coordinate when a required
///         coordinate has no column (the message lists the accepted names).
ArmRecording mapMotionToArm(const MotionFile& file, const ArmModel& arm);

/// The arm's joints for one set of upper-limb angles [rad] (the same correspondence), unclamped.
ArmVector armJointsFromUpperLimb(double plane, double elevation, double rotation, double elbowFlexion, double pronation);

}  // namespace sinergia::motion
