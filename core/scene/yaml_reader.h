#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace sinergia::scene {

/// Loads a YAML file. @throws InputError naming the file (and the line of a syntax error).
YAML::Node loadYamlFile(const std::string& path);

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
    std::string text(const YAML::Node& node, const std::string& path) const;
    bool boolean(const YAML::Node& node, const std::string& path) const;
    /// A sequence of numbers, of exactly `size` entries when size >= 0.
    std::vector<double> numbers(const YAML::Node& node, const std::string& path, int size = -1) const;
    Eigen::Vector3d vector3(const YAML::Node& node, const std::string& path) const;
    /// A pose map: `position` [m] and at most one of `rpy` [rad], `axis_angle` [x,y,z,rad],
    /// `quaternion` [w,x,y,z].
    Eigen::Isometry3d pose(const YAML::Node& node, const std::string& path) const;

    [[noreturn]] void fail(const YAML::Node& node, const std::string& path, const std::string& message) const;

private:
    std::string m_file;
};

}  // namespace sinergia::scene
