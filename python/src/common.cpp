// python/src/common.cpp: the array checks of the binding layer.
#include "common.hpp"

namespace cohesive_python {

namespace {

std::string type_of(py::handle obj) { return Py_TYPE(obj.ptr())->tp_name; }

py::array as_float64(py::handle obj, const std::string& function, const char* name) {
  if (!py::isinstance<py::array>(obj))
    throw py::type_error(function + ": " + name + " must be a numpy array of dtype float64, got " +
                         type_of(obj));
  auto a = py::reinterpret_borrow<py::array>(obj);
  const py::dtype dt = a.dtype();
  if (dt.kind() != 'f' || dt.itemsize() != 8 || !dt.attr("isnative").cast<bool>())
    throw py::type_error(function + ": " + name + " must have dtype float64, got " +
                         std::string(py::str(dt.attr("name"))) +
                         " (no implicit conversion: use numpy.asarray(x, dtype=numpy.float64))");
  if (!(a.flags() & py::array::c_style))
    throw py::value_error(function + ": " + name +
                          " must be C-contiguous (use numpy.ascontiguousarray)");
  return a;
}

}  // namespace

array_view float64_array(py::handle obj, const std::string& function, const char* name,
                         bool writable) {
  py::array a = as_float64(obj, function, name);
  if (a.ndim() != 1)
    throw py::value_error(function + ": " + name + " must be one-dimensional, got " +
                          std::to_string(a.ndim()) + " dimensions");
  if (writable && !a.writeable())
    throw py::value_error(function + ": " + name + " must be writable (it is updated in place)");
  array_view v;
  v.data = static_cast<double*>(const_cast<void*>(a.data()));
  v.size = static_cast<std::size_t>(a.shape(0));
  return v;
}

array_view float64_rows(py::handle obj, const std::string& function, const char* name,
                        std::size_t columns) {
  py::array a = as_float64(obj, function, name);
  if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(1)) != columns)
    throw py::value_error(function + ": " + name + " must have shape (n, " +
                          std::to_string(columns) + "), got " +
                          std::string(py::str(a.attr("shape"))));
  array_view v;
  v.data = static_cast<double*>(const_cast<void*>(a.data()));
  v.size = static_cast<std::size_t>(a.shape(0));
  return v;
}

void require_same_size(const std::string& function, const char* name, const array_view& a,
                       const char* first_name, const array_view& first) {
  if (a.size != first.size)
    throw py::value_error(function + ": " + name + " has " + std::to_string(a.size) +
                          " elements but " + first_name + " has " + std::to_string(first.size) +
                          " (all arrays must have the same length)");
}

bool is_number(py::handle obj) {
  if (py::isinstance<py::array>(obj)) return false;
  if (py::isinstance<py::bool_>(obj)) return false;
  return py::isinstance<py::float_>(obj) || py::isinstance<py::int_>(obj) ||
         PyFloat_Check(obj.ptr()) || PyNumber_Check(obj.ptr()) == 1;
}

py::array_t<double> new_array(std::size_t n) {
  return py::array_t<double>(static_cast<py::ssize_t>(n));
}

}  // namespace cohesive_python
