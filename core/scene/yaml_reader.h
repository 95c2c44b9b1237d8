#pragma once

#include "core/common/input_limits.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace sinergia::scene {

/// Loads a YAML file: special files and files over `maxBytes` are refused before reading;
/// keys must be plain text and unique per map, nesting within limits::kMaxNestingDepth.
/// @throws InputError naming the file (and the line of a syntax error or a repeated key).
YAML::Node loadYamlFile(const std::string& path, std::uintmax_t maxBytes = limits::kMaxYamlBytes);

/// A number as text for messages (1e+06, 0.0001).
std::string formatLimit(double value);

/// Typed access to a YAML document that turns every problem into an InputError naming the
/// file, the 1-based line and the dotted field path ("robots[1].base.position").
class YamlReader {
public:
    explicit YamlReader(std::string file) : m_file(std::move(file)) {}

    const std::string& file() const { return m_file; }

    /// The child `key` of a map; throws when it is missing.
    YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& path) const;
    /// Throws when the map has a key that is not in `known`.
    void rejectUnknownKeys(const YAML::Node& map, const std::vector<std::string>& known,
                           const std::string& path) const;

    double number(const YAML::Node& node, const std::string& path) const;
    /// A finite number in [minimum, maximum].
    double number(const YAML::Node& node, const std::string& path, double minimum, double maximum) const;
    /// A whole number in [minimum, maximum] (3 and 3.0 are, 1.7 is not).
    long long integer(const YAML::Node& node, const std::string& path, long long minimum, long long maximum) const;
    /// A scalar as text, valid UTF-8.
    std::string text(const YAML::Node& node, const std::string& path) const;
    /// A non-empty text of at most 256 bytes (names of bodies, tasks, configurations).
    std::string name(const YAML::Node& node, const std::string& path) const;
    bool boolean(const YAML::Node& node, const std::string& path) const;
    /// A sequence of numbers, of exactly `size` entries when size >= 0.
    std::vector<double> numbers(const YAML::Node& node, const std::string& path, int size = -1) const;
    Eigen::Vector3d vector3(const YAML::Node& node, const std::string& path) const;
    /// Three numbers, each in [minimum, maximum].
    Eigen::Vector3d vector3(const YAML::Node& node, const std::string& path, double minimum, double maximum) const;
    /// A pose map: `position` [m] and at most one of `rpy` [rad], `axis_angle` [x,y,z,rad],
    /// `quaternion` [w,x,y,z].
    Eigen::Isometry3d pose(const YAML::Node& node, const std::string& path) const;

    [[noreturn]] void fail(const YAML::Node& node, const std::string& path, const std::string& message) const;

private:
    std::string m_file;
};

}  // namespace sinergia::scene
