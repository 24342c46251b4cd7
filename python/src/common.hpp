// python/src/common.hpp: what the binding sources share: the argument checks of the array
// interface (float64, one-dimensional, C-contiguous, equal lengths; no silent casts) and the
// laws' registration entry points.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstring>
#include <string>

namespace cohesive_python {

namespace py = pybind11;

/// A checked float64 array argument: its data and its length (rows for a 2-D array).
struct array_view {
  double* data = nullptr;
  std::size_t size = 0;
};

/// `obj` as a one-dimensional, C-contiguous, native float64 array, else TypeError (not an array,
/// another dtype) or ValueError (shape, layout, read-only where `writable`), naming `function`
/// and `name`.
array_view float64_array(py::handle obj, const std::string& function, const char* name,
                         bool writable = false);

/// `obj` as a C-contiguous float64 array of shape (n, columns); size is n.
array_view float64_rows(py::handle obj, const std::string& function, const char* name,
                        std::size_t columns);

/// ValueError unless `a` has as many elements as `first` (named `first_name`).
void require_same_size(const std::string& function, const char* name, const array_view& a,
                       const char* first_name, const array_view& first);

/// True for a Python (or numpy) real number that is not an array.
bool is_number(py::handle obj);

/// A new float64 array of n elements.
py::array_t<double> new_array(std::size_t n);

void bind_laws(py::module_& m);
void bind_adhesive(py::module_& m);
void bind_analysis(py::module_& m);

}  // namespace cohesive_python
