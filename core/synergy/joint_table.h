#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sinergia::synergy {

/// Where a sample of a joint table comes from: the operator, the execution, and the run, a
/// continuous stretch of that execution (the mapping splits an execution where an arm cannot
/// follow it continuously; see demos::mapRecording). Statistics over consecutive samples
/// (velocities, smoothing, steps) never cross from one run to another.
struct RunId {
    int operatorId = 0;
    int execution = 0;
    int run = 0;
    bool operator==(const RunId& o) const { return operatorId == o.operatorId && execution == o.execution && run == o.run; }
    bool operator!=(const RunId& o) const { return !(*this == o); }
};

/// Samples of named joints: a joint-space recording. Rows are samples, columns joints.
struct JointTable {
    std::vector<std::string> jointNames;
    std::vector<double> times;   ///< [s], empty when the file had no `time` column
    std::vector<RunId> runs;     ///< one per row; empty when the file had no run columns
    Eigen::MatrixXd samples;     ///< rows() samples x jointNames.size() [rad or m]
};

/// Rows [begin, end) of one run.
struct RowRange {
    Eigen::Index begin = 0;
    Eigen::Index end = 0;
    Eigen::Index size() const { return end - begin; }
};

/// A time step longer than this many sample periods ends a run (samples were left out there).
constexpr double kRunGapPeriods = 3.0;

/// The table's sample period [s]: the median of its positive time steps; 0 without a time column.
double samplePeriod(const JointTable& table);

/// The runs of a table, in row order: a new run starts where the run identity changes, where
/// the time does not increase (it restarts: a new execution in a table without run columns),
/// or where it jumps by more than kRunGapPeriods sample periods. A table with neither column is
/// one run.
std::vector<RowRange> tableRuns(const JointTable& table);

/// The largest change of any joint between consecutive samples of one run [rad or m].
double largestStepWithinRuns(const JointTable& table);

/// Reads a joint-space CSV: a header of names, an optional `time` column, optional run columns
/// `operator`, `execution` and `run` (integers; any subset, missing ones are 0), every other
/// column a joint (columns named `index` or `sample` are skipped), in any order. Tables written
/// before run columns existed still load: their runs come from the time column.
/// @throws InputError naming the file and 1-based line: ragged rows, a value that is not a
///         finite number, a run column that is not an integer, no joint columns, no rows, a
///         time that goes backwards within one run.
JointTable readJointCsv(const std::string& path);

/// Writes `time` (when present), the run columns (when present), then the joints; full
/// precision; atomic.
void writeJointCsv(const std::string& path, const JointTable& table);

/// The rows of `range` as a table of their own (names, times and run identity kept).
JointTable tableRows(const JointTable& table, const RowRange& range);

/// FNV-1a hash of the names and samples, as 16 hex digits: identifies the data a basis came from.
std::string hashTable(const JointTable& table);

}  // namespace sinergia::synergy
