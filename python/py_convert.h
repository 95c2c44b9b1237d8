#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include "core/common/stop_token.h"

#include <Eigen/Core>
#include <chrono>
#include <future>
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

/// `value` as a RowArray when it holds real numbers (numpy integers or floats); null when it is
/// no array at all. @throws InputError naming `field` for complex, boolean, text or object
/// arrays, which numpy would silently turn into floats (dropping an imaginary part).
RowArray realArray(const py::handle& value, const std::string& field);

/// Configurations as rows: an (n, dof) array, or one (dof,) vector as one row.
/// @throws InputError naming `field` for other shapes or non-finite values.
RowArray configurationRows(const py::handle& value, int dof, const std::string& field);

/// One configuration: a name or comma-separated values as the scene parses them, or `dof` numbers.
/// @throws InputError naming `field` otherwise.
Eigen::VectorXd configurationArg(const scene::Scene& scene, const py::handle& value, const std::string& field);

/// A number argument within [lo, hi] (NaN is not).
/// @throws InputError naming `field`.
double numberArg(double value, double lo, double hi, const std::string& field);

/// A whole-number argument (a Python int) within [lo, hi].
/// @throws InputError naming `field` for another type or a value outside.
long long integerArg(const py::handle& value, long long lo, long long hi, const std::string& field);

/// A TypeError naming `field`, what it expects and the Python type it got.
py::type_error typeError(const std::string& field, const std::string& expected, const py::handle& got);

/// A text argument. @throws a TypeError naming `field` for another type.
std::string textArg(const py::handle& value, const std::string& field);

/// A real number: a Python or numpy int or float, not a bool, text or a complex number.
/// @throws TypeError naming `field` for another type, InputError for one no double holds.
double realArg(const py::handle& value, const std::string& field);

/// A flag: True or False (numpy's too), not None or a number. @throws TypeError naming `field`.
bool flagArg(const py::handle& value, const std::string& field);

/// A file name: text or any os.PathLike (pathlib.Path). @throws TypeError naming `field` otherwise.
std::string pathArg(const py::handle& value, const std::string& field);

/// `value` as a bound C++ object of type T (`typeName` as Python spells it).
/// @throws a TypeError naming `field` and the type given, instead of pybind11's bare cast error.
template <class T>
const T& objectArg(const py::handle& value, const char* typeName, const std::string& field)
{
    if (!py::isinstance<T>(value)) throw typeError(field, std::string("a ") + typeName, value);
    return value.cast<const T&>();
}

/// A finite vector of exactly `size` values. @throws InputError naming `field`.
Eigen::VectorXd vectorArg(const py::handle& value, Eigen::Index size, const std::string& field);

/// Runs `work(stop)` on a worker thread with the GIL released, while the calling thread looks
/// for Python signals every 50 ms: on Ctrl-C (KeyboardInterrupt) the work is asked to stop
/// through `stop`, waited for, and the signal's exception is raised. The work must not call Python.
template <class F>
auto runInterruptible(F&& work) -> decltype(work(StopToken{}));

/// Rows (each of the same size) as an (n, cols) array.
py::array_t<double> rowsToArray(const std::vector<Eigen::VectorXd>& rows, Eigen::Index cols);

/// Q_P as a dict: index, length, zero_length_steps, segments ((k, 3): segment, length, eta).
py::dict humanLikenessDict(const synergy::HumanLikeness& h);

/// A JSON value as Python objects (dicts, lists, numbers, strings, None).
py::object jsonToPython(const nlohmann::json& json);

template <class F>
auto runInterruptible(F&& work) -> decltype(work(StopToken{}))
{
    StopSource source;
    const StopToken token = source.token();
    auto done = std::async(std::launch::async, [&work, token] { return work(token); });
    for (;;) {
        std::future_status status;
        {
            py::gil_scoped_release release;
            status = done.wait_for(std::chrono::milliseconds(50));
        }
        if (status == std::future_status::ready) return done.get();
        if (PyErr_CheckSignals() != 0) {
            source.requestStop();
            {
                py::gil_scoped_release release;
                done.wait();
            }
            throw py::error_already_set();
        }
    }
}

}  // namespace sinergia::python
