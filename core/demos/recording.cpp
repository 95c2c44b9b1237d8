#include "core/demos/recording.h"

#include "core/common/atomic_file.h"
#include "core/common/csv.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/recording_rows.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace sinergia::demos {
namespace {

const char* kHands[2] = {"left", "right"};
const char* kFields[9] = {"x", "y", "z", "qw", "qx", "qy", "qz", "flexion", "abduction"};

}  // namespace

Eigen::Isometry3d WristSample::handPose() const
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = position;
    pose.linear() = (orientation.normalized() * Eigen::AngleAxisd(flexion, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(abduction, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    return pose;
}

void writeRecordingCsv(const std::string& path, const Recording& recording)
{
    std::ostringstream out;
    out << std::setprecision(10);
    if (!recording.task.empty()) out << "# task: " << recording.task << '\n';
    out << "sample,time,operator,execution";
    for (const char* hand : kHands)
        for (const char* field : kFields) out << ',' << hand << '_' << field;
    out << '\n';
    for (const auto& s : recording.samples) {
        out << s.id << ',' << s.time << ',' << s.operatorId << ',' << s.execution;
        for (const auto& w : s.wrists)
            out << ',' << w.position.x() << ',' << w.position.y() << ',' << w.position.z() << ',' << w.orientation.w()
                << ',' << w.orientation.x() << ',' << w.orientation.y() << ',' << w.orientation.z() << ',' << w.flexion
                << ',' << w.abduction;
        out << '\n';
    }
    // never a recording its reader refuses (readCsv's size limit)
    const std::string text = out.str();
    if (text.size() > limits::kMaxCsvBytes)
        throw InputError(path, 0, "",
                         "the recording would be " + std::to_string(text.size() >> 20) + " MiB, more than the " +
                             std::to_string(limits::kMaxCsvBytes >> 20) + " MiB a recording is read up to (demo map): record fewer "
                             "operators or executions (in several files), or import a shorter motion");
    writeFileAtomically(path, text);
}

Recording readRecordingCsv(const std::string& path)
{
    const CsvFile csv = readCsv(path);
    auto need = [&](const std::string& name) {
        const int c = csv.column(name);
        if (c < 0) throw InputError(path, csv.headerLine, name, "missing column");
        return c;
    };
    const int sample = need("sample"), time = need("time");
    const int op = csv.column("operator"), execution = csv.column("execution");
    int columns[2][9];
    for (int h = 0; h < 2; ++h)
        for (int f = 0; f < 9; ++f) columns[h][f] = need(std::string(kHands[h]) + "_" + kFields[f]);

    Recording recording;
    // the task name, when the file says it in its first comment line
    {
        std::ifstream in(path);
        std::string first;
        if (std::getline(in, first) && first.rfind("# task: ", 0) == 0) recording.task = first.substr(8);
        if (!recording.task.empty() && recording.task.back() == '\r') recording.task.pop_back();
        requireUtf8(recording.task, path, 1, "task");
    }
    auto whole = [&](size_t r, int column, double limit) {
        const double v = csv.number(r, column);
        if (v != std::floor(v) || std::abs(v) > limit)
            throw InputError(path, csv.lines[r], csv.header[size_t(column)],
                             "must be a whole number within +-" + std::to_string(static_cast<long long>(limit)));
        return v;
    };
    auto bounded = [&](size_t r, int column, double limit) {
        const double v = csv.number(r, column);
        if (std::abs(v) > limit)
            throw InputError(path, csv.lines[r], csv.header[size_t(column)], "is outside +-" + formatNumber(limit));
        return v;
    };
    RunClock<std::pair<int, int>> clock;
    for (size_t r = 0; r < csv.rows.size(); ++r) {
        RecordingSample s;
        s.id = static_cast<long long>(whole(r, sample, 1e15));
        s.time = bounded(r, time, limits::kMaxRecordingSeconds);
        s.operatorId = op >= 0 ? static_cast<int>(whole(r, op, 1e9)) : 0;
        s.execution = execution >= 0 ? static_cast<int>(whole(r, execution, 1e9)) : 0;
        for (int h = 0; h < 2; ++h) {
            double v[9];
            // positions [m] within the coordinate limit; quaternions and angles [rad] small
            for (int f = 0; f < 9; ++f) v[f] = bounded(r, columns[h][f], f < 3 ? limits::kMaxCoordinate : 1e3);
            WristSample& w = s.wrists[size_t(h)];
            w.position = Eigen::Vector3d(v[0], v[1], v[2]);
            w.orientation = unitQuaternion(v[3], v[4], v[5], v[6], path, csv.lines[r], std::string(kHands[h]) + "_q");
            w.flexion = v[7];
            w.abduction = v[8];
        }
        clock.advance({s.operatorId, s.execution}, s.time, path, csv.lines[r],
                      "operator " + std::to_string(s.operatorId) + ", execution " + std::to_string(s.execution));
        recording.samples.push_back(s);
    }
    if (recording.samples.empty()) throw InputError(path, csv.headerLine, "", "no samples after the header");
    return recording;
}

}  // namespace sinergia::demos
