#include "core/base/marker_recording.h"

#include "core/common/atomic_file.h"
#include "core/common/csv.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/recording_rows.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace sinergia::base {
namespace {

const char* kArms[2] = {"left", "right"};
const char* kPoints[3] = {"shoulder", "elbow", "wrist"};
const char* kAxes[3] = {"x", "y", "z"};
const char* kQuaternion[4] = {"palm_qw", "palm_qx", "palm_qy", "palm_qz"};

/// The rate a file states in its leading comment lines (`# rate_hz: R`), with its line; 0 when none.
double statedRate(const std::string& path, int& line)
{
    checkInputFile(path, limits::kMaxCsvBytes);  // before the first read: a FIFO would block it
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "", "cannot open file");
    std::string text;
    line = 0;
    while (std::getline(in, text) && line < 100) {
        ++line;
        if (text.empty() || text[0] != '#') {
            if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
            break;
        }
        const auto at = text.find("rate_hz:");
        if (at == std::string::npos) continue;
        const std::string value = text.substr(at + 8);
        char* end = nullptr;
        const double rate = std::strtod(value.c_str(), &end);
        while (end && (*end == ' ' || *end == '\t' || *end == '\r')) ++end;
        if (end == value.c_str() || (end && *end != '\0') || !std::isfinite(rate))
            throw InputError(path, line, "rate_hz", "'" + value + "' is not a number");
        return rate;
    }
    line = 0;  // not stated
    return 0.0;
}

int integerCell(const CsvFile& csv, size_t row, int column)
{
    const double v = csv.number(row, column);
    if (v != std::floor(v) || std::abs(v) > 1e9)
        throw InputError(csv.path, csv.lines[row], csv.header[size_t(column)], "must be an integer of at most 1e9");
    return static_cast<int>(v);
}

}  // namespace

void writeMarkerCsv(const std::string& path, const MarkerRecording& recording)
{
    std::ostringstream out;
    out << std::setprecision(10);
    out << "# rate_hz: " << recording.rate << "\n# sinergia marker recording: world frame at the table centre, m, rad, s\n";
    out << "sample,time,operator,execution,theta_t";
    for (const char* arm : kArms) {
        for (const char* point : kPoints)
            for (const char* axis : kAxes) out << ',' << arm << '_' << point << '_' << axis;
        for (const char* q : kQuaternion) out << ',' << arm << '_' << q;
    }
    out << '\n';
    for (const auto& s : recording.samples) {
        out << s.id << ',' << s.time << ',' << s.operatorId << ',' << s.execution << ',' << s.thetaT;
        for (const auto& a : s.arms) {
            for (const Eigen::Vector3d* p : {&a.shoulder, &a.elbow, &a.wrist}) out << ',' << p->x() << ',' << p->y() << ',' << p->z();
            out << ',' << a.palm.w() << ',' << a.palm.x() << ',' << a.palm.y() << ',' << a.palm.z();
        }
        out << '\n';
    }
    writeFileAtomically(path, out.str());
}

MarkerRecording readMarkerCsv(const std::string& path)
{
    MarkerRecording recording;
    int rateLine = 0;
    recording.rate = statedRate(path, rateLine);
    if (rateLine == 0)
        throw InputError(path, 1, "rate_hz", "the capture rate is not stated: the file must begin with '# rate_hz: <Hz>'");
    if (!(recording.rate > 0.0 && recording.rate <= kMaxMarkerRate))
        throw InputError(path, rateLine, "rate_hz", "must be in (0, " + std::to_string(int(kMaxMarkerRate)) + "] Hz");
    const CsvFile csv = readCsv(path);
    if (csv.rows.size() > kMaxMarkerSamples)
        throw InputError(path, csv.lines[kMaxMarkerSamples], "", "more than " + std::to_string(kMaxMarkerSamples) + " samples");
    auto need = [&](const std::string& name) {
        const int c = csv.column(name);
        if (c < 0) throw InputError(path, csv.headerLine, name, "missing column");
        return c;
    };
    const int sample = need("sample"), time = need("time"), op = need("operator"), execution = need("execution");
    const int theta = need("theta_t");
    int positions[2][3][3], quaternion[2][4];
    for (int a = 0; a < 2; ++a) {
        for (int p = 0; p < 3; ++p)
            for (int x = 0; x < 3; ++x) positions[a][p][x] = need(std::string(kArms[a]) + "_" + kPoints[p] + "_" + kAxes[x]);
        for (int q = 0; q < 4; ++q) quaternion[a][q] = need(std::string(kArms[a]) + "_" + kQuaternion[q]);
    }
    RunClock<std::pair<int, int>> clock(limits::kMaxDeviceGap);
    recording.samples.reserve(csv.rows.size());
    for (size_t r = 0; r < csv.rows.size(); ++r) {
        MarkerSample s;
        const double id = csv.number(r, sample);
        if (id != std::floor(id) || std::abs(id) > 9e15) throw InputError(path, csv.lines[r], "sample", "must be an integer");
        s.id = static_cast<long long>(id);
        s.time = csv.number(r, time);
        if (!finiteWithin(s.time, limits::kMaxRecordingSeconds))
            throw InputError(path, csv.lines[r], "time", "beyond a day (" + std::to_string(limits::kMaxRecordingSeconds) + " s)");
        s.operatorId = integerCell(csv, r, op);
        s.execution = integerCell(csv, r, execution);
        s.thetaT = csv.number(r, theta);
        if (std::abs(s.thetaT) > 2.0 * M_PI) throw InputError(path, csv.lines[r], "theta_t", "must be within [-2 pi, 2 pi] rad");
        for (int a = 0; a < 2; ++a) {
            ArmMarkers& m = s.arms[size_t(a)];
            Eigen::Vector3d* points[3] = {&m.shoulder, &m.elbow, &m.wrist};
            for (int p = 0; p < 3; ++p)
                for (int x = 0; x < 3; ++x) {
                    const double v = csv.number(r, positions[a][p][x]);
                    if (std::abs(v) > kMaxMarkerCoordinate)
                        throw InputError(path, csv.lines[r], csv.header[size_t(positions[a][p][x])], "further than 1 km from the table");
                    (*points[p])[x] = v;
                }
            double q[4];
            for (int k = 0; k < 4; ++k) q[k] = csv.number(r, quaternion[a][k]);
            m.palm = unitQuaternion(q[0], q[1], q[2], q[3], path, csv.lines[r], std::string(kArms[a]) + "_palm_q");
        }
        clock.advance({s.operatorId, s.execution}, s.time, path, csv.lines[r],
                      "operator " + std::to_string(s.operatorId) + ", execution " + std::to_string(s.execution));
        recording.samples.push_back(s);
    }
    if (recording.samples.empty()) throw InputError(path, csv.headerLine, "", "no samples after the header");
    return recording;
}

MarkerRecording resampleMarkers(const MarkerRecording& recording, double rate)
{
    if (std::abs(recording.rate - rate) < 1e-9) return recording;
    // the runs: [begin, end) of each (operator, execution)
    std::vector<std::pair<size_t, size_t>> runs;
    for (size_t begin = 0, end = 0; begin < recording.samples.size(); begin = end) {
        while (end < recording.samples.size() && recording.samples[end].operatorId == recording.samples[begin].operatorId &&
               recording.samples[end].execution == recording.samples[begin].execution)
            ++end;
        runs.emplace_back(begin, end);
    }
    // the samples it makes, before making them: every run's span at the new rate
    double made = 0.0;
    for (const auto& [begin, end] : runs) made += std::floor((recording.samples[end - 1].time - recording.samples[begin].time) * rate) + 1.0;
    if (!(made <= double(kMaxMarkerSamples)))
        throw InputError("", 0, "rate_hz", "resampling to " + std::to_string(rate) + " Hz makes more than " + std::to_string(kMaxMarkerSamples) +
                                               " samples (the limit)");
    MarkerRecording out;
    out.rate = rate;
    long long id = 0;
    for (const auto& [begin, end] : runs) {
        const double t0 = recording.samples[begin].time, t1 = recording.samples[end - 1].time;
        size_t k = begin;
        for (long long i = 0; t0 + double(i) / rate <= t1 + 1e-9; ++i) {
            const double t = t0 + double(i) / rate;
            while (k + 1 < end && recording.samples[k + 1].time <= t) ++k;
            const MarkerSample& a = recording.samples[k];
            const MarkerSample& b = recording.samples[std::min(k + 1, end - 1)];
            const double span = b.time - a.time;
            const double u = span > 0 ? std::clamp((t - a.time) / span, 0.0, 1.0) : 0.0;
            MarkerSample s = a;
            s.id = id++;
            s.time = t;
            for (int arm = 0; arm < 2; ++arm) {
                ArmMarkers& m = s.arms[size_t(arm)];
                const ArmMarkers &ma = a.arms[size_t(arm)], &mb = b.arms[size_t(arm)];
                m.shoulder = ma.shoulder + u * (mb.shoulder - ma.shoulder);
                m.elbow = ma.elbow + u * (mb.elbow - ma.elbow);
                m.wrist = ma.wrist + u * (mb.wrist - ma.wrist);
                m.palm = ma.palm.slerp(u, mb.palm);
            }
            out.samples.push_back(s);
        }
    }
    return out;
}

}  // namespace sinergia::base
