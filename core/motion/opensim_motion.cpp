#include "core/motion/opensim_motion.h"

#include "core/common/csv.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sinergia::motion {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr size_t kMaxLine = 1 << 20;

std::string trim(const std::string& s)
{
    const auto a = s.find_first_not_of(" \t\r\n");
    const auto b = s.find_last_not_of(" \t\r\n");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

std::vector<std::string> split(const std::string& line, char delimiter)
{
    std::vector<std::string> cells;
    if (delimiter == ' ') {
        std::istringstream in(line);
        std::string cell;
        while (in >> cell) cells.push_back(cell);
        return cells;
    }
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, delimiter)) cells.push_back(trim(cell));
    if (!line.empty() && line.back() == delimiter) cells.emplace_back();
    return cells;
}

// the role a column name plays: "" for none; a left-side name is never one
std::string roleOf(const std::string& column)
{
    std::string n = lower(trim(column));
    if (n.rfind("l_", 0) == 0 || (n.size() > 2 && n.compare(n.size() - 2, 2, "_l") == 0)) return "";
    if (n.rfind("r_", 0) == 0) n = n.substr(2);
    if (n.size() > 2 && n.compare(n.size() - 2, 2, "_r") == 0) n = n.substr(0, n.size() - 2);
    for (const auto& c : armMotionCoordinates())
        if (std::find(c.names.begin(), c.names.end(), n) != c.names.end()) return c.role;
    return "";
}

}  // namespace

MotionFile readMotionFile(const std::string& path, size_t maxRows)
{
    checkInputFile(path, limits::kMaxCsvBytes);
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "", "cannot open motion file");
    MotionFile f;
    f.path = path;
    std::string line;
    int number = 0;
    bool ended = false;
    int inDegreesLine = 0;
    // header: key=value lines up to endheader
    while (std::getline(in, line)) {
        ++number;
        if (line.size() > kMaxLine) throw InputError(path, number, "", "line longer than 1 MiB");
        requireUtf8(line, path, number, "header");
        const std::string t = trim(line);
        if (lower(t) == "endheader") {
            ended = true;
            break;
        }
        if (number == 1 && t.find('=') == std::string::npos) {
            f.name = t;
            continue;
        }
        const auto eq = t.find('=');
        if (eq != std::string::npos) {
            const std::string key = lower(trim(t.substr(0, eq)));
            f.header[key] = trim(t.substr(eq + 1));
            if (key == "indegrees") inDegreesLine = number;
        }
    }
    if (!ended) throw InputError(path, number, "endheader", "no 'endheader' line: not an OpenSim motion file");
    if (f.header.count("indegrees")) {
        const std::string v = lower(f.header["indegrees"]);
        if (v != "yes" && v != "no") throw InputError(path, inDegreesLine, "inDegrees", "'" + v + "' is neither yes nor no");
        f.inDegrees = v == "yes";
    } else {
        f.warnings.push_back("no inDegrees in the header: the angles are read as radians");
    }
    // the column names, then the rows
    while (std::getline(in, line)) {
        ++number;
        if (trim(line).empty()) continue;
        f.delimiter = line.find('\t') != std::string::npos ? '\t' : line.find(',') != std::string::npos ? ',' : ' ';
        requireUtf8(line, path, number, "columns");
        f.columns = split(trim(line), f.delimiter);
        f.columnsLine = number;
        requireDistinctColumns(f.columns, path, number, true);
        break;
    }
    if (f.columns.empty()) throw InputError(path, number, "", "no column names after endheader");
    const auto time = std::find_if(f.columns.begin(), f.columns.end(), [](const std::string& c) { return lower(c) == "time"; });
    if (time == f.columns.end()) throw InputError(path, f.columnsLine, "time", "no 'time' column");
    const size_t timeColumn = size_t(time - f.columns.begin());
    while (std::getline(in, line)) {
        ++number;
        if (line.size() > kMaxLine) throw InputError(path, number, "", "line longer than 1 MiB");
        if (trim(line).empty()) continue;
        if (f.rows.size() >= maxRows) throw InputError(path, number, "", "more than " + std::to_string(maxRows) + " rows");
        const auto cells = split(trim(line), f.delimiter);
        if (cells.size() != f.columns.size())
            throw InputError(path, number, "", "has " + std::to_string(cells.size()) + " values, the column line has " +
                                                   std::to_string(f.columns.size()));
        std::vector<double> row;
        for (size_t c = 0; c < cells.size(); ++c) {
            char* end = nullptr;
            errno = 0;
            const double v = std::strtod(cells[c].c_str(), &end);
            if (cells[c].empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
                throw InputError(path, number, f.columns[c], "'" + cells[c] + "' is not a finite number");
            row.push_back(v);
        }
        if (!finiteWithin(row[timeColumn], limits::kMaxRecordingSeconds))
            throw InputError(path, number, "time", "beyond a day (" + std::to_string(limits::kMaxRecordingSeconds) + " s)");
        if (!f.rows.empty() && row[timeColumn] < f.rows.back()[timeColumn])
            throw InputError(path, number, "time", "time goes backwards");
        f.rows.push_back(std::move(row));
        f.lines.push_back(number);
    }
    if (f.rows.empty()) throw InputError(path, number, "", "no data rows");
    // header counts are reported, not trusted
    auto checkCount = [&](const char* key, size_t actual) {
        auto found = f.header.find(lower(key));
        if (found == f.header.end()) return;
        char* end = nullptr;
        const long declared = std::strtol(found->second.c_str(), &end, 10);
        if (*end != '\0' || declared < 0 || size_t(declared) != actual)
            f.warnings.push_back(std::string("the header says ") + key + "=" + found->second + ", the file has " +
                                 std::to_string(actual) + "; the data are used");
    };
    checkCount("nRows", f.rows.size());
    checkCount("nColumns", f.columns.size());
    return f;
}

const std::vector<MotionCoordinate>& armMotionCoordinates()
{
    static const std::vector<MotionCoordinate> coordinates = {
        {"elevation_plane", {"elv_angle", "shoulder_plane", "plane_elv", "elevation_plane"}, true},
        {"elevation", {"shoulder_elv", "shoulder_ele", "shoulder_elevation"}, true},
        {"rotation", {"shoulder_rot", "shoulder_rotation"}, true},
        {"elbow_flexion", {"elbow_flexion", "elbow_flex"}, true},
        {"pronation", {"pro_sup", "pronation_supination"}, false},
    };
    return coordinates;
}

// The correspondence. OpenSim's thorax frame: X forward, Y up, Z to the right; the arm's world
// frame: x forward, y left, z up, so (x, y, z) = (X, -Z, Y). The humerus: its long axis -Y
// points from the shoulder to the elbow, its X is where the forearm points at 90 deg of flexion.
// R = Ry(plane) Rx(-elevation) Ry(rotation - plane): elevation 0 hangs the arm; plane 0 raises it
// sideways (abduction), 90 deg forwards (flexion); rotation > 0 is internal (the flexed forearm
// turns to the body), measured from the plane of elevation so that it keeps its meaning when
// the arm hangs. Pepper: upper arm Ry(theta1) Rz(theta2) e_x, flexion direction
// Ry(theta1) Rz(theta2) Rx(theta3) e_y.
ArmVector armJointsFromUpperLimb(double plane, double elevation, double rotation, double elbowFlexion, double pronation)
{
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(plane, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(-elevation, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(rotation - plane, Eigen::Vector3d::UnitY()))
                                  .toRotationMatrix();
    auto toArm = [](const Eigen::Vector3d& v) { return Eigen::Vector3d(v.x(), -v.z(), v.y()); };
    const Eigen::Vector3d upper = toArm(r * Eigen::Vector3d(0, -1, 0));
    const Eigen::Vector3d flexion = toArm(r * Eigen::Vector3d(1, 0, 0));
    ArmVector q;
    q[1] = std::asin(std::clamp(upper.y(), -1.0, 1.0));
    q[0] = std::atan2(-upper.z(), upper.x());
    const Eigen::Matrix3d bicep = (Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitZ())).toRotationMatrix();
    const Eigen::Vector3d f = bicep.transpose() * flexion;
    q[2] = std::atan2(f.z(), f.y());
    q[3] = elbowFlexion;
    q[4] = pronation;
    return q;
}

ArmRecording mapMotionToArm(const MotionFile& file, const ArmModel& arm)
{
    ArmRecording rec;
    rec.warnings = file.warnings;
    std::map<std::string, size_t> index;
    for (size_t c = 0; c < file.columns.size(); ++c) {
        const std::string role = roleOf(file.columns[c]);
        if (role.empty()) continue;
        if (index.count(role)) {
            rec.warnings.push_back("columns '" + file.columns[index[role]] + "' and '" + file.columns[c] + "' both give " +
                                   role + "; the first is used");
            continue;
        }
        index[role] = c;
        rec.columns[role] = file.columns[c];
    }
    for (const auto& coordinate : armMotionCoordinates()) {
        if (index.count(coordinate.role)) continue;
        std::string names;
        for (const auto& n : coordinate.names) names += (names.empty() ? "" : ", ") + n;
        if (coordinate.required)
            throw InputError(file.path, file.columnsLine, coordinate.role, "no column for the " + std::string(coordinate.role) +
                                                                               " coordinate (accepted names: " + names + ")");
        rec.warnings.push_back(std::string("no ") + coordinate.role + " column (" + names + "): theta5 is held at 0");
    }
    size_t timeColumn = 0;
    for (size_t c = 0; c < file.columns.size(); ++c)
        if (lower(file.columns[c]) == "time") timeColumn = c;
    const double unit = file.inDegrees ? kPi / 180.0 : 1.0;
    auto value = [&](const std::vector<double>& row, const char* role) {
        auto found = index.find(role);
        return found == index.end() ? 0.0 : row[found->second] * unit;
    };
    for (const auto& row : file.rows) {
        const ArmVector q = armJointsFromUpperLimb(value(row, "elevation_plane"), value(row, "elevation"), value(row, "rotation"),
                                                   value(row, "elbow_flexion"), value(row, "pronation"));
        const ArmVector c = arm.clamped(q);
        rec.clampedValues += int(((c - q).array().abs() > 1e-12).count());
        rec.times.push_back(row[timeColumn]);
        rec.joints.push_back(c);
    }
    if (rec.clampedValues > 0)
        rec.warnings.push_back(std::to_string(rec.clampedValues) + " joint values were outside the arm's limits and were clamped");
    return rec;
}

}  // namespace sinergia::motion
