#pragma once

// Limits and paths for the trajectory tests (timing by trapezoids and time-optimal).

#include "core/planning/joint_path.h"
#include "core/trajectory/trajectory.h"

#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>

namespace sinergia::test {

/// n joints in [-pi, pi], velocity limits 1..2 rad/s, acceleration limits 3..1.5 rad/s^2.
inline trajectory::JointLimits jointLimits(int n)
{
    trajectory::JointLimits l;
    l.lower = Eigen::VectorXd::Constant(n, -M_PI);
    l.upper = Eigen::VectorXd::Constant(n, M_PI);
    l.velocity = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
    l.acceleration = Eigen::VectorXd::LinSpaced(n, 3.0, 1.5);
    return l;
}

/// A path through `rows`, joints named robot/j0, robot/j1, ...
inline planning::JointPath jointPath(const std::vector<std::vector<double>>& rows, const std::string& robot = "arm")
{
    planning::JointPath p;
    for (size_t j = 0; j < rows.front().size(); ++j) p.jointNames.push_back(robot + "/j" + std::to_string(j));
    for (const auto& r : rows) p.waypoints.push_back(Eigen::Map<const Eigen::VectorXd>(r.data(), Eigen::Index(r.size())));
    return p;
}

}  // namespace sinergia::test
