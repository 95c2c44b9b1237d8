#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace sinergia::planning {

/// A geometric path in a scene's joint space: waypoints joined by straight segments.
struct JointPath {
    std::vector<std::string> jointNames;
    std::vector<Eigen::VectorXd> waypoints;  ///< each of size jointNames.size() [rad or m]

    bool empty() const { return waypoints.empty(); }
    /// Sum over segments of the absolute joint displacements [rad] (the seeds' solution length).
    double lengthL1() const;
    /// The configurations a check of its segments at `resolution` takes: the sum of their steps
    /// (largest coordinate change over the resolution, rounded up), as the motion validators
    /// count them. A planner that checks every segment of the path it returns spends at least
    /// this; no path between two configurations takes fewer than their straight segment.
    std::uint64_t checkedStates(double resolution) const;
};

}  // namespace sinergia::planning
