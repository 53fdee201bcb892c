// Python bindings of the structure area: girder section properties and the Timoshenko beam FE
// (cpp/include/floatdock/structure/{section_properties,beam_model}.hpp). Names equal the C++
// ones; enum choices are strings at this boundary ("horizontal"/"vertical", "chord"/
// "clamped"/"foundation", "timoshenko"/"euler_bernoulli", "none"/"rigid_body"). SI units.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "floatdock/core/errors.hpp"
#include "floatdock/structure/beam_model.hpp"
#include "floatdock/structure/section_properties.hpp"

namespace py = pybind11;

namespace floatdock::bindings {
namespace {

using structure::BeamLoads;
using structure::BeamModel;
using structure::BeamResult;
using structure::BeamSolver;
using structure::BeamWorkspace;
using structure::Plate;
using structure::SectionProperties;

double number_of(const py::dict& item, const char* key, const std::string& field) {
  if (!item.contains(key)) throw InputError(field + ": missing key '" + key + "'");
  return item[key].cast<double>();
}

Plate plate_of(const py::handle& item, const std::string& field) {
  if (py::isinstance<Plate>(item)) return item.cast<Plate>();
  if (!py::isinstance<py::dict>(item)) {
    throw InputError(field + ": expected a floatdock.Plate or a dict with thickness, width, "
                     "orientation, y, z");
  }
  const auto d = item.cast<py::dict>();
  Plate p;
  p.thickness = number_of(d, "thickness", field);
  p.width = number_of(d, "width", field);
  if (!d.contains("orientation")) throw InputError(field + ": missing key 'orientation'");
  p.orientation = structure::plate_orientation_from_string(
      field + ".orientation", d["orientation"].cast<std::string>());
  p.y = d.contains("y") ? d["y"].cast<double>() : 0.0;
  p.z = number_of(d, "z", field);
  return p;
}

// A list of Plate / dict, or a dict of equal-length arrays (thickness, width, orientation, y,
// z).
std::vector<Plate> plates_of(const py::object& plates) {
  std::vector<Plate> out;
  if (py::isinstance<py::dict>(plates)) {
    const auto d = plates.cast<py::dict>();
    for (const char* key : {"thickness", "width", "orientation", "z"}) {
      if (!d.contains(key)) throw InputError(std::string("plates: missing column '") + key + "'");
    }
    const auto t = d["thickness"].cast<std::vector<double>>();
    const auto w = d["width"].cast<std::vector<double>>();
    const auto o = d["orientation"].cast<std::vector<std::string>>();
    const auto z = d["z"].cast<std::vector<double>>();
    const auto y = d.contains("y") ? d["y"].cast<std::vector<double>>()
                                   : std::vector<double>(t.size(), 0.0);
    for (const auto size : {w.size(), o.size(), z.size(), y.size()}) {
      if (size != t.size()) {
        throw InputError("plates: columns of different lengths; expected one entry per plate");
      }
    }
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::string field = "plates[" + std::to_string(i) + "]";
      out.push_back({t[i], w[i],
                     structure::plate_orientation_from_string(field + ".orientation", o[i]), y[i],
                     z[i]});
    }
    return out;
  }
  std::size_t i = 0;
  for (const auto& item : plates) {
    out.push_back(plate_of(item, "plates[" + std::to_string(i++) + "]"));
  }
  return out;
}

std::vector<SectionProperties> sections_of(const py::object& sections) {
  if (py::isinstance<SectionProperties>(sections)) return {sections.cast<SectionProperties>()};
  return sections.cast<std::vector<SectionProperties>>();
}

Eigen::VectorXd vector_or_empty(const std::optional<Eigen::VectorXd>& v) {
  return v ? *v : Eigen::VectorXd();
}

// The solver with its workspace, as one Python object.
struct PyBeamSolver {
  explicit PyBeamSolver(const BeamModel& model) : solver(model), workspace(solver.model()) {}
  BeamSolver solver;
  BeamWorkspace workspace;
};

}  // namespace

void bind_structure(py::module_& m) {
  py::class_<Plate>(m, "Plate",
                    "A longitudinal plate of the girder section (body-frame section plane, m).")
      .def(py::init([](double thickness, double width, const std::string& orientation, double y,
                       double z) {
             return Plate{thickness, width,
                          structure::plate_orientation_from_string("orientation", orientation),
                          y, z};
           }),
           py::kw_only(), py::arg("thickness"), py::arg("width"), py::arg("orientation"),
           py::arg("y") = 0.0, py::arg("z"),
           "thickness t, width w (m); orientation 'horizontal' (width along y) or 'vertical' "
           "(width along z); centre (y, z) (m).")
      .def_readonly("thickness", &Plate::thickness, "t (m).")
      .def_readonly("width", &Plate::width, "w (m).")
      .def_property_readonly(
          "orientation", [](const Plate& p) { return structure::to_string(p.orientation); })
      .def_readonly("y", &Plate::y, "Centre y (m, + port).")
      .def_readonly("z", &Plate::z, "Centre z (m, up from the keel).");

  py::class_<SectionProperties>(
      m, "SectionProperties",
      "Girder section properties (SI): E, G (Pa), area (m²), neutral_axis_z (m), second_moment "
      "I (m⁴), shear_area kA (m²), section moduli at deck and bottom (m³).")
      .def(py::init([](double youngs_modulus, double shear_modulus, double area,
                       double neutral_axis_z, double second_moment, double shear_area,
                       double section_modulus_deck, double section_modulus_bottom) {
             SectionProperties s{youngs_modulus, shear_modulus,        area,
                                 neutral_axis_z, second_moment,        shear_area,
                                 section_modulus_deck, section_modulus_bottom};
             structure::check_section_properties("SectionProperties", s);
             return s;
           }),
           py::kw_only(), py::arg("youngs_modulus"), py::arg("shear_modulus"), py::arg("area"),
           py::arg("neutral_axis_z"), py::arg("second_moment"), py::arg("shear_area"),
           py::arg("section_modulus_deck"), py::arg("section_modulus_bottom"),
           "Properties given directly (validated: finite, > 0 except neutral_axis_z).")
      .def_readonly("youngs_modulus", &SectionProperties::youngs_modulus, "E (Pa).")
      .def_readonly("shear_modulus", &SectionProperties::shear_modulus, "G (Pa).")
      .def_readonly("area", &SectionProperties::area, "A (m²).")
      .def_readonly("neutral_axis_z", &SectionProperties::neutral_axis_z, "z_NA (m).")
      .def_readonly("second_moment", &SectionProperties::second_moment, "I about NA (m⁴).")
      .def_readonly("shear_area", &SectionProperties::shear_area, "k A (m²).")
      .def_readonly("section_modulus_deck", &SectionProperties::section_modulus_deck, "(m³).")
      .def_readonly("section_modulus_bottom", &SectionProperties::section_modulus_bottom,
                    "(m³).")
      .def_property_readonly("bending_stiffness", &SectionProperties::bending_stiffness,
                             "E I (N·m²).")
      .def_property_readonly("shear_stiffness", &SectionProperties::shear_stiffness, "G k A (N).")
      .def("__repr__", [](const SectionProperties& s) {
        return "<SectionProperties EI " + format_number(s.bending_stiffness()) + " N·m², z_NA " +
               format_number(s.neutral_axis_z) + " m>";
      });

  m.def(
      "section_properties_from_plates",
      [](const py::object& plates, double youngs_modulus, double poisson_ratio) {
        return structure::section_properties_from_plates(plates_of(plates), youngs_modulus,
                                                         poisson_ratio);
      },
      py::arg("plates"), py::arg("youngs_modulus"), py::arg("poisson_ratio"),
      "Section properties of a plate section (parallel-axis sums, webs as shear area). plates: "
      "a list of floatdock.Plate or dicts {thickness, width, orientation, y, z}, or a dict of "
      "equal-length columns; youngs_modulus (Pa), poisson_ratio.");

  py::class_<BeamModel>(m, "BeamModel",
                        "Timoshenko beam FE model of the girder: nodes at the stations (body x, "
                        "m), sections per element, optional Winkler foundation (N/m²).")
      .def(py::init([](const Eigen::VectorXd& stations, const py::object& sections,
                       const std::optional<Eigen::VectorXd>& foundation_stiffness,
                       const std::string& support, const std::string& theory) {
             return BeamModel(stations, sections_of(sections),
                              vector_or_empty(foundation_stiffness),
                              structure::beam_support_from_string("support", support),
                              structure::beam_theory_from_string("theory", theory));
           }),
           py::arg("stations"), py::arg("sections"), py::kw_only(),
           py::arg("foundation_stiffness") = py::none(), py::arg("support") = "chord",
           py::arg("theory") = "timoshenko",
           "stations x_0 < … < x_n (m); sections: one SectionProperties or one per element; "
           "foundation_stiffness k (N/m², scalar array of 1 or one per element); support "
           "'chord' (w = 0 at both ends), 'clamped' (w = θ = 0 at x_0) or 'foundation'; theory "
           "'timoshenko' or 'euler_bernoulli'.")
      .def_property_readonly("stations", &BeamModel::stations, "Node positions (m).")
      .def_property_readonly("node_count", &BeamModel::node_count)
      .def_property_readonly("element_count", &BeamModel::element_count)
      .def_property_readonly("sections", &BeamModel::sections)
      .def_property_readonly("foundation_stiffness", &BeamModel::foundation_stiffness,
                             "k per element (N/m²).")
      .def_property_readonly("support",
                             [](const BeamModel& b) { return structure::to_string(b.support()); })
      .def_property_readonly("theory",
                             [](const BeamModel& b) { return structure::to_string(b.theory()); });

  py::class_<BeamResult>(
      m, "BeamResult",
      "Results at the stations: deflection, chord_deflection (m, + up), rotation (rad), "
      "shear_force (N), bending_moment (N·m, sagging +), their element-force checks, "
      "stress_deck and stress_bottom (Pa, tension +), reactions, relief accelerations, maxima.")
      .def_readonly("deflection", &BeamResult::deflection)
      .def_readonly("chord_deflection", &BeamResult::chord_deflection)
      .def_readonly("rotation", &BeamResult::rotation)
      .def_readonly("shear_force", &BeamResult::shear_force)
      .def_readonly("bending_moment", &BeamResult::bending_moment)
      .def_readonly("shear_force_from_elements", &BeamResult::shear_force_from_elements)
      .def_readonly("bending_moment_from_elements", &BeamResult::bending_moment_from_elements)
      .def_readonly("stress_deck", &BeamResult::stress_deck)
      .def_readonly("stress_bottom", &BeamResult::stress_bottom)
      .def_readonly("reactions", &BeamResult::reactions)
      .def_readonly("net_force", &BeamResult::net_force)
      .def_readonly("net_moment", &BeamResult::net_moment)
      .def_readonly("relief_acceleration", &BeamResult::relief_acceleration)
      .def_readonly("relief_angular_acceleration", &BeamResult::relief_angular_acceleration)
      .def_readonly("max_sagging_moment", &BeamResult::max_sagging_moment)
      .def_readonly("max_sagging_x", &BeamResult::max_sagging_x)
      .def_readonly("max_hogging_moment", &BeamResult::max_hogging_moment)
      .def_readonly("max_hogging_x", &BeamResult::max_hogging_x)
      .def_readonly("max_chord_deflection", &BeamResult::max_chord_deflection)
      .def_readonly("max_chord_deflection_x", &BeamResult::max_chord_deflection_x);

  py::class_<PyBeamSolver>(m, "BeamSolver",
                           "The factorised beam (CHOLMOD, factorised once; re-solved per load "
                           "set; refactorize() when properties change).")
      .def(py::init<const BeamModel&>(), py::arg("model"))
      .def(
          "solve",
          [](PyBeamSolver& s, const std::optional<Eigen::VectorXd>& distributed,
             const std::optional<Eigen::VectorXd>& point_positions,
             const std::optional<Eigen::VectorXd>& point_forces,
             const std::optional<Eigen::VectorXd>& mass_per_length,
             const std::string& inertia_relief) {
            BeamLoads loads;
            loads.distributed = vector_or_empty(distributed);
            loads.point_positions = vector_or_empty(point_positions);
            loads.point_forces = vector_or_empty(point_forces);
            loads.mass_per_length = vector_or_empty(mass_per_length);
            loads.inertia_relief =
                structure::inertia_relief_from_string("inertia_relief", inertia_relief);
            s.solver.solve(loads, s.workspace);
            return s.workspace.result();  // a copy owned by Python
          },
          py::kw_only(), py::arg("distributed") = py::none(),
          py::arg("point_positions") = py::none(), py::arg("point_forces") = py::none(),
          py::arg("mass_per_length") = py::none(), py::arg("inertia_relief") = "none",
          "Solve for a load set: distributed q per element (N/m, + up), point loads at "
          "point_positions (m) of point_forces (N, + up), mass_per_length per element (kg/m, "
          "for inertia_relief='rigid_body'). Returns a BeamResult.")
      .def(
          "refactorize",
          [](PyBeamSolver& s, const BeamModel& model) {
            const bool same = model.node_count() == s.solver.model().node_count();
            const auto status = structure::to_string(s.solver.refactorize(model));
            if (!same) s.workspace = BeamWorkspace(s.solver.model());
            return status;
          },
          py::arg("model"), "Replace the model and refactorise; returns the status name.")
      .def_property_readonly("model", [](const PyBeamSolver& s) { return s.solver.model(); })
      .def_property_readonly("status",
                             [](const PyBeamSolver& s) { return to_string(s.solver.status()); })
      .def_property_readonly("message",
                             [](const PyBeamSolver& s) { return s.solver.message(); })
      .def_property_readonly("factorization_count",
                             [](const PyBeamSolver& s) { return s.solver.factorization_count(); })
      .def_property_readonly("analysis_count",
                             [](const PyBeamSolver& s) { return s.solver.analysis_count(); });
}

}  // namespace floatdock::bindings
