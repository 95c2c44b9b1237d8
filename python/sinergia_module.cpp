// The `sinergia` Python module: core's scenes, collisions, planning and synergies on numpy arrays.

#include "core/common/error.h"
#include "core/common/version.h"
#include "python/py_scene.h"

#include <pybind11/pybind11.h>

namespace py = pybind11;

PYBIND11_MODULE(sinergia, m)
{
    m.doc() = "Sinergia: human-like motion planning from synergies (the C++ core, numpy arrays in and out).";
    m.attr("__version__") = sinergia::kVersion;

    // core's InputError as sinergia.InputError (a ValueError) with its file, line and field
    static py::exception<sinergia::InputError> inputError(m, "InputError", PyExc_ValueError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const sinergia::InputError& e) {
            // a message, file or field may hold bytes that are not UTF-8 (a file name, a Latin-1
            // key): escaped, so that the error itself arrives
            auto text = [](const std::string& bytes) {
                return py::reinterpret_steal<py::object>(PyUnicode_DecodeUTF8(bytes.data(), py::ssize_t(bytes.size()), "backslashreplace"));
            };
            py::object error = py::reinterpret_borrow<py::object>(inputError)(text(e.what()));
            error.attr("file") = text(e.file());
            error.attr("line") = e.line();
            error.attr("field") = text(e.field());
            PyErr_SetObject(inputError.ptr(), error.ptr());
        }
    });

    auto scene = sinergia::python::bindScene(m);
    sinergia::python::bindSynergy(m);
    sinergia::python::bindExperiments(m, scene);
}
