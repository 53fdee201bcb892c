// Bindings of the coupled simulation's model: CoupledModel and its parts (bodies, boundary
// bindings, rail cranes, the girder, the slide-off check). Angles are degrees at this boundary
// (docs/conventions.md); everything else SI.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "contact_types.hpp"
#include "floatdock/core/errors.hpp"
#include "floatdock/core/rotation.hpp"
#include "floatdock/simulation/coupled_model.hpp"
#include "mooring_types.hpp"

namespace py = pybind11;

namespace floatdock::bindings {

using core::degrees_from_radians;
using core::radians_from_degrees;
using simulation::BodyMotion;
using simulation::BoundaryBinding;
using simulation::BoundaryKind;
using simulation::CoupledModel;

void bind_coupled_model(py::module_& m) {
  py::class_<simulation::SlideOffCheck>(
      m, "SlideOffCheck",
      "When the vessel counts as slid off the docking blocks, checked by the engine at every "
      "output (simulation/coupled_model.hpp): the keel at the vessel's LCG more than `limit` "
      "sideways off the dock's centreline while the blocks carry at least `resting_fraction` of "
      "its weight and it slips faster than `sliding_speed`.")
      .def(py::init([](double lcg, double limit, double resting_fraction, double sliding_speed) {
             return simulation::SlideOffCheck{lcg, limit, resting_fraction, sliding_speed};
           }),
           py::arg("lcg"), py::arg("limit"), py::arg("resting_fraction") = 0.5,
           py::arg("sliding_speed") = 0.01,
           "Vessel LCG (m, vessel frame), sideways limit (m), least share of the weight on the "
           "blocks, slip speed (m/s).")
      .def_readonly("lcg", &simulation::SlideOffCheck::lcg, "m")
      .def_readonly("limit", &simulation::SlideOffCheck::limit, "m")
      .def_readonly("resting_fraction", &simulation::SlideOffCheck::resting_fraction)
      .def_readonly("sliding_speed", &simulation::SlideOffCheck::sliding_speed, "m/s");

  py::enum_<BodyMotion>(m, "BodyMotion", "Whether the dock moves or is held at its pose.")
      .value("free", BodyMotion::kFree)
      .value("fixed", BodyMotion::kFixed);
  py::enum_<simulation::GirderCoupling>(
      m, "GirderCoupling", "How the dock girder takes part in the simulation (docs/physics.md §9).")
      .value("none", simulation::GirderCoupling::kNone)
      .value("one_way", simulation::GirderCoupling::kOneWay)
      .value("two_way", simulation::GirderCoupling::kTwoWay);
  py::class_<simulation::GirderModel>(
      m, "GirderModel",
      "The dock girder of a CoupledModel: coupling mode, section(s), beam theory, the "
      "distributed lightship per slab (kg/m) and the lightship point masses (x m, kg); its "
      "beam's nodes are the dock's slab stations (girder_coupling.hpp).")
      .def(py::init([](simulation::GirderCoupling coupling,
                       std::vector<structure::SectionProperties> sections,
                       const std::string& theory, Eigen::VectorXd lightship_mass_per_length,
                       Eigen::VectorXd point_mass_x, Eigen::VectorXd point_mass, double tolerance,
                       int max_iterations) {
             simulation::GirderModel g;
             g.coupling = coupling;
             g.sections = std::move(sections);
             g.theory = structure::beam_theory_from_string("theory", theory);
             g.lightship_mass_per_length = std::move(lightship_mass_per_length);
             g.point_mass_x = std::move(point_mass_x);
             g.point_mass = std::move(point_mass);
             g.tolerance = tolerance;
             g.max_iterations = max_iterations;
             return g;
           }),
           py::arg("coupling"), py::arg("sections"), py::arg("theory") = "timoshenko",
           py::arg("lightship_mass_per_length"), py::arg("point_mass_x") = Eigen::VectorXd(),
           py::arg("point_mass") = Eigen::VectorXd(), py::arg("tolerance") = 1e-7,
           py::arg("max_iterations") = 60)
      .def_readonly("coupling", &simulation::GirderModel::coupling)
      .def_readonly("sections", &simulation::GirderModel::sections)
      .def_readonly("lightship_mass_per_length",
                    &simulation::GirderModel::lightship_mass_per_length)
      .def_readonly("point_mass_x", &simulation::GirderModel::point_mass_x)
      .def_readonly("point_mass", &simulation::GirderModel::point_mass)
      .def_readonly("tolerance", &simulation::GirderModel::tolerance)
      .def_readonly("max_iterations", &simulation::GirderModel::max_iterations);
  py::enum_<BoundaryKind>(m, "BoundaryKind", "What a boundary node of the network is bound to.")
      .value("tank", BoundaryKind::kTank)
      .value("sea", BoundaryKind::kSea)
      .value("outlet", BoundaryKind::kOutlet);

  py::class_<BoundaryBinding>(m, "BoundaryBinding",
                              "Binding of a network boundary node: a tank (index), or a sea "
                              "chest / hole / outlet at a body-frame position (m).")
      .def(py::init([](BoundaryKind kind, int tank, const Eigen::Vector3d& position) {
             return BoundaryBinding{kind, tank, position};
           }),
           py::arg("kind"), py::arg("tank") = -1, py::arg("position") = Eigen::Vector3d::Zero())
      .def_readwrite("kind", &BoundaryBinding::kind)
      .def_readwrite("tank", &BoundaryBinding::tank)
      .def_readwrite("position", &BoundaryBinding::p_DN_D);

  py::class_<simulation::FloatingBodyModel>(
      m, "FloatingBodyModel",
      "One floating body of the coupled simulation: mass properties (without ballast water), "
      "hull slabs, added-mass/damping table, damping ratios (fraction of critical per DOF).")
      .def(py::init<>())
      .def_readwrite("mass", &simulation::FloatingBodyModel::mass)
      .def_readwrite("sections", &simulation::FloatingBodyModel::sections)
      .def_readwrite("hydrodynamics", &simulation::FloatingBodyModel::hydrodynamics)
      .def_readwrite("damping_ratio", &simulation::FloatingBodyModel::damping_ratio);

  py::class_<simulation::VesselModel>(
      m, "VesselModel", "The docked vessel: a floating body and its hull-bottom height map.")
      .def(py::init<>())
      .def_readwrite("body", &simulation::VesselModel::body)
      .def_readwrite("bottom", &simulation::VesselModel::bottom)
      .def_readwrite("girder", &simulation::VesselModel::girder,
                     "The vessel's hull girder (a GirderModel on its slab stations; its "
                     "coupling is the dock girder's), or None for a rigid vessel.");

  py::class_<simulation::RailCrane>(
      m, "RailCrane",
      "A crane on a rail along the dock's body x axis (simulation/coupled_model.hpp): its mass "
      "is not in the dock's lightship; its position and speed along the rail are DAE states.")
      .def(py::init([](const std::string& name, double mass, const Eigen::Vector3d& position,
                       double x_min, double x_max, double rolling_resistance,
                       double travel_speed, double acceleration, double buffer_period,
                       double buffer_damping_ratio) {
             simulation::RailCrane c;
             c.name = name;
             c.mass = mass;
             c.p_DC_D = position;
             c.x_min = x_min;
             c.x_max = x_max;
             c.rolling_resistance = rolling_resistance;
             c.travel_speed = travel_speed;
             c.acceleration = acceleration;
             c.buffer_period = buffer_period;
             c.buffer_damping_ratio = buffer_damping_ratio;
             return c;
           }),
           py::arg("name"), py::kw_only(), py::arg("mass"), py::arg("position"),
           py::arg("x_min"), py::arg("x_max"), py::arg("rolling_resistance") = 0.003,
           py::arg("travel_speed") = 0.5, py::arg("acceleration") = 0.1,
           py::arg("buffer_period") = 2.0, py::arg("buffer_damping_ratio") = 0.5,
           "Name; mass (kg); body position of its centre of gravity at the start (m); rail ends "
           "x_min, x_max (m, its centre of gravity at the buffers); rolling resistance "
           "coefficient; travel speed (m/s) and acceleration (m/s²) of the drive and brakes; "
           "end buffers' natural period (s) and damping ratio.")
      .def_readonly("name", &simulation::RailCrane::name)
      .def_readonly("mass", &simulation::RailCrane::mass, "kg")
      .def_readonly("position", &simulation::RailCrane::p_DC_D, "start position, body (m)")
      .def_readonly("x_min", &simulation::RailCrane::x_min, "m")
      .def_readonly("x_max", &simulation::RailCrane::x_max, "m")
      .def_readonly("rolling_resistance", &simulation::RailCrane::rolling_resistance)
      .def_readonly("travel_speed", &simulation::RailCrane::travel_speed, "m/s")
      .def_readonly("acceleration", &simulation::RailCrane::acceleration, "m/s²")
      .def_readonly("buffer_period", &simulation::RailCrane::buffer_period, "s")
      .def_readonly("buffer_damping_ratio", &simulation::RailCrane::buffer_damping_ratio);

  py::class_<CoupledModel>(m, "CoupledModel",
                           "The dock of a coupled simulation (simulation/coupled_model.hpp): "
                           "lightship, hull sections, decks, tanks, network with its boundary "
                           "bindings and valve rates, mooring lines, hydrodynamic table and "
                           "damping ratios. Fill the fields, then give it to Simulation.")
      .def(py::init<>())
      .def_readwrite("environment", &CoupledModel::environment)
      .def_readwrite("motion", &CoupledModel::motion)
      .def_readwrite("dock", &CoupledModel::dock)
      .def_readwrite("vessel", &CoupledModel::vessel)
      .def_property(
          "blocks", [](const CoupledModel&) { return py::none(); },
          [](CoupledModel& c, const PyDockingBlocks& blocks) { c.blocks = blocks.model; },
          "Set the docking blocks (write-only DockingBlocks).")
      .def_property(
          "vessel_links", [](const CoupledModel&) { return py::none(); },
          [](CoupledModel& c, const PyDockVesselLinks& links) { c.vessel_links = links.model; },
          "Set the ropes and fenders between dock and vessel (write-only DockVesselLinks).")
      .def_readwrite("decks", &CoupledModel::decks)
      .def_readwrite("tanks", &CoupledModel::tanks)
      .def_readwrite("network", &CoupledModel::network)
      .def_readwrite("boundaries", &CoupledModel::boundaries)
      .def_property(
          "valve_rate",
          [](const CoupledModel& c) {
            std::vector<double> out;
            for (double r : c.valve_rate) out.push_back(degrees_from_radians(r));
            return out;
          },
          [](CoupledModel& c, const std::vector<double>& rates) {
            c.valve_rate.clear();
            for (double r : rates) c.valve_rate.push_back(radians_from_degrees(r));
          },
          "Actuator speed per valve (deg/s).")
      .def_property(
          "mooring", [](const CoupledModel&) { return py::none(); },
          [](CoupledModel& c, const PyMooringLineSet& lines) { c.mooring = lines.model; },
          "Set the dock's MooringLineSet (write-only).")
      .def_readwrite("cranes", &CoupledModel::cranes,
                     "Rail cranes (RailCrane); their masses are not in dock.mass.")
      .def_readwrite("girder", &CoupledModel::girder,
                     "The dock girder (GirderModel) or None (no bending analysis).")
      .def_readwrite("slide_off", &CoupledModel::slide_off,
                     "The slide-off check (SlideOffCheck) or None (not checked).")
      .def_readwrite("tank_cutoff_fraction", &CoupledModel::tank_cutoff_fraction)
      .def_readwrite("sea_chest_band", &CoupledModel::sea_chest_band)
      .def_property(
          "valve_seal_angle",
          [](const CoupledModel& c) { return degrees_from_radians(c.valve_seal_angle); },
          [](CoupledModel& c, double deg) { c.valve_seal_angle = radians_from_degrees(deg); },
          "Seal angle of the valves (deg): no flow below it.")
      .def("validate", &simulation::validate_coupled_model, "InputError unless consistent.");
}

}  // namespace floatdock::bindings
