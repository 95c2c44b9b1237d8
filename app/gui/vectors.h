#pragma once

// Joint vectors between the core (Eigen) and the widgets (std::vector, no Eigen in their headers).

#include <Eigen/Core>

#include <vector>

namespace sinergia::app {

inline std::vector<double> toStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

inline Eigen::VectorXd toEigen(const std::vector<double>& v)
{
    return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
}

}  // namespace sinergia::app
