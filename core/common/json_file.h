#pragma once

#include "core/common/input_limits.h"
#include "core/common/statistics.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sinergia {

/// Parses JSON text read from `path` (named in errors): nesting deeper than
/// limits::kMaxNestingDepth, syntax errors (with their line), numbers that overflow (1e400)
/// and invalid UTF-8 are InputErrors, never a library exception.
nlohmann::json parseJsonText(const std::string& text, const std::string& path);

/// A case's figure as the studies' summary.json write it: `median_<key>` and `mean_<key>`, scaled.
void putSpread(nlohmann::json& object, const std::string& key, const Spread& spread, double scale = 1.0);

/// Reads and parses a JSON file (special files and files over `maxBytes` refused first).
/// @throws InputError naming the file when it cannot be read or parsed.
nlohmann::json readJsonFile(const std::string& path, std::uintmax_t maxBytes = limits::kMaxJsonBytes);

/// Typed access to a parsed JSON document that turns every wrong type, missing field or bad
/// number into an InputError naming the file and the field path ("cells[3].mean").
class JsonFields {
public:
    explicit JsonFields(std::string file) : m_file(std::move(file)) {}
    const std::string& file() const { return m_file; }

    /// The member `key` of an object; throws when the node is not an object or lacks it.
    const nlohmann::json& require(const nlohmann::json& object, const std::string& key, const std::string& path) const;
    /// A finite number (integers included).
    double number(const nlohmann::json& node, const std::string& field) const;
    /// A whole number in [minimum, maximum] (2.0 is one, 2.5 is not).
    long long integer(const nlohmann::json& node, const std::string& field, long long minimum, long long maximum) const;
    std::string text(const nlohmann::json& node, const std::string& field) const;
    bool boolean(const nlohmann::json& node, const std::string& field) const;
    /// An array of at most `maxSize` entries.
    const nlohmann::json& array(const nlohmann::json& node, const std::string& field, size_t maxSize) const;
    /// An array of exactly `size` finite numbers.
    Eigen::VectorXd vector(const nlohmann::json& node, const std::string& field, size_t size) const;
    /// An array of text, each valid, non-empty and (when `unique`) different from the others.
    std::vector<std::string> names(const nlohmann::json& node, const std::string& field, size_t maxSize,
                                   bool unique = true) const;

    [[noreturn]] void fail(const std::string& field, const std::string& message) const;

private:
    std::string m_file;
};

/// JSON text of `json` that never throws on invalid UTF-8 (bytes that are not UTF-8 are
/// replaced by U+FFFD): for files and output whose loss would cost finished work.
std::string dumpJson(const nlohmann::json& json, int indent = -1);

}  // namespace sinergia
