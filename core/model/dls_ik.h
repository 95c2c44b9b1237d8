#pragma once

#include "core/model/robot_model.h"

#include <Eigen/Geometry>

namespace sinergia::model {

struct DlsIkOptions {
    int maxIterations = 300;
    double damping = 0.05;                ///< lambda of (J J^T + lambda^2 I)
    double positionTolerance = 1e-5;      ///< [m]
    double orientationTolerance = 1e-4;   ///< [rad]
    double maxStep = 0.2;                 ///< largest joint change per iteration [rad or m]
};

struct DlsIkResult {
    bool converged = false;
    Eigen::VectorXd q;          ///< the whole robot configuration, within limits
    int iterations = 0;
    double positionError = 0.0;     ///< [m]
    double orientationError = 0.0;  ///< [rad]
};

/// Damped-least-squares inverse kinematics for any chain: moves the joints between the
/// root and `tipLink` (other joints keep their values from `start`) until world <- tip
/// equals `target`. Joints are clamped to their limits at every step.
DlsIkResult solveDlsIk(const RobotModel& model, const Eigen::Isometry3d& base, int tipLink,
                       const Eigen::Isometry3d& target, const Eigen::VectorXd& start,
                       const DlsIkOptions& options = {});

}  // namespace sinergia::model
