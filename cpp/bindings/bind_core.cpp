#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>

#include "bindings.hpp"
#include "floatdock/core/environment.hpp"
#include "floatdock/core/errors.hpp"
#include "floatdock/core/rotation.hpp"

namespace py = pybind11;

namespace floatdock::bindings {

namespace {

// The Python classes of InputError and MeshError (module-lifetime references).
PyObject* input_error_type = nullptr;
PyObject* mesh_error_type = nullptr;

// Sets a Python exception from an engine message. A message may quote bytes of a user's file
// that are not UTF-8 (a binary mesh header): they become \xNN escapes instead of a
// UnicodeDecodeError that would hide the message.
void set_error(PyObject* type, const char* what) {
  PyObject* message = PyUnicode_DecodeUTF8(what, static_cast<Py_ssize_t>(std::strlen(what)),
                                           "backslashreplace");
  if (message == nullptr) {  // out of memory: keep pybind11's behaviour
    PyErr_SetString(type, what);
    return;
  }
  PyErr_SetObject(type, message);
  Py_DECREF(message);
}

}  // namespace

void bind_core(py::module_& m) {
  // Exceptions: InputError → floatdock.InputError(ValueError), MeshError → its subclass,
  // FileNotFound → FileNotFoundError; each message decoded with \xNN for non-UTF-8 bytes.
  // Translators registered later are tried first.
  auto& input_error = py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  input_error.doc() = "Bad input: the message names the field, the value and what was expected.";
  auto& mesh_error = py::register_exception<MeshError>(m, "MeshError", input_error.ptr());
  mesh_error.doc() = "A mesh that is not closed, manifold, outward-oriented and free of "
                     "self-intersections, or a mesh file that cannot be parsed.";
  input_error_type = input_error.ptr();
  mesh_error_type = mesh_error.ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FileNotFound& e) {
      set_error(PyExc_FileNotFoundError, e.what());
    } catch (const MeshError& e) {
      set_error(mesh_error_type, e.what());
    } catch (const InputError& e) {
      set_error(input_error_type, e.what());
    }
  });

  py::class_<core::Environment>(m, "Environment",
                                "Water density, gravity and water depth (SI units). The calm "
                                "water surface is z = 0, the seabed z = -water_depth.")
      .def(py::init([](double rho, double g, double water_depth) {
             core::Environment env{rho, g, water_depth};
             env.validate();
             return env;
           }),
           py::kw_only(), py::arg("rho") = 1025.0, py::arg("g") = 9.80665,
           py::arg("water_depth") = 1.0e4,
           "rho: water density (kg/m³); g: gravity (m/s²); water_depth (m).")
      .def_readonly("rho", &core::Environment::rho, "Water density (kg/m³).")
      .def_readonly("g", &core::Environment::g, "Gravitational acceleration (m/s²).")
      .def_readonly("water_depth", &core::Environment::water_depth, "Water depth (m).")
      .def("__repr__", [](const core::Environment& e) {
        return "Environment(rho=" + format_number(e.rho) + ", g=" + format_number(e.g) +
               ", water_depth=" + format_number(e.water_depth) + ")";
      });

  m.def(
      "rotation_from_heel_trim_yaw",
      [](double heel, double trim, double yaw) {
        require_finite("heel (deg)", heel);
        require_finite("trim (deg)", trim);
        require_finite("yaw (deg)", yaw);
        return core::rotation_from_heel_trim_yaw({core::radians_from_degrees(heel),
                                                  core::radians_from_degrees(trim),
                                                  core::radians_from_degrees(yaw)});
      },
      py::arg("heel") = 0.0, py::arg("trim") = 0.0, py::arg("yaw") = 0.0,
      "Body-to-earth rotation R_WB = Rz(yaw) Ry(trim) Rx(heel), angles in degrees: heel "
      "positive = starboard down, trim positive = bow down. Returns a 3×3 array.");
  m.def(
      "heel_trim_yaw_from_rotation",
      [](const Eigen::Matrix3d& R) {
        if (!R.allFinite() || !(R * R.transpose()).isIdentity(1e-9) || R.determinant() < 0) {
          throw InputError("rotation: expected a finite proper rotation matrix (R Rᵀ = I, "
                           "det R = +1)");
        }
        const auto a = core::heel_trim_yaw_from_rotation(R);
        return py::make_tuple(core::degrees_from_radians(a.heel),
                              core::degrees_from_radians(a.trim),
                              core::degrees_from_radians(a.yaw));
      },
      py::arg("rotation"),
      "Inverse of rotation_from_heel_trim_yaw: (heel, trim, yaw) in degrees, trim in [-90, 90].");
}

}  // namespace floatdock::bindings
