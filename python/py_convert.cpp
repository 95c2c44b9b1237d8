#include "python/py_convert.h"

#include "core/common/error.h"
#include "core/scene/scene.h"

#include <cmath>
#include <cstring>
#include <sstream>

namespace sinergia::python {

double realArg(const py::handle& value, const std::string& field)
{
    if (py::isinstance<py::bool_>(value) || py::isinstance<py::str>(value) || PyComplex_Check(value.ptr()) || !PyNumber_Check(value.ptr()))
        throw typeError(field, "a number", value);
    const double v = PyFloat_AsDouble(value.ptr());
    if (v == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        throw InputError("", 0, field, "is not a number a double holds");
    }
    return v;
}

bool flagArg(const py::handle& value, const std::string& field)
{
    if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
    const std::string type = py::str(py::type::of(value).attr("__name__"));
    if (type == "bool_" || type == "bool") return PyObject_IsTrue(value.ptr()) == 1;  // numpy's bool
    throw typeError(field, "True or False", value);
}

std::string pathArg(const py::handle& value, const std::string& field)
{
    PyObject* name = PyOS_FSPath(value.ptr());
    if (!name) {
        PyErr_Clear();
        throw typeError(field, "a file name (str or os.PathLike)", value);
    }
    const py::object owned = py::reinterpret_steal<py::object>(name);
    if (!py::isinstance<py::str>(owned)) throw typeError(field, "a file name as text", value);
    return owned.cast<std::string>();
}

RowArray realArray(const py::handle& value, const std::string& field)
{
    if (const py::array probe = py::array::ensure(value)) {
        const char kind = probe.dtype().kind();
        if (kind != 'f' && kind != 'i' && kind != 'u')
            throw InputError("", 0, field, "expected real numbers, got an array of " + std::string(py::str(probe.dtype())));
    }
    return RowArray::ensure(value);
}

RowArray configurationRows(const py::handle& value, int dof, const std::string& field)
{
    RowArray array = realArray(value, field);
    if (!array) throw InputError("", 0, field, "expected an array of joint values");
    const bool row = array.ndim() == 1 && array.shape(0) == dof;
    const bool rows = array.ndim() == 2 && array.shape(1) == dof;
    if (!row && !rows)
        throw InputError("", 0, field, "expected shape (" + std::to_string(dof) + ",) or (n, " + std::to_string(dof) + ")");
    const double* data = array.data();
    for (py::ssize_t i = 0; i < array.size(); ++i)
        if (!std::isfinite(data[i])) throw InputError("", 0, field, "joint values must be finite");
    return array;
}

Eigen::VectorXd configurationArg(const scene::Scene& scene, const py::handle& value, const std::string& field)
{
    if (py::isinstance<py::str>(value)) return scene.parseConfiguration(value.cast<std::string>(), field);
    return vectorArg(value, scene.dofCount(), field);
}

Eigen::VectorXd vectorArg(const py::handle& value, Eigen::Index size, const std::string& field)
{
    const RowArray array = realArray(value, field);
    if (!array) throw InputError("", 0, field, "expected an array of " + std::to_string(size) + " values");
    if (array.ndim() != 1 || array.shape(0) != size) {
        std::string shape;
        for (py::ssize_t d = 0; d < array.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(array.shape(d));
        throw InputError("", 0, field, "expected shape (" + std::to_string(size) + ",), got (" + shape + (array.ndim() == 1 ? ",)" : ")"));
    }
    const Eigen::Map<const Eigen::VectorXd> v(array.data(), size);
    if (!v.allFinite()) throw InputError("", 0, field, "values must be finite");
    return v;
}

double numberArg(double value, double lo, double hi, const std::string& field)
{
    if (!(value >= lo && value <= hi)) {
        std::ostringstream text;
        text << "must be in [" << lo << ", " << hi << "], got " << value;
        throw InputError("", 0, field, text.str());
    }
    return value;
}

long long integerArg(const py::handle& value, long long lo, long long hi, const std::string& field)
{
    // a Python int or anything that is one (numpy's integers: __index__), not a bool
    if (py::isinstance<py::bool_>(value) || !PyIndex_Check(value.ptr()))
        throw InputError("", 0, field, "expected a whole number, got " + std::string(py::str(py::type::of(value).attr("__name__"))));
    PyObject* index = PyNumber_Index(value.ptr());
    if (!index) throw py::error_already_set();
    // compared as Python ints: no overflow for any size
    const py::int_ number = py::reinterpret_steal<py::int_>(index);
    if (number < py::int_(lo) || number > py::int_(hi))
        throw InputError("", 0, field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::string(py::str(value)));
    return number.cast<long long>();
}

py::type_error typeError(const std::string& field, const std::string& expected, const py::handle& got)
{
    return py::type_error("'" + field + "': expected " + expected + ", got " + std::string(py::str(py::type::of(got).attr("__name__"))));
}

std::string textArg(const py::handle& value, const std::string& field)
{
    if (!py::isinstance<py::str>(value)) throw typeError(field, "text", value);
    return value.cast<std::string>();
}

py::array_t<double> rowsToArray(const std::vector<Eigen::VectorXd>& rows, Eigen::Index cols)
{
    py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(cols)});
    double* data = out.mutable_data();
    for (const auto& r : rows) {
        std::memcpy(data, r.data(), sizeof(double) * static_cast<size_t>(cols));
        data += cols;
    }
    return out;
}

py::object jsonToPython(const nlohmann::json& json)
{
    switch (json.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(json.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(json.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(json.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(json.get<double>());
    case nlohmann::json::value_t::string: return py::str(json.get<std::string>());
    case nlohmann::json::value_t::array: {
        py::list list;
        for (const auto& item : json) list.append(jsonToPython(item));
        return std::move(list);
    }
    case nlohmann::json::value_t::object: {
        py::dict dict;
        for (const auto& [key, item] : json.items()) dict[py::str(key)] = jsonToPython(item);
        return std::move(dict);
    }
    default: return py::none();
    }
}

}  // namespace sinergia::python
