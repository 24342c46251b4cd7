// python/src/module.cpp: the extension module cohesive._cohesive and its exceptions:
// cohesive::invalid_parameter becomes cohesive.InvalidParameter (a ValueError) with the message
// intact and the attributes field, value and rule; cohesive::collision_error becomes
// cohesive.CollisionError (a RuntimeError).
#include <cohesive/collision_types.hpp>
#include <cohesive/config.hpp>
#include <cohesive/errors.hpp>

#include "common.hpp"

namespace {

// Owned by the module for the life of the interpreter (never released).
PyObject* invalid_parameter_type = nullptr;
PyObject* collision_error_type = nullptr;

}  // namespace

PYBIND11_MODULE(_cohesive, m) {
  namespace py = pybind11;
  m.doc() = "cohesive: contact laws for cohesive granular media (the C++ library's bindings)";
  invalid_parameter_type = PyErr_NewExceptionWithDoc(
      "cohesive.InvalidParameter",
      "A parameter outside its domain (a ValueError). The message names the law or function, "
      "the field, the value and the rule; the attributes field, value and rule hold them.",
      PyExc_ValueError, nullptr);
  collision_error_type = PyErr_NewExceptionWithDoc(
      "cohesive.CollisionError", "A collision integration that failed (a RuntimeError).",
      PyExc_RuntimeError, nullptr);
  if (!invalid_parameter_type || !collision_error_type) throw py::error_already_set();
  m.attr("InvalidParameter") = py::handle(invalid_parameter_type);
  m.attr("CollisionError") = py::handle(collision_error_type);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const cohesive::invalid_parameter& e) {
      py::object type = py::reinterpret_borrow<py::object>(invalid_parameter_type);
      py::object error = type(e.what());
      error.attr("field") = py::str(e.field() ? e.field() : "");
      error.attr("value") = py::float_(static_cast<double>(e.value()));
      error.attr("rule") = py::str(e.rule() ? e.rule() : "");
      PyErr_SetObject(invalid_parameter_type, error.ptr());
    } catch (const cohesive::collision_error& e) {
      PyErr_SetString(collision_error_type, e.what());
    }
  });
  m.attr("__version__") = COHESIVE_VERSION_STRING;
  cohesive_python::bind_laws(m);
  cohesive_python::bind_adhesive(m);
  cohesive_python::bind_analysis(m);
}
