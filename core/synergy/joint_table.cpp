#include "core/synergy/joint_table.h"

#include "core/common/atomic_file.h"
#include "core/common/csv.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <sstream>

namespace sinergia::synergy {

double samplePeriod(const JointTable& table)
{
    std::vector<double> steps;
    for (size_t i = 1; i < table.times.size(); ++i)
        if (table.times[i] > table.times[i - 1]) steps.push_back(table.times[i] - table.times[i - 1]);
    if (steps.empty()) return 0.0;
    std::nth_element(steps.begin(), steps.begin() + long(steps.size() / 2), steps.end());
    return steps[steps.size() / 2];
}

std::vector<RowRange> tableRuns(const JointTable& table)
{
    const Eigen::Index n = table.samples.rows();
    const bool timed = Eigen::Index(table.times.size()) == n;
    const bool identified = Eigen::Index(table.runs.size()) == n;
    const double gap = kRunGapPeriods * (timed ? samplePeriod(table) : 0.0);
    std::vector<RowRange> runs;
    Eigen::Index begin = 0;
    for (Eigen::Index i = 1; i <= n; ++i) {
        const bool cut = i == n || (identified && table.runs[size_t(i)] != table.runs[size_t(i - 1)]) ||
                         (timed && (table.times[size_t(i)] <= table.times[size_t(i - 1)] ||
                                    (gap > 0 && table.times[size_t(i)] - table.times[size_t(i - 1)] > gap)));
        if (cut) {
            if (i > begin) runs.push_back({begin, i});
            begin = i;
        }
    }
    return runs;
}

double largestStepWithinRuns(const JointTable& table)
{
    double largest = 0.0;
    for (const RowRange& run : tableRuns(table))
        for (Eigen::Index i = run.begin + 1; i < run.end; ++i)
            largest = std::max(largest, (table.samples.row(i) - table.samples.row(i - 1)).cwiseAbs().maxCoeff());
    return largest;
}

JointTable readJointCsv(const std::string& path)
{
    const CsvFile csv = readCsv(path);
    JointTable table;
    int timeColumn = -1;
    std::array<int, 3> runColumns{-1, -1, -1};  // operator, execution, run
    std::vector<int> jointColumns;
    for (size_t c = 0; c < csv.header.size(); ++c) {
        const std::string& name = csv.header[c];
        if (name.empty()) throw InputError(path, csv.headerLine, "column " + std::to_string(c + 1), "empty column name");
        if (name == "time") timeColumn = static_cast<int>(c);
        else if (name == "operator") runColumns[0] = static_cast<int>(c);
        else if (name == "execution") runColumns[1] = static_cast<int>(c);
        else if (name == "run") runColumns[2] = static_cast<int>(c);
        else if (name == "index" || name == "sample") continue;
        else {
            if (std::find(table.jointNames.begin(), table.jointNames.end(), name) != table.jointNames.end())
                throw InputError(path, csv.headerLine, name, "column named twice");
            jointColumns.push_back(static_cast<int>(c));
            table.jointNames.push_back(name);
        }
    }
    if (jointColumns.size() > size_t(limits::kMaxJoints))
        throw InputError(path, csv.headerLine, "header", "more than " + std::to_string(limits::kMaxJoints) + " joint columns (the limit)");
    if (jointColumns.empty()) throw InputError(path, csv.headerLine, "header", "no joint columns");
    if (csv.rows.empty()) throw InputError(path, csv.headerLine, "", "no samples after the header");
    const bool identified = runColumns[0] >= 0 || runColumns[1] >= 0 || runColumns[2] >= 0;
    auto integer = [&](size_t r, int column) {
        const double v = csv.number(r, column);
        if (v != std::floor(v) || std::abs(v) > 1e9)
            throw InputError(path, csv.lines[r], csv.header[size_t(column)], "must be an integer");
        return static_cast<int>(v);
    };
    table.samples.resize(static_cast<Eigen::Index>(csv.rows.size()), static_cast<Eigen::Index>(jointColumns.size()));
    for (size_t r = 0; r < csv.rows.size(); ++r) {
        for (size_t j = 0; j < jointColumns.size(); ++j) {
            const double v = csv.number(r, jointColumns[j]);
            // [rad] or [m]: larger values overflow the covariance of a basis
            if (std::abs(v) > limits::kMaxCoordinate)
                throw InputError(path, csv.lines[r], table.jointNames[j], "is outside +-1e6");
            table.samples(Eigen::Index(r), Eigen::Index(j)) = v;
        }
        if (identified) {
            RunId id;
            if (runColumns[0] >= 0) id.operatorId = integer(r, runColumns[0]);
            if (runColumns[1] >= 0) id.execution = integer(r, runColumns[1]);
            if (runColumns[2] >= 0) id.run = integer(r, runColumns[2]);
            table.runs.push_back(id);
        }
        if (timeColumn >= 0) {
            const double t = csv.number(r, timeColumn);
            if (std::abs(t) > 1e9) throw InputError(path, csv.lines[r], "time", "is outside +-1e9 s");
            // within a run time goes forward; without run columns a restart begins a new run
            if (identified && r > 0 && table.runs[r] == table.runs[r - 1] && t <= table.times.back())
                throw InputError(path, csv.lines[r], "time", "does not increase within the run");
            table.times.push_back(t);
        }
    }
    return table;
}

void writeJointCsv(const std::string& path, const JointTable& table)
{
    std::ostringstream out;
    out << std::setprecision(12);
    const bool timed = !table.times.empty();
    const bool identified = !table.runs.empty();
    std::vector<std::string> header;
    if (timed) header.push_back("time");
    if (identified) header.insert(header.end(), {"operator", "execution", "run"});
    header.insert(header.end(), table.jointNames.begin(), table.jointNames.end());
    for (size_t c = 0; c < header.size(); ++c) out << (c ? "," : "") << header[c];
    out << '\n';
    for (Eigen::Index r = 0; r < table.samples.rows(); ++r) {
        bool first = true;
        auto cell = [&](const auto& value) {
            out << (first ? "" : ",") << value;
            first = false;
        };
        if (timed) cell(table.times[size_t(r)]);
        if (identified) {
            const RunId& id = table.runs[size_t(r)];
            cell(id.operatorId);
            cell(id.execution);
            cell(id.run);
        }
        for (Eigen::Index j = 0; j < table.samples.cols(); ++j) cell(table.samples(r, j));
        out << '\n';
    }
    writeFileAtomically(path, out.str());
}

JointTable tableRows(const JointTable& table, const RowRange& range)
{
    JointTable out;
    out.jointNames = table.jointNames;
    out.samples = table.samples.middleRows(range.begin, range.size());
    if (!table.times.empty()) out.times.assign(table.times.begin() + range.begin, table.times.begin() + range.end);
    if (!table.runs.empty()) out.runs.assign(table.runs.begin() + range.begin, table.runs.begin() + range.end);
    return out;
}

std::string hashTable(const JointTable& table)
{
    std::uint64_t hash = 1469598103934665603ull;
    auto mix = [&hash](const void* data, size_t size) {
        const auto* bytes = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < size; ++i) {
            hash ^= bytes[i];
            hash *= 1099511628211ull;
        }
    };
    for (const auto& name : table.jointNames) mix(name.data(), name.size() + 1);
    for (Eigen::Index r = 0; r < table.samples.rows(); ++r)
        for (Eigen::Index c = 0; c < table.samples.cols(); ++c) {
            const double v = table.samples(r, c);
            mix(&v, sizeof v);
        }
    std::ostringstream text;
    text << std::hex << std::setw(16) << std::setfill('0') << hash;
    return text.str();
}

}  // namespace sinergia::synergy
