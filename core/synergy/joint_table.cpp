#include "core/synergy/joint_table.h"

#include "core/common/atomic_file.h"
#include "core/common/csv.h"
#include "core/common/error.h"

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <sstream>

namespace sinergia::synergy {

JointTable readJointCsv(const std::string& path)
{
    const CsvFile csv = readCsv(path);
    JointTable table;
    int timeColumn = -1;
    std::vector<int> jointColumns;
    for (size_t c = 0; c < csv.header.size(); ++c) {
        const std::string& name = csv.header[c];
        if (name.empty()) throw InputError(path, csv.headerLine, "column " + std::to_string(c + 1), "empty column name");
        if (name == "time") timeColumn = static_cast<int>(c);
        else if (name == "index" || name == "sample") continue;
        else {
            jointColumns.push_back(static_cast<int>(c));
            table.jointNames.push_back(name);
        }
    }
    if (jointColumns.empty()) throw InputError(path, csv.headerLine, "header", "no joint columns");
    if (csv.rows.empty()) throw InputError(path, csv.headerLine, "", "no samples after the header");
    table.samples.resize(static_cast<Eigen::Index>(csv.rows.size()), static_cast<Eigen::Index>(jointColumns.size()));
    for (size_t r = 0; r < csv.rows.size(); ++r) {
        for (size_t j = 0; j < jointColumns.size(); ++j)
            table.samples(Eigen::Index(r), Eigen::Index(j)) = csv.number(r, jointColumns[j]);
        if (timeColumn >= 0) {
            const double t = csv.number(r, timeColumn);
            if (!table.times.empty() && t < table.times.back()) throw InputError(path, csv.lines[r], "time", "goes backwards");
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
    if (timed) out << "time";
    for (size_t j = 0; j < table.jointNames.size(); ++j) out << (timed || j ? "," : "") << table.jointNames[j];
    out << '\n';
    for (Eigen::Index r = 0; r < table.samples.rows(); ++r) {
        if (timed) out << table.times[r];
        for (Eigen::Index j = 0; j < table.samples.cols(); ++j) out << (timed || j ? "," : "") << table.samples(r, j);
        out << '\n';
    }
    writeFileAtomically(path, out.str());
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
