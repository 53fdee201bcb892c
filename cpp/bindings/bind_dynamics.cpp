#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"

namespace py = pybind11;

namespace floatdock::bindings {

void bind_dynamics(py::module_& m) { (void)m; }

}  // namespace floatdock::bindings
