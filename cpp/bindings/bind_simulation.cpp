// Bindings of the coupled simulation: CoupledModel, Simulation (the step API), its records.
// Angles are degrees at this boundary (CONVENTIONS.md); everything else SI.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "floatdock/core/errors.hpp"
#include "floatdock/core/rotation.hpp"
#include "floatdock/simulation/simulation.hpp"
#include "contact_types.hpp"
#include "mooring_types.hpp"

namespace py = pybind11;

namespace floatdock::bindings {
namespace {

using simulation::BodyMotion;
using simulation::BoundaryBinding;
using simulation::BoundaryKind;
using simulation::CoupledModel;
using simulation::CoupledOutputs;
using simulation::EventKind;
using simulation::RunResult;
using simulation::SavedState;
using simulation::Simulation;
using simulation::SimulationOptions;
using simulation::StopQuantity;
using simulation::StopCondition;
using simulation::StopQuantity;
using core::degrees_from_radians;
using core::radians_from_degrees;

const char* event_name(EventKind kind) {
  switch (kind) {
    case EventKind::kTopDeckAwash: return "top_deck_awash";
    case EventKind::kCapsizeHeel: return "capsize_heel";
    case EventKind::kCapsizeTrim: return "capsize_trim";
    case EventKind::kPontoonDeck: return "pontoon_deck";
    case EventKind::kTankEmpty: return "tank_empty";
    case EventKind::kTankFull: return "tank_full";
    case EventKind::kStopCondition: return "stop_condition";
  }
  return "unknown";
}

// Index of a valve / pump / orifice given by name or index.
int kind_index(const hydraulics::PipeNetwork& net, const std::vector<int>& links,
               const py::object& which, const char* what) {
  if (py::isinstance<py::int_>(which)) {
    const int i = which.cast<int>();
    if (i < 0 || i >= static_cast<int>(links.size())) {
      throw InputError(std::string(what) + " index " + std::to_string(i) + ": expected in [0, " +
                       std::to_string(links.size()) + ")");
    }
    return i;
  }
  const std::string name = py::str(which);
  for (std::size_t k = 0; k < links.size(); ++k) {
    if (net.link_names[static_cast<std::size_t>(links[k])] == name) return static_cast<int>(k);
  }
  throw InputError(std::string(what) + " '" + name + "': no such " + what + " in the network");
}

std::vector<std::string> names_of(const hydraulics::PipeNetwork& net, const std::vector<int>& links) {
  std::vector<std::string> out;
  for (int l : links) out.push_back(net.link_names[static_cast<std::size_t>(l)]);
  return out;
}

// Index of a rail crane given by name or index.
int crane_index(const CoupledModel& model, const py::object& which) {
  const int n = static_cast<int>(model.cranes.size());
  if (py::isinstance<py::int_>(which)) {
    const int i = which.cast<int>();
    if (i < 0 || i >= n) {
      throw InputError("crane index " + std::to_string(i) + ": expected in [0, " +
                       std::to_string(n) + ")");
    }
    return i;
  }
  const std::string name = py::str(which);
  for (int i = 0; i < n; ++i) {
    if (model.cranes[static_cast<std::size_t>(i)].name == name) return i;
  }
  throw InputError("crane '" + name + "': no such rail crane on the dock");
}

StopQuantity quantity_of(const std::string& name) {
  if (name == "draft_mid") return StopQuantity::kDraftMid;
  if (name == "draft_aft") return StopQuantity::kDraftAft;
  if (name == "draft_fwd") return StopQuantity::kDraftFwd;
  if (name == "heel") return StopQuantity::kHeel;
  if (name == "trim") return StopQuantity::kTrim;
  if (name == "freeboard_pontoon_cl") return StopQuantity::kPontoonFreeboard;
  if (name == "block_load_fraction") return StopQuantity::kBlockLoadFraction;
  throw InputError("stop condition quantity '" + name +
                   "': expected draft_mid, draft_aft, draft_fwd, heel, trim, "
                   "freeboard_pontoon_cl or block_load_fraction");
}

py::dict outputs_dict(const CoupledOutputs& o) {
  py::dict d;
  d["dock_position"] = o.position;
  d["dock_heel"] = degrees_from_radians(o.heel);
  d["dock_trim"] = degrees_from_radians(o.trim);
  d["dock_yaw"] = degrees_from_radians(o.yaw);
  d["dock_draft_mid"] = o.draft_mid;
  d["dock_draft_aft"] = o.draft_aft;
  d["dock_draft_fwd"] = o.draft_fwd;
  d["dock_velocity"] = o.velocity;
  d["tank_volume"] = o.tank_volume;
  d["tank_level"] = o.tank_level;
  d["tank_flow"] = o.tank_flow;
  d["valve_opening"] = Eigen::VectorXd(o.valve_opening * (180.0 / core::kPi));
  d["valve_command"] = Eigen::VectorXd(o.valve_command * (180.0 / core::kPi));
  d["pump_flow"] = o.pump_flow;
  d["pump_head"] = o.pump_head;
  d["pump_speed"] = o.pump_speed;
  d["link_flow"] = o.link_flow;
  d["line_tension"] = o.line_tension;
  d["crane_position"] = o.crane_position;
  d["crane_velocity"] = o.crane_velocity;
  d["gm_t"] = o.gm_t;
  d["gm_l"] = o.gm_l;
  d["free_surface_t"] = o.free_surface_t;
  d["free_surface_l"] = o.free_surface_l;
  d["kg"] = o.kg;
  d["displacement"] = o.displacement;
  d["total_mass"] = o.total_mass;
  d["freeboard_pontoon_cl"] = o.freeboard_pontoon_cl;
  d["freeboard_pontoon_wing"] = o.freeboard_pontoon_wing;
  d["freeboard_top_deck"] = o.freeboard_top_deck;
  d["water_from_sea"] = o.water_from_sea;
  d["tank_water_total"] = o.tank_water_total;
  d["vessel_position"] = o.vessel_position;
  d["vessel_heel"] = degrees_from_radians(o.vessel_heel);
  d["vessel_trim"] = degrees_from_radians(o.vessel_trim);
  d["vessel_yaw"] = degrees_from_radians(o.vessel_yaw);
  d["vessel_draft_mid"] = o.vessel_draft_mid;
  d["vessel_draft_aft"] = o.vessel_draft_aft;
  d["vessel_draft_fwd"] = o.vessel_draft_fwd;
  d["vessel_velocity"] = o.vessel_velocity;
  d["vessel_displacement"] = o.vessel_displacement;
  d["rope_tension"] = o.rope_tension;
  d["fender_force"] = o.fender_force;
  d["block_force"] = o.block_force;
  d["block_penetration"] = o.block_penetration;
  d["block_slip"] = o.block_slip;
  d["block_load_fraction"] = o.block_load_fraction;
  d["gm_t_system"] = o.gm_t_system;
  return d;
}

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The record as arrays, time first.
py::dict record_dict(const Simulation& sim) {
  const auto& rows = sim.outputs();
  const Eigen::Index n = static_cast<Eigen::Index>(rows.size());
  py::dict d;
  d["time"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(sim.output_times().data(), n));
  auto scalar = [&](const char* name, auto get, double factor = 1.0) {
    Eigen::VectorXd v(n);
    for (Eigen::Index i = 0; i < n; ++i) v[i] = factor * get(rows[static_cast<std::size_t>(i)]);
    d[name] = v;
  };
  auto matrix = [&](const char* name, auto get, Eigen::Index cols, double factor = 1.0) {
    RowMatrix m(n, cols);
    for (Eigen::Index i = 0; i < n; ++i) {
      m.row(i) = factor * get(rows[static_cast<std::size_t>(i)]).transpose();
    }
    d[name] = m;
  };
  const double deg = 180.0 / core::kPi;
  const auto& model = sim.system().model();
  const Eigen::Index nt = static_cast<Eigen::Index>(model.tanks.size());
  const Eigen::Index nv = model.network.valve_count(), np = model.network.pump_count();
  const Eigen::Index nl = static_cast<Eigen::Index>(model.mooring.lines.size());
  matrix("dock_position", [](const CoupledOutputs& o) { return o.position; }, 3);
  scalar("dock_heel", [](const CoupledOutputs& o) { return o.heel; }, deg);
  scalar("dock_trim", [](const CoupledOutputs& o) { return o.trim; }, deg);
  scalar("dock_yaw", [](const CoupledOutputs& o) { return o.yaw; }, deg);
  scalar("dock_draft_mid", [](const CoupledOutputs& o) { return o.draft_mid; });
  scalar("dock_draft_aft", [](const CoupledOutputs& o) { return o.draft_aft; });
  scalar("dock_draft_fwd", [](const CoupledOutputs& o) { return o.draft_fwd; });
  matrix("dock_velocity", [](const CoupledOutputs& o) { return o.velocity; }, 6);
  matrix("tank_volume", [](const CoupledOutputs& o) { return o.tank_volume; }, nt);
  matrix("tank_level", [](const CoupledOutputs& o) { return o.tank_level; }, nt);
  matrix("tank_flow", [](const CoupledOutputs& o) { return o.tank_flow; }, nt);
  matrix("valve_opening", [](const CoupledOutputs& o) { return o.valve_opening; }, nv, deg);
  matrix("valve_command", [](const CoupledOutputs& o) { return o.valve_command; }, nv, deg);
  matrix("pump_flow", [](const CoupledOutputs& o) { return o.pump_flow; }, np);
  matrix("pump_head", [](const CoupledOutputs& o) { return o.pump_head; }, np);
  matrix("pump_speed", [](const CoupledOutputs& o) { return o.pump_speed; }, np);
  matrix("link_flow", [](const CoupledOutputs& o) { return o.link_flow; },
         model.network.link_count());
  matrix("line_tension", [](const CoupledOutputs& o) { return o.line_tension; }, nl);
  const Eigen::Index nc = static_cast<Eigen::Index>(model.cranes.size());
  matrix("crane_position", [](const CoupledOutputs& o) { return o.crane_position; }, nc);
  matrix("crane_velocity", [](const CoupledOutputs& o) { return o.crane_velocity; }, nc);
  scalar("gm_t", [](const CoupledOutputs& o) { return o.gm_t; });
  scalar("gm_l", [](const CoupledOutputs& o) { return o.gm_l; });
  scalar("free_surface_t", [](const CoupledOutputs& o) { return o.free_surface_t; });
  scalar("free_surface_l", [](const CoupledOutputs& o) { return o.free_surface_l; });
  scalar("kg", [](const CoupledOutputs& o) { return o.kg; });
  scalar("displacement", [](const CoupledOutputs& o) { return o.displacement; });
  scalar("total_mass", [](const CoupledOutputs& o) { return o.total_mass; });
  scalar("freeboard_pontoon_cl", [](const CoupledOutputs& o) { return o.freeboard_pontoon_cl; });
  scalar("freeboard_pontoon_wing",
         [](const CoupledOutputs& o) { return o.freeboard_pontoon_wing; });
  scalar("freeboard_top_deck", [](const CoupledOutputs& o) { return o.freeboard_top_deck; });
  scalar("water_from_sea", [](const CoupledOutputs& o) { return o.water_from_sea; });
  scalar("tank_water_total", [](const CoupledOutputs& o) { return o.tank_water_total; });
  if (model.vessel) {
    matrix("vessel_position", [](const CoupledOutputs& o) { return o.vessel_position; }, 3);
    scalar("vessel_heel", [](const CoupledOutputs& o) { return o.vessel_heel; }, deg);
    scalar("vessel_trim", [](const CoupledOutputs& o) { return o.vessel_trim; }, deg);
    scalar("vessel_yaw", [](const CoupledOutputs& o) { return o.vessel_yaw; }, deg);
    scalar("vessel_draft_mid", [](const CoupledOutputs& o) { return o.vessel_draft_mid; });
    scalar("vessel_draft_aft", [](const CoupledOutputs& o) { return o.vessel_draft_aft; });
    scalar("vessel_draft_fwd", [](const CoupledOutputs& o) { return o.vessel_draft_fwd; });
    matrix("vessel_velocity", [](const CoupledOutputs& o) { return o.vessel_velocity; }, 6);
    scalar("vessel_displacement",
           [](const CoupledOutputs& o) { return o.vessel_displacement; });
    matrix("rope_tension", [](const CoupledOutputs& o) { return o.rope_tension; },
           static_cast<Eigen::Index>(model.vessel_links.ropes.size()));
    matrix("fender_force", [](const CoupledOutputs& o) { return o.fender_force; },
           static_cast<Eigen::Index>(model.vessel_links.fenders.size()));
    const Eigen::Index blocks = static_cast<Eigen::Index>(model.blocks.blocks.size());
    matrix("block_force", [](const CoupledOutputs& o) { return o.block_force; }, blocks);
    matrix("block_penetration", [](const CoupledOutputs& o) { return o.block_penetration; },
           blocks);
    matrix("block_slip", [](const CoupledOutputs& o) { return o.block_slip; }, blocks);
    scalar("block_load_fraction",
           [](const CoupledOutputs& o) { return o.block_load_fraction; });
    scalar("gm_t_system", [](const CoupledOutputs& o) { return o.gm_t_system; });
  }
  const Eigen::Index stations = sim.system().girder_stations().size();
  if (stations > 0) {
    matrix("deflection", [](const CoupledOutputs& o) { return o.girder.deflection; }, stations);
    matrix("shear_force", [](const CoupledOutputs& o) { return o.girder.shear_force; }, stations);
    matrix("bending_moment", [](const CoupledOutputs& o) { return o.girder.bending_moment; },
           stations);
    matrix("stress_deck", [](const CoupledOutputs& o) { return o.girder.stress_deck; }, stations);
    matrix("stress_bottom", [](const CoupledOutputs& o) { return o.girder.stress_bottom; },
           stations);
    scalar("girder_load_imbalance", [](const CoupledOutputs& o) { return o.girder.load_imbalance; });
    scalar("girder_iterations",
           [](const CoupledOutputs& o) { return static_cast<double>(o.girder.iterations); });
  }
  return d;
}

py::dict run_result_dict(const RunResult& r) {
  py::dict d;
  d["status"] = simulation::to_string(r.status);
  d["time"] = r.time;
  d["message"] = r.message;
  d["stop_index"] = r.stop_index;
  return d;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::enum_<BodyMotion>(m, "BodyMotion", "Whether the dock moves or is held at its pose.")
      .value("free", BodyMotion::kFree)
      .value("fixed", BodyMotion::kFixed);
  py::enum_<simulation::GirderCoupling>(
      m, "GirderCoupling", "How the dock girder takes part in the simulation (PHYSICS.md §9).")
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
      .def_readwrite("bottom", &simulation::VesselModel::bottom);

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
      .def_readwrite("tank_cutoff_fraction", &CoupledModel::tank_cutoff_fraction)
      .def_readwrite("sea_chest_band", &CoupledModel::sea_chest_band)
      .def_property(
          "valve_seal_angle",
          [](const CoupledModel& c) { return degrees_from_radians(c.valve_seal_angle); },
          [](CoupledModel& c, double deg) { c.valve_seal_angle = radians_from_degrees(deg); },
          "Seal angle of the valves (deg): no flow below it.")
      .def("validate", &simulation::validate_coupled_model, "InputError unless consistent.");

  py::class_<SavedState>(m, "SavedState",
                         "A complete state of a Simulation: everything that influences the "
                         "future of the run (time, DAE state and derivative, commands and "
                         "malfunctions, a pending command change, the tanks' gates, the stop "
                         "conditions, the output and sample clocks, the inner solves' warm "
                         "starts, the built-in controller's state, the monitors): restore() "
                         "continues from it. Picklable (version 4; versions 2 and 3 still "
                         "load, without what they lack), so a digital twin can keep it on disk.")
      .def_readonly("version", &SavedState::version,
                    "4; 2 or 3 when read from an older pickle (see Simulation.restore)")
      .def_readonly("time", &SavedState::time, "s")
      .def_readonly("y", &SavedState::y, "DAE state")
      .def_readonly("yp", &SavedState::yp, "its derivative")
      .def_readonly("next_sample", &SavedState::next_sample, "the controller's next sample (s)")
      .def_readonly("samples", &SavedState::samples, "the built-in controller's samples so far")
      .def_readonly("commands_changed", &SavedState::commands_changed,
                    "a command change not yet applied (IDA restarts at the next run_until)")
      .def_readonly("controller_kind", &SavedState::controller_kind,
                    "the built-in controller's kind ('' without one)")
      .def_readonly("controller_state", &SavedState::controller_state,
                    "the built-in controller's state (Controller.state)")
      .def(py::pickle(
          [](const SavedState& s) {
            const auto& c = s.commands;
            std::vector<bool> gives(s.tank_gives.begin(), s.tank_gives.end());
            std::vector<bool> takes(s.tank_takes.begin(), s.tank_takes.end());
            py::list stops;
            for (const auto& stop : s.stop_conditions) {
              stops.append(py::make_tuple(static_cast<int>(stop.quantity), stop.value));
            }
            // A state read from a version-3 pickle (or 2) stays one: it lacks version 4's parts.
            const py::tuple v3 = py::make_tuple(
                s.version >= 4 ? 4 : 3, s.time, s.y, s.yp, s.network, gives, takes,
                static_cast<int>(s.status), s.next_output,
                py::make_tuple(c.boundary_head, c.outflow_factor, c.inflow_factor,
                               c.valve_opening, c.pump_speed, c.orifice_area, c.pump_failed,
                               c.valve_stuck, c.valve_stuck_opening, c.power_loss),
                s.girder, s.next_sample, s.sample_pending);
            if (s.version < 4) return v3;
            std::vector<int> modes;
            for (auto mode : s.cranes.mode) modes.push_back(static_cast<int>(mode));
            return py::tuple(v3 + py::make_tuple(s.warm_starts, s.commands_changed, stops,
                                                 s.samples, s.controller_kind,
                                                 s.controller_state, s.monitors, s.monitor_time,
                                                 s.monitors_valid,
                                                 py::make_tuple(modes, s.cranes.target)));
          },
          [](const py::tuple& t) {
            // Version 3 adds the controller's next sample time and pending flag to version 2;
            // version 4 the warm starts, the pending command change, the stop conditions, the
            // sample count, the controller's state, the monitors and the rail cranes' commands.
            const int version = t.size() > 0 ? t[0].cast<int>() : 0;
            const bool v2 = t.size() == 11 && version == 2;
            const bool v3 = t.size() == 13 && version == 3;
            const bool v4 = t.size() == 23 && version == 4;
            if (!v2 && !v3 && !v4) {
              throw InputError(
                  "SavedState: not a pickled floatdock SavedState (version 2, 3 or 4)");
            }
            SavedState s;
            s.version = version;
            s.time = t[1].cast<double>();
            s.y = t[2].cast<Eigen::VectorXd>();
            s.yp = t[3].cast<Eigen::VectorXd>();
            s.network = t[4].cast<Eigen::VectorXd>();
            for (bool b : t[5].cast<std::vector<bool>>()) s.tank_gives.push_back(b ? 1 : 0);
            for (bool b : t[6].cast<std::vector<bool>>()) s.tank_takes.push_back(b ? 1 : 0);
            s.status = static_cast<simulation::SimulationStatus>(t[7].cast<int>());
            s.next_output = t[8].cast<double>();
            const py::tuple c = t[9].cast<py::tuple>();
            auto& in = s.commands;
            in.boundary_head = c[0].cast<Eigen::VectorXd>();
            in.outflow_factor = c[1].cast<Eigen::VectorXd>();
            in.inflow_factor = c[2].cast<Eigen::VectorXd>();
            in.valve_opening = c[3].cast<Eigen::VectorXd>();
            in.pump_speed = c[4].cast<Eigen::VectorXd>();
            in.orifice_area = c[5].cast<Eigen::VectorXd>();
            in.pump_failed = c[6].cast<std::vector<bool>>();
            in.valve_stuck = c[7].cast<std::vector<bool>>();
            in.valve_stuck_opening = c[8].cast<Eigen::VectorXd>();
            in.power_loss = c[9].cast<bool>();
            s.girder = t[10].cast<Eigen::VectorXd>();
            if (v3 || v4) {
              s.next_sample = t[11].cast<double>();
              s.sample_pending = t[12].cast<bool>();
            }
            if (v4) {
              s.warm_starts = t[13].cast<Eigen::VectorXd>();
              s.commands_changed = t[14].cast<bool>();
              for (const auto& item : t[15].cast<py::list>()) {
                const auto stop = item.cast<py::tuple>();
                const int quantity = stop[0].cast<int>();
                if (quantity < 0 || quantity > static_cast<int>(StopQuantity::kBlockLoadFraction)) {
                  throw InputError("SavedState: stop condition quantity " +
                                   std::to_string(quantity) + " unknown");
                }
                s.stop_conditions.push_back(
                    {static_cast<StopQuantity>(quantity), stop[1].cast<double>()});
              }
              s.samples = t[16].cast<long>();
              s.controller_kind = t[17].cast<std::string>();
              s.controller_state = t[18].cast<std::vector<double>>();
              s.monitors = t[19].cast<Eigen::VectorXd>();
              s.monitor_time = t[20].cast<double>();
              s.monitors_valid = t[21].cast<bool>();
              const py::tuple cranes = t[22].cast<py::tuple>();
              for (int mode : cranes[0].cast<std::vector<int>>()) {
                if (mode < 0 || mode > static_cast<int>(simulation::CraneMode::kFree)) {
                  throw InputError("SavedState: rail crane mode " + std::to_string(mode) +
                                   " unknown");
                }
                s.cranes.mode.push_back(static_cast<simulation::CraneMode>(mode));
              }
              s.cranes.target = cranes[1].cast<Eigen::VectorXd>();
            }
            return s;
          }));

  py::class_<Simulation>(m, "Simulation",
                         "A running coupled simulation (the step API): start, set commands, "
                         "run_until/advance, read current_outputs(), save()/restore(), "
                         "record() for the recorded outputs. Angles in degrees.")
      .def(py::init([](CoupledModel model, double relative_tolerance,
                       double absolute_tolerance_scale, double max_step,
                       const std::string& linear_solver, double output_interval,
                       long max_num_steps, double capsize_heel, double capsize_trim,
                       bool analytic_jacobian, int max_order) {
             SimulationOptions o;
             o.relative_tolerance = relative_tolerance;
             o.absolute_tolerance_scale = absolute_tolerance_scale;
             o.max_step = max_step;
             if (linear_solver == "klu") {
               o.linear_solver = simulation::LinearSolverKind::kKlu;
             } else if (linear_solver == "dense") {
               o.linear_solver = simulation::LinearSolverKind::kDense;
             } else {
               throw InputError("linear_solver '" + linear_solver + "': expected 'klu' or 'dense'");
             }
             o.output_interval = output_interval;
             o.max_num_steps = max_num_steps;
             o.capsize_heel = radians_from_degrees(capsize_heel);
             o.capsize_trim = radians_from_degrees(capsize_trim);
             o.analytic_jacobian = analytic_jacobian;
             o.max_order = max_order;
             return std::make_unique<Simulation>(std::move(model), o);
           }),
           py::arg("model"), py::kw_only(), py::arg("relative_tolerance") = 1e-6,
           py::arg("absolute_tolerance_scale") = 1.0, py::arg("max_step") = 0.0,
           py::arg("linear_solver") = "klu", py::arg("output_interval") = 10.0,
           py::arg("max_num_steps") = 200000L, py::arg("capsize_heel") = 15.0,
           py::arg("capsize_trim") = 5.0, py::arg("analytic_jacobian") = true,
           py::arg("max_order") = 5)
      .def(
          "start",
          [](Simulation& s, const Eigen::Vector3d& position, double heel, double trim, double yaw,
             const Eigen::VectorXd& volumes, const Eigen::VectorXd& valve_openings, double t0,
             const std::optional<Eigen::Vector3d>& vessel_position, double vessel_heel,
             double vessel_trim, double vessel_yaw) {
            const Eigen::Quaterniond q = core::quaternion_from_heel_trim_yaw(
                {radians_from_degrees(heel), radians_from_degrees(trim), radians_from_degrees(yaw)});
            std::optional<core::Pose> X_WS;
            if (vessel_position) {
              X_WS = core::Pose::from_position_heel_trim_yaw(
                  *vessel_position,
                  {radians_from_degrees(vessel_heel), radians_from_degrees(vessel_trim),
                   radians_from_degrees(vessel_yaw)});
            }
            s.start(t0, position, q, volumes, valve_openings * (core::kPi / 180.0), X_WS);
          },
          py::arg("position"), py::kw_only(), py::arg("heel") = 0.0, py::arg("trim") = 0.0,
          py::arg("yaw") = 0.0, py::arg("volumes"), py::arg("valve_openings"),
          py::arg("t0") = 0.0, py::arg("vessel_position") = py::none(),
          py::arg("vessel_heel") = 0.0, py::arg("vessel_trim") = 0.0, py::arg("vessel_yaw") = 0.0,
          "Start at rest: body-origin position in the earth frame (m), heel/trim/yaw (deg), tank "
          "volumes (m³), valve openings (deg; also their commands); with a vessel, its origin's "
          "earth position (m) and heel/trim/yaw (deg).")
      .def(
          "set_valve_command",
          [](Simulation& s, const py::object& valve, double opening) {
            const auto& net = s.system().model().network;
            s.set_valve_command(kind_index(net, net.valve_links, valve, "valve"),
                                radians_from_degrees(opening));
          },
          py::arg("valve"), py::arg("opening"), "Valve (name or index) command, deg (0…90).")
      .def(
          "set_pump_speed",
          [](Simulation& s, const py::object& pump, double speed) {
            const auto& net = s.system().model().network;
            s.set_pump_speed(kind_index(net, net.pump_links, pump, "pump"), speed);
          },
          py::arg("pump"), py::arg("speed"), "Relative speed (0 stopped, 1 rated).")
      .def(
          "set_pump_failed",
          [](Simulation& s, const py::object& pump, bool failed) {
            const auto& net = s.system().model().network;
            s.set_pump_failed(kind_index(net, net.pump_links, pump, "pump"), failed);
          },
          py::arg("pump"), py::arg("failed") = true)
      .def(
          "set_valve_stuck",
          [](Simulation& s, const py::object& valve, bool stuck, double opening) {
            const auto& net = s.system().model().network;
            s.set_valve_stuck(kind_index(net, net.valve_links, valve, "valve"), stuck,
                              radians_from_degrees(opening));
          },
          py::arg("valve"), py::arg("stuck"), py::arg("opening"), "Stuck at opening (deg).")
      .def("set_power_loss", &Simulation::set_power_loss, py::arg("lost") = true,
           "Every pump stops; driven rail cranes stop on their (fail-safe) brakes.")
      .def(
          "set_crane_target",
          [](Simulation& s, const py::object& crane, double target) {
            s.set_crane_target(crane_index(s.system().model(), crane), target);
          },
          py::arg("crane"), py::arg("target"),
          "Drive a rail crane (name or index) to body x `target` (m, clamped to its rail); it "
          "holds there on its brakes. InputError while the power is lost.")
      .def(
          "set_crane_brake",
          [](Simulation& s, const py::object& crane, bool released) {
            s.set_crane_brake(crane_index(s.system().model(), crane), released);
          },
          py::arg("crane"), py::arg("released"),
          "Release (True: the crane rolls free under gravity) or apply (False: it stops and "
          "holds) the brakes of a rail crane (name or index).")
      .def_property_readonly(
          "crane_modes",
          [](const Simulation& s) {
            std::vector<std::string> out;
            for (auto mode : s.system().crane_commands().mode) {
              out.push_back(simulation::to_string(mode));
            }
            return out;
          },
          "Per rail crane: 'braked', 'driven' or 'free'.")
      .def(
          "set_orifice_area",
          [](Simulation& s, const py::object& orifice, double area) {
            const auto& net = s.system().model().network;
            s.set_orifice_area(kind_index(net, net.orifice_links, orifice, "orifice"), area);
          },
          py::arg("orifice"), py::arg("area"), "Current area of a hole (m²).")
      .def(
          "set_stop_conditions",
          [](Simulation& s, const std::vector<std::pair<std::string, double>>& conditions) {
            std::vector<StopCondition> out;
            for (const auto& [name, value] : conditions) {
              const StopQuantity q = quantity_of(name);
              const bool angle = q == StopQuantity::kHeel || q == StopQuantity::kTrim;
              out.push_back({q, angle ? radians_from_degrees(value) : value});
            }
            s.set_stop_conditions(std::move(out));
          },
          py::arg("conditions"),
          "[(quantity, value)]: draft_mid/draft_aft/draft_fwd (m), heel/trim (deg).")
      .def(
          "run_until",
          [](Simulation& s, double t_end, bool record_end) {
            RunResult r;
            {
              py::gil_scoped_release release;
              r = s.run_until(t_end, record_end);
            }
            return run_result_dict(r);
          },
          py::arg("t_end"), py::arg("record_end") = true,
          "Integrate to t_end (s), recording every output time on the way (and t_end when "
          "record_end); dict(status, time, message, stop_index).")
      .def(
          "advance",
          [](Simulation& s, double dt) {
            RunResult r;
            {
              py::gil_scoped_release release;
              r = s.advance(dt);
            }
            return run_result_dict(r);
          },
          py::arg("dt"), "run_until(time + dt).")
      .def("record_now", &Simulation::record_now,
           "Record the current state unless it was the last recorded (the end of a run).")
      .def_property_readonly("time", &Simulation::time, "Current time (s).")
      .def_property_readonly(
          "status", [](const Simulation& s) { return simulation::to_string(s.status()); },
          "Terminal status, or 'running'.")
      .def_property_readonly("message", &Simulation::message)
      .def("state", &Simulation::state, "The DAE state vector now.")
      .def("state_derivative", [](const Simulation& s) { return s.save().yp; },
           "The DAE state derivative y' now.")
      .def(
          "evaluate_residual",
          [](Simulation& s, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp) {
            Eigen::VectorXd r(s.system().size());
            const int flag = s.system().residual(t, y, yp, r);
            if (flag != 0) throw InputError("residual: returned " + std::to_string(flag));
            return r;
          },
          py::arg("t"), py::arg("y"), py::arg("yp"),
          "F(t, y, y') of the DAE (checks and tests; the DAE's own units).")
      .def(
          "evaluate_jacobian",
          [](Simulation& s, double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
             double cj) {
            const int n = s.system().size();
            Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
            const int flag = s.system().dense_jacobian(t, cj, y, yp, J);
            if (flag != 0) throw InputError("jacobian: returned " + std::to_string(flag));
            return RowMatrix(J);
          },
          py::arg("t"), py::arg("y"), py::arg("yp"), py::arg("cj"),
          "The iteration matrix ∂F/∂y + cj ∂F/∂y' the engine gives IDA (dense, for checks).")
      .def_property_readonly(
          "layout",
          [](const Simulation& s) {
            const auto& l = s.system().layout();
            py::dict d;
            d["position"] = l.position;
            d["quaternion"] = l.quaternion;
            d["velocity"] = l.velocity;
            d["tanks"] = l.tanks;
            d["valves"] = l.valves;
            d["sea"] = l.sea;
            d["cranes"] = l.cranes;
            d["size"] = l.size;
            return d;
          },
          "Offsets of the blocks of the DAE state (CoupledLayout).")
      .def(
          "current_outputs", [](Simulation& s) { return outputs_dict(s.current_outputs()); },
          "The outputs (sensors) now, as a dict (angles in deg).")
      .def(
          "save",
          [](Simulation& s, bool restart) {
            SavedState saved = s.save();
            if (restart) s.restart();
            return saved;
          },
          py::arg("restart") = false,
          "Everything that influences the future of the run (SavedState).\n\n"
          "Restoring it (here or in a new simulation of the same scenario) restarts IDA at the "
          "saved time. The continuing run restarts there too when commands change then (set "
          "before or after save, or by the built-in controller's sample due then): the two "
          "continuations are then bit-identical. Saved anywhere else they agree within the "
          "integrator's tolerance, unless restart=True: this run then restarts IDA now, as "
          "the restored one will, and the two are bit-identical (at the cost of one restart).")
      .def("restore", &Simulation::restore, py::arg("saved"),
           "Continue from a saved state (of a simulation of the same scenario).\n\n"
           "A built-in controller of the same kind and parameters must be set first when the "
           "state was saved with one (its state is restored). The record keeps the outputs and "
           "events up to the saved time and drops later ones (restoring an own earlier state "
           "rewinds it); the continuation appends. A version-2 or 3 pickle restores without "
           "the warm starts, the stop conditions and the controller's state (this "
           "simulation's are kept): the continuation then agrees within the integrator's "
           "tolerance only.")
      .def("record", &record_dict, "The recorded outputs as arrays, time first.")
      .def(
          "events",
          [](const Simulation& s) {
            py::list out;
            const auto& model = s.system().model();
            for (const auto& e : s.events()) {
              py::dict d;
              d["time"] = e.time;
              d["kind"] = event_name(e.kind);
              d["index"] = e.index;
              d["direction"] = e.direction;
              d["name"] = (e.kind == EventKind::kTankEmpty || e.kind == EventKind::kTankFull) &&
                                  e.index >= 0
                              ? model.tanks[static_cast<std::size_t>(e.index)].name()
                              : std::string();
              out.append(d);
            }
            return out;
          },
          "Events in order: time, kind, index, direction (+1 rising, −1 falling), name.")
      .def(
          "statistics",
          [](const Simulation& s) {
            const auto st = s.statistics();
            py::dict d;
            d["steps"] = st.steps;
            d["residual_evaluations"] = st.residual_evaluations;
            d["jacobian_evaluations"] = st.jacobian_evaluations;
            d["linear_solver_setups"] = st.linear_solver_setups;
            d["nonlinear_iterations"] = st.nonlinear_iterations;
            d["error_test_failures"] = st.error_test_failures;
            d["nonlinear_convergence_failures"] = st.nonlinear_convergence_failures;
            d["root_function_evaluations"] = st.root_function_evaluations;
            return d;
          },
          "IDA counters of the run.")
      .def_property_readonly("tank_names",
                             [](const Simulation& s) {
                               std::vector<std::string> out;
                               for (const auto& t : s.system().model().tanks.tanks()) {
                                 out.push_back(t.name());
                               }
                               return out;
                             })
      .def_property_readonly(
          "valve_names",
          [](const Simulation& s) {
            const auto& n = s.system().model().network;
            return names_of(n, n.valve_links);
          })
      .def_property_readonly("pump_names",
                             [](const Simulation& s) {
                               const auto& n = s.system().model().network;
                               return names_of(n, n.pump_links);
                             })
      .def_property_readonly("orifice_names",
                             [](const Simulation& s) {
                               const auto& n = s.system().model().network;
                               return names_of(n, n.orifice_links);
                             })
      .def_property_readonly(
          "link_names", [](const Simulation& s) { return s.system().model().network.link_names; })
      .def_property_readonly("rope_names",
                             [](const Simulation& s) {
                               std::vector<std::string> out;
                               for (const auto& r : s.system().model().vessel_links.ropes) {
                                 out.push_back(r.name);
                               }
                               return out;
                             })
      .def_property_readonly("fender_names",
                             [](const Simulation& s) {
                               std::vector<std::string> out;
                               for (const auto& f : s.system().model().vessel_links.fenders) {
                                 out.push_back(f.name);
                               }
                               return out;
                             })
      .def_property_readonly("block_names",
                             [](const Simulation& s) {
                               std::vector<std::string> out;
                               for (const auto& b : s.system().model().blocks.blocks) {
                                 out.push_back(b.name);
                               }
                               return out;
                             })
      .def_property_readonly(
          "girder_stations", [](const Simulation& s) { return s.system().girder_stations(); },
          "The girder's stations x (m), empty without a girder.")
      .def_property_readonly(
          "girder_factorizations",
          [](const Simulation& s) { return s.system().girder_factorizations(); },
          "Numeric factorisations of the girder stiffness so far (CHOLMOD).")
      .def_property_readonly("crane_names",
                             [](const Simulation& s) {
                               std::vector<std::string> out;
                               for (const auto& c : s.system().model().cranes) {
                                 out.push_back(c.name);
                               }
                               return out;
                             })
      .def_property_readonly("has_vessel",
                             [](const Simulation& s) { return s.system().model().vessel.has_value(); })
      .def_property_readonly("line_names", [](const Simulation& s) {
        std::vector<std::string> out;
        for (const auto& l : s.system().model().mooring.lines) out.push_back(l.name);
        return out;
      });
}

}  // namespace floatdock::bindings
