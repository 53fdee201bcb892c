#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "floatdock/core/errors.hpp"
#include "floatdock/hydrodynamics/box_estimate.hpp"
#include "floatdock/hydrodynamics/hydrodynamic_table.hpp"

namespace py = pybind11;

namespace floatdock::bindings {
namespace {

using hydrodynamics::HydrodynamicTable;
using hydrodynamics::Matrix6d;
using RowMatrix6 = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// (n, 6, 6) array → n matrices; InputError naming the argument otherwise.
std::vector<Matrix6d> matrices_of(const char* name, const py::array& array) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!a || a.ndim() != 3 || a.shape(1) != 6 || a.shape(2) != 6) {
    throw InputError(std::string(name) + ": expected an array of shape (n, 6, 6)");
  }
  std::vector<Matrix6d> matrices(static_cast<std::size_t>(a.shape(0)));
  const double* data = a.data();
  for (std::size_t k = 0; k < matrices.size(); ++k) {
    matrices[k] = Eigen::Map<const RowMatrix6>(data + 36 * k);
  }
  return matrices;
}

py::array_t<double> array_of(const std::vector<Matrix6d>& matrices) {
  py::array_t<double> out(
      {static_cast<py::ssize_t>(matrices.size()), py::ssize_t{6}, py::ssize_t{6}});
  double* data = out.mutable_data();
  for (std::size_t k = 0; k < matrices.size(); ++k) {
    Eigen::Map<RowMatrix6>(data + 36 * k) = matrices[k];
  }
  return out;
}

}  // namespace

void bind_hydrodynamics(py::module_& m) {
  py::class_<HydrodynamicTable>(
      m, "HydrodynamicTable",
      "Added mass A(T) and linear damping B(T) (6×6, about the body origin in body axes; DOFs "
      "surge, sway, heave, roll, pitch, yaw; SI units) vs mean draught T (m): linear between "
      "tabulated draughts, clamped outside. Validated on construction: increasing draughts, "
      "symmetric A with positive diagonal, B with diagonal >= 0.")
      .def(py::init([](const std::vector<double>& drafts, const py::array& added_mass,
                       const py::array& linear_damping, const std::string& source) {
             return HydrodynamicTable(drafts, matrices_of("added_mass", added_mass),
                                      matrices_of("linear_damping", linear_damping), source);
           }),
           py::arg("drafts"), py::arg("added_mass"), py::arg("linear_damping"),
           py::arg("source") = "hydrodynamic table",
           "drafts (m, increasing); added_mass and linear_damping arrays of shape (n, 6, 6); "
           "source names the table in error messages.")
      .def_property_readonly("drafts", &HydrodynamicTable::drafts, "Tabulated draughts (m).")
      .def_property_readonly(
          "added_mass_table",
          [](const HydrodynamicTable& t) { return array_of(t.added_mass_table()); },
          "Tabulated added mass, shape (n, 6, 6).")
      .def_property_readonly(
          "linear_damping_table",
          [](const HydrodynamicTable& t) { return array_of(t.linear_damping_table()); },
          "Tabulated linear damping, shape (n, 6, 6).")
      .def_property_readonly("source", &HydrodynamicTable::source, "Where the table came from.")
      .def(
          "evaluate",
          [](const HydrodynamicTable& t, double draft) {
            Matrix6d a, b;
            t.evaluate(draft, a, b);
            return py::make_tuple(RowMatrix6(a), RowMatrix6(b));
          },
          py::arg("draft"), "(A, B) at mean draught `draft` (m).")
      .def(
          "added_mass",
          [](const HydrodynamicTable& t, double draft) -> RowMatrix6 {
            return t.added_mass(draft);
          },
          py::arg("draft"), "A(T) (6×6) at mean draught `draft` (m).")
      .def(
          "linear_damping",
          [](const HydrodynamicTable& t, double draft) -> RowMatrix6 {
            return t.linear_damping(draft);
          },
          py::arg("draft"), "B(T) (6×6) at mean draught `draft` (m).")
      .def("__repr__", [](const HydrodynamicTable& t) {
        return "HydrodynamicTable(" + std::to_string(t.drafts().size()) + " draughts from " +
               format_number(t.drafts().front()) + " to " + format_number(t.drafts().back()) +
               " m, source='" + t.source() + "')";
      });

  m.def(
      "damping_from_critical_fraction",
      [](const RowMatrix6& rigid_body_mass, const RowMatrix6& added_mass,
         const RowMatrix6& stiffness, const Vector6& damping_ratios) -> RowMatrix6 {
        return hydrodynamics::damping_from_critical_fraction(rigid_body_mass, added_mass, stiffness,
                                                             damping_ratios);
      },
      py::kw_only(), py::arg("rigid_body_mass"), py::arg("added_mass"), py::arg("stiffness"),
      py::arg("damping_ratios"),
      "Diagonal damping B_ii = 2 ζ_i √((M_ii + A_ii) C_ii) (0 where C_ii <= 0); all 6×6 "
      "matrices about one point in one set of axes, damping_ratios ζ (6, fractions of critical).");
  m.def("rectangle_translation_coefficient", &hydrodynamics::rectangle_translation_coefficient,
        py::arg("b_over_a"),
        "DNV-RP-C205 Table A-1 C_A of a rectangle translating normal to its side 2a (b the "
        "half-side along the motion): A = C_A ρ π a² per length.");
  m.def("rectangle_rotation_coefficient", &hydrodynamics::rectangle_rotation_coefficient,
        py::arg("b_over_a"),
        "DNV-RP-C205 Table A-1 β of a rectangle rotating about its centre (a >= b): "
        "A = β ρ π a⁴ per length.");
  m.def(
      "box_added_mass_estimate",
      [](double length, double breadth, double draft, double rho) -> RowMatrix6 {
        return hydrodynamics::box_added_mass_estimate({length, breadth}, draft, rho);
      },
      py::kw_only(), py::arg("length"), py::arg("breadth"), py::arg("draft"),
      py::arg("rho") = 1025.0,
      "ESTIMATE of the 6×6 added mass of a box of length (m) and breadth (m) at `draft` (m), "
      "about the body origin (aft, centreline, keel), body axes: strip theory with DNV-RP-C205 "
      "Table A-1 rectangle coefficients (heave/roll high-frequency, surge/sway rigid-lid "
      "limits). See box_estimate.hpp for every assumption.");
  m.def(
      "box_natural_frequencies",
      [](double length, double breadth, double draft, double rho, double g) -> Eigen::Vector3d {
        return hydrodynamics::box_natural_frequencies({length, breadth}, draft, rho, g);
      },
      py::kw_only(), py::arg("length"), py::arg("breadth"), py::arg("draft"),
      py::arg("rho") = 1025.0, py::arg("g") = 9.80665,
      "Heave, roll and pitch natural frequencies (rad/s) of the box floating freely at `draft` "
      "(m): mass ρLBT, CoG at the waterline centre, radii of gyration 0.35 B and 0.25 L, the "
      "estimate's added mass; 0 for a mode without restoring. See box_estimate.hpp.");
  m.def(
      "box_radiation_damping_estimate",
      [](double length, double breadth, double draft, const Eigen::Vector3d& omegas, double rho,
         double g) -> RowMatrix6 {
        return hydrodynamics::box_radiation_damping_estimate({length, breadth}, draft, rho, g,
                                                             omegas);
      },
      py::kw_only(), py::arg("length"), py::arg("breadth"), py::arg("draft"), py::arg("omegas"),
      py::arg("rho") = 1025.0, py::arg("g") = 9.80665,
      "ESTIMATE of the 6×6 radiation damping of a box at `draft` (m) about the body origin, body "
      "axes, heave, roll and pitch at `omegas` (rad/s): 2-D Haskind relation with the "
      "Froude-Krylov exciting force of the rectangle, strip theory. See box_estimate.hpp.");
  m.def(
      "box_hydrodynamic_table",
      [](double length, double breadth, const std::vector<double>& drafts, double rho, double g) {
        return hydrodynamics::box_hydrodynamic_table({length, breadth}, drafts, rho, g);
      },
      py::kw_only(), py::arg("length"), py::arg("breadth"), py::arg("drafts"),
      py::arg("rho") = 1025.0, py::arg("g") = 9.80665,
      "HydrodynamicTable of box_added_mass_estimate and box_radiation_damping_estimate at "
      "box_natural_frequencies, at each draught (m).");
}

}  // namespace floatdock::bindings
