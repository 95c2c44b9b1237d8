#include "core/hands/glove_recording.h"

#include "core/common/atomic_file.h"
#include "core/common/csv.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/recording_rows.h"
#include "core/hands/grasp_taxonomy.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <tuple>

namespace sinergia::hands {

const std::vector<std::string>& gloveSensorNames()
{
    static const std::vector<std::string> names = {
        "thumb_rotation", "thumb_mcp", "thumb_ip",
        "index_mcp", "index_pip", "index_dip",
        "middle_mcp", "middle_pip", "middle_dip",
        "ring_mcp", "ring_pip", "ring_dip",
        "little_mcp", "little_pip", "little_dip",
        "thumb_index_abduction", "index_middle_abduction", "middle_ring_abduction", "ring_little_abduction",
        "palm_arch", "wrist_flexion", "wrist_abduction",
    };
    return names;
}

void writeGloveCsv(const std::string& path, const GloveRecording& recording)
{
    std::ostringstream out;
    out << std::setprecision(17);
    out << "# CyberGlove grasp demonstrations, " << recording.rate << " Hz\n";
    out << "sample,time,operator,repetition,grasp_type,object,x,y,z,qw,qx,qy,qz";
    for (const auto& name : gloveSensorNames()) out << ',' << name;
    out << '\n';
    for (const auto& s : recording.samples) {
        out << s.id << ',' << s.time << ',' << s.operatorId << ',' << s.repetition << ',' << graspTypes()[size_t(s.graspType)].name
            << ',' << graspObjects()[size_t(s.object)].name << ',' << s.position.x() << ',' << s.position.y() << ','
            << s.position.z() << ',' << s.orientation.w() << ',' << s.orientation.x() << ',' << s.orientation.y() << ','
            << s.orientation.z();
        for (double v : s.sensors) out << ',' << v;
        out << '\n';
    }
    writeFileAtomically(path, out.str());
}

GloveRecording readGloveCsv(const std::string& path)
{
    const CsvFile csv = readCsv(path);
    auto need = [&](const std::string& name) {
        const int c = csv.column(name);
        if (c < 0) throw InputError(path, csv.headerLine, name, "missing column");
        return c;
    };
    const int sample = need("sample"), time = need("time"), op = need("operator"), repetition = need("repetition");
    const int type = need("grasp_type"), object = need("object");
    const std::array<int, 7> pose = {need("x"), need("y"), need("z"), need("qw"), need("qx"), need("qy"), need("qz")};
    std::array<int, kGloveSensors> sensors{};
    for (int k = 0; k < kGloveSensors; ++k) {
        const std::string& name = gloveSensorNames()[size_t(k)];
        sensors[size_t(k)] = csv.column(name);
        if (sensors[size_t(k)] < 0)
            throw InputError(path, csv.headerLine, name, "missing glove sensor column (a CyberGlove file has all 22)");
    }
    if (csv.rows.empty()) throw InputError(path, csv.headerLine, "", "no samples");
    if (static_cast<long long>(csv.rows.size()) > kMaxGloveSamples)
        throw InputError(path, csv.lines[size_t(kMaxGloveSamples)], "", "more than " + std::to_string(kMaxGloveSamples) + " samples");

    GloveRecording recording;
    recording.samples.reserve(csv.rows.size());
    RunClock<std::tuple<int, int, int>> clock(limits::kMaxDeviceGap);
    auto index = [&](size_t r, int column, const std::string& field) {
        const double v = csv.number(r, column);
        if (v != std::floor(v) || v < 0 || v >= kMaxGloveIndex)
            throw InputError(path, csv.lines[r], field, "expected an integer in [0, " + std::to_string(kMaxGloveIndex) + ")");
        return int(v);
    };
    for (size_t r = 0; r < csv.rows.size(); ++r) {
        const int line = csv.lines[r];
        GloveSample s;
        const double id = csv.number(r, sample);
        if (id != std::floor(id) || std::abs(id) > 9e15) throw InputError(path, line, "sample", "must be an integer");
        s.id = static_cast<long long>(id);
        s.time = csv.number(r, time);
        s.operatorId = index(r, op, "operator");
        s.repetition = index(r, repetition, "repetition");
        s.graspType = graspTypeIndex(csv.rows[r][size_t(type)]);
        if (s.graspType < 0) throw InputError(path, line, "grasp_type", "unknown grasp type '" + csv.rows[r][size_t(type)] + "'");
        s.object = graspObjectIndex(csv.rows[r][size_t(object)]);
        if (s.object < 0) throw InputError(path, line, "object", "unknown object '" + csv.rows[r][size_t(object)] + "'");
        s.position = {csv.number(r, pose[0]), csv.number(r, pose[1]), csv.number(r, pose[2])};
        for (int k = 0; k < 3; ++k)
            if (!finiteWithin(s.position[k], limits::kMaxCoordinate))
                throw InputError(path, line, csv.header[size_t(pose[k])], "beyond " + std::to_string(limits::kMaxCoordinate) + " m");
        s.orientation = unitQuaternion(csv.number(r, pose[3]), csv.number(r, pose[4]), csv.number(r, pose[5]), csv.number(r, pose[6]), path, line, "qw");
        for (int k = 0; k < kGloveSensors; ++k) {
            s.sensors[size_t(k)] = csv.number(r, sensors[size_t(k)]);
            if (!finiteWithin(s.sensors[size_t(k)], 2.0 * M_PI))
                throw InputError(path, line, csv.header[size_t(sensors[size_t(k)])], "a joint angle beyond one turn (+-2 pi rad)");
        }
        if (!finiteWithin(s.time, limits::kMaxRecordingSeconds))
            throw InputError(path, line, "time", "beyond a day (" + std::to_string(limits::kMaxRecordingSeconds) + " s)");
        clock.advance(std::make_tuple(s.operatorId, s.graspType, s.repetition), s.time, path, line, "the demonstration");
        recording.samples.push_back(s);
    }
    // the rate from the median step
    std::vector<double> steps;
    for (size_t i = 1; i < recording.samples.size(); ++i) {
        const double dt = recording.samples[i].time - recording.samples[i - 1].time;
        if (dt > 0) steps.push_back(dt);
    }
    if (!steps.empty()) {
        std::nth_element(steps.begin(), steps.begin() + long(steps.size() / 2), steps.end());
        recording.rate = 1.0 / steps[steps.size() / 2];
    }
    return recording;
}

}  // namespace sinergia::hands
