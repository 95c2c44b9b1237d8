#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <functional>
#include <string>
#include <vector>

namespace sinergia::cli {

/// Exit codes of every subcommand.
inline constexpr int kExitSuccess = 0;   ///< done, and the answer is "yes" (found, valid)
inline constexpr int kExitFailed = 1;    ///< ran, but failed: no path, invalid, in collision
inline constexpr int kExitBadInput = 2;  ///< bad arguments or files; nothing was done

/// Prints one JSON object on stdout, newline-terminated.
void printJson(const nlohmann::json& json);

nlohmann::json toJson(const Eigen::VectorXd& v);

/// A JSON number, or null when not finite (JSON has no infinities).
nlohmann::json finiteOrNull(double value);

/// `v` in fixed notation with `precision` decimals, for the reports' tables.
std::string fixed(double v, int precision);

/// Progress of a long loop on stderr (stdout keeps the JSON answer): once the work has lasted a
/// second, "\r<what> done/total" at most four times a second, and a newline at the end. Quick
/// work prints nothing.
std::function<void(int done, int total)> stderrProgress(std::string what);

}  // namespace sinergia::cli
