#include "python/py_convert.h"

#include "core/common/error.h"
#include "core/scene/scene.h"

#include <cmath>
#include <cstring>

namespace sinergia::python {

RowArray configurationRows(const py::handle& value, int dof, const std::string& field)
{
    RowArray array = RowArray::ensure(value);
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
    const RowArray array = configurationRows(value, scene.dofCount(), field);
    if (array.ndim() != 1) throw InputError("", 0, field, "expected one configuration, got " + std::to_string(array.shape(0)));
    return Eigen::Map<const Eigen::VectorXd>(array.data(), scene.dofCount());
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
