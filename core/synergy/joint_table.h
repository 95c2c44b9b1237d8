#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sinergia::synergy {

/// Samples of named joints: a joint-space recording. Rows are samples, columns joints.
struct JointTable {
    std::vector<std::string> jointNames;
    std::vector<double> times;   ///< [s], empty when the file had no `time` column
    Eigen::MatrixXd samples;     ///< rows() samples x jointNames.size() [rad or m]
};

/// Reads a joint-space CSV: a header of names, an optional `time` column (any position),
/// every other column a joint. Other non-joint columns named `index` or `sample` are skipped.
/// @throws InputError naming the file and 1-based line: ragged rows, a value that is not a
///         finite number, no joint columns, no rows, a time that goes backwards.
JointTable readJointCsv(const std::string& path);

/// Writes `time` (when present) then the joints; full precision; atomic.
void writeJointCsv(const std::string& path, const JointTable& table);

/// FNV-1a hash of the names and samples, as 16 hex digits: identifies the data a basis came from.
std::string hashTable(const JointTable& table);

}  // namespace sinergia::synergy
