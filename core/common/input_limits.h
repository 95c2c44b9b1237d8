#pragma once

#include <cstdint>
#include <string>

namespace sinergia {

/// The limits that keep every read bounded in time and memory. A file or value past one is
/// bad input: an InputError names the limit. They are documented in README.md ("Robustness").
namespace limits {

// file sizes [bytes], checked before a byte is read
inline constexpr std::uintmax_t kMaxYamlBytes = 8u << 20;       ///< scene, experiment, ROS trajectory YAML
inline constexpr std::uintmax_t kMaxJsonBytes = 64u << 20;      ///< basis, path, likeness, partition, trajectory, session
inline constexpr std::uintmax_t kMaxCsvBytes = 128u << 20;      ///< recordings, joint tables, time tables, trajectories
inline constexpr std::uintmax_t kMaxUrdfBytes = 8u << 20;       ///< URDF
inline constexpr std::uintmax_t kMaxBvhBytes = 32u << 20;       ///< BVH motion capture
inline constexpr std::uintmax_t kMaxMeshBytes = 128u << 20;     ///< STL, COLLADA, OBJ, ...

// structure
inline constexpr int kMaxNestingDepth = 64;          ///< JSON and YAML nesting levels
inline constexpr int kMaxXmlDepth = 64;              ///< URDF element nesting
inline constexpr int kMaxLinks = 1000;               ///< links of one URDF (as many joints)
inline constexpr int kMaxBvhJoints = 5000;           ///< joints of one BVH skeleton
inline constexpr int kMaxJoints = 1000;              ///< joints (columns) of a table, basis, path or scene
inline constexpr long long kMaxCsvCells = 10'000'000;  ///< cells of one CSV file
inline constexpr long long kMaxBvhFrames = 2'000'000;  ///< frames of one BVH
inline constexpr double kMaxBvhFrameTime = 10.0;       ///< [s] BVH frame time
inline constexpr double kMaxRecordingSeconds = 86'400.0;  ///< [s] duration of an imported recording
inline constexpr double kMaxDeviceGap = 1.0;  ///< [s] between two rows of one run of a glove or marker recording
inline constexpr long long kMaxMeshVertices = 10'000'000;  ///< vertices of one mesh

// magnitudes
inline constexpr double kMaxCoordinate = 1e6;         ///< [m] |position|, size, offset; [m, rad] |joint limit|
inline constexpr double kMinSize = 1e-9;              ///< [m] smallest primitive size (radius, side)
inline constexpr double kMinMotionResolution = 1e-4;  ///< [rad] finest motion_resolution (and --resolution)
inline constexpr long long kMaxMotionSteps = 1'000'000;  ///< states checked on one segment; beyond: not free
inline constexpr long long kMaxPathCheckStates = 20'000'000;  ///< states validating one path checks (about a minute)
inline constexpr double kMinTrajectoryPeriod = 1e-4;  ///< [s] smallest sample period of a trajectory (10 kHz)
inline constexpr long long kMaxTrajectorySamples = 20'000'000;  ///< samples of one trajectory read
/// samples x joints of a trajectory an export makes: its rows, their derivatives and the file it
/// writes stay within a few hundred MB (12 joints: 416 666 samples, 55 min at 8 ms)
inline constexpr long long kMaxTrajectoryValues = 5'000'000;

// options of a run (the CLI's and Python's)
inline constexpr double kMinTimeLimit = 1e-3;          ///< [s] a planning time limit
inline constexpr double kMaxTimeLimit = 1e6;           ///< [s]
inline constexpr double kMaxMotionResolution = 10.0;   ///< [rad] coarsest --resolution
inline constexpr int kMaxQueries = 100'000;            ///< task queries sampled or selected; a study's runs
inline constexpr int kMaxThreads = 1'024;
inline constexpr long long kMaxSeed = 4'294'967'295LL;  ///< seeds are 32-bit
inline constexpr long long kMaxSeriesSeed = 2'147'483'647LL;  ///< the first seed of a series of runs (seed + run stays 32-bit)

// experiments and demonstrations
inline constexpr int kMaxOperators = 100;
inline constexpr int kMaxExecutions = 1'000;  ///< operators x executions of one demonstration set
inline constexpr long long kMaxExperimentRuns = 1'000'000;  ///< runs of one experiment (cases x runs)

}  // namespace limits

/// Refuses a path that is not a regular file (a directory, a device such as /dev/zero, a FIFO,
/// a socket) or that is larger than `maxBytes`, before anything is read from it.
/// @throws InputError naming the file and, for size, the limit.
void checkInputFile(const std::string& path, std::uintmax_t maxBytes);

/// Number of states a segment whose largest coordinate change is `largest` is checked at with
/// `resolution`: ceil(largest / resolution) (at least 1), computed without overflow; values
/// above limits::kMaxMotionSteps (or not finite) come back as kMaxMotionSteps + 1, which
/// callers take as "too long to check": not free.
long long motionSteps(double largest, double resolution);

/// True when `text` is valid UTF-8 (JSON can hold it).
bool isValidUtf8(const std::string& text);

/// The deepest element nesting of an XML text, found by a lexical scan that skips comments,
/// CDATA, declarations and quoted attribute values: TinyXML parses recursively, so a deep
/// document must be refused (limits::kMaxXmlDepth) before it sees it.
int xmlNestingDepth(const std::string& text);

/// An XML file's text, after the checks every XML reader makes before its (recursive) parser
/// sees it: a regular file of at most `maxBytes`, nesting within limits::kMaxXmlDepth, UTF-8.
/// @throws InputError naming the file.
std::string readXmlText(const std::string& path, std::uintmax_t maxBytes);

/// @throws InputError naming file, line and field when `text` is not valid UTF-8.
void requireUtf8(const std::string& text, const std::string& file, int line, const std::string& field);

/// A finite number within +-limit? (NaN and infinities are not.)
inline bool finiteWithin(double value, double limit) { return value >= -limit && value <= limit; }

}  // namespace sinergia
