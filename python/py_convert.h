#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sinergia::scene {
class Scene;
}
namespace sinergia::synergy {
struct HumanLikeness;
}

namespace sinergia::python {

namespace py = pybind11;

/// A C-contiguous float64 view of any array-like (copied only when it is not one already).
using RowArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// Configurations as rows: an (n, dof) array, or one (dof,) vector as one row.
/// @throws InputError naming `field` for other shapes or non-finite values.
RowArray configurationRows(const py::handle& value, int dof, const std::string& field);

/// One configuration: a name or comma-separated values as the scene parses them, or `dof` numbers.
/// @throws InputError naming `field` otherwise.
Eigen::VectorXd configurationArg(const scene::Scene& scene, const py::handle& value, const std::string& field);

/// Rows (each of the same size) as an (n, cols) array.
py::array_t<double> rowsToArray(const std::vector<Eigen::VectorXd>& rows, Eigen::Index cols);

/// Q_P as a dict: index, length, zero_length_steps, segments ((k, 3): segment, length, eta).
py::dict humanLikenessDict(const synergy::HumanLikeness& h);

/// A JSON value as Python objects (dicts, lists, numbers, strings, None).
py::object jsonToPython(const nlohmann::json& json);

}  // namespace sinergia::python
