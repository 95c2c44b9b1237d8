#pragma once

#include <Eigen/Core>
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
};

}  // namespace sinergia::planning
