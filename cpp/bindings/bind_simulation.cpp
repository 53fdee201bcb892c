// Bindings of the coupled simulation: CoupledModel, Simulation (the step API), its records.
// Angles are degrees at this boundary (docs/conventions.md); everything else SI.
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
using simulation::OutputFrame;
using simulation::OutputSpec;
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
    case EventKind::kVesselSlidOff: return "vessel_slid_off_blocks";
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

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// At this boundary angles are degrees: an output whose engine unit is "rad" is converted.
double api_factor(const OutputSpec& spec) { return spec.unit == "rad" ? 180.0 / core::kPi : 1.0; }
std::string api_unit(const OutputSpec& spec) { return spec.unit == "rad" ? "deg" : spec.unit; }

// The outputs at one time, by name and in the API's units, with their units.
struct OutputValues {
  double time = 0.0;
  py::dict values, units;
};

OutputValues output_values(const Simulation& sim, const OutputFrame& frame) {
  OutputValues out;
  out.time = sim.time();
  for (const OutputSpec& spec : sim.system().outputs().specs()) {
    const double factor = api_factor(spec);
    if (spec.dimension.empty()) {
      out.values[py::str(spec.name)] = factor * frame[spec.offset];
    } else {
      out.values[py::str(spec.name)] =
          Eigen::VectorXd(factor * frame.segment(spec.offset, spec.size));
    }
    out.units[py::str(spec.name)] = api_unit(spec);
  }
  return out;
}

// The record as arrays, time first: (time,) for a scalar output, (time, size) for the others.
py::dict record_dict(const Simulation& sim) {
  const auto& frames = sim.outputs();
  const auto n = static_cast<Eigen::Index>(frames.size());
  py::dict d;
  d["time"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(sim.output_times().data(), n));
  for (const OutputSpec& spec : sim.system().outputs().specs()) {
    const double factor = api_factor(spec);
    RowMatrix m(n, spec.size);
    for (Eigen::Index i = 0; i < n; ++i) {
      m.row(i) = factor * frames[static_cast<std::size_t>(i)].segment(spec.offset, spec.size).transpose();
    }
    if (spec.dimension.empty()) {
      d[py::str(spec.name)] = Eigen::VectorXd(m.col(0));
    } else {
      d[py::str(spec.name)] = m;
    }
  }
  return d;
}

// The declarations, as the API sees them (units in degrees for angles).
py::list output_catalog(const Simulation& sim) {
  py::list out;
  for (const OutputSpec& spec : sim.system().outputs().specs()) {
    py::dict d;
    d["name"] = spec.name;
    d["dimension"] = spec.dimension;
    d["size"] = spec.size;
    d["units"] = api_unit(spec);
    d["long_name"] = spec.long_name;
    d["convention"] = spec.convention;
    out.append(d);
  }
  return out;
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
  py::class_<OutputValues>(m, "OutputValues",
                           "The engine's outputs at one time, by name, in the API's units "
                           "(angles in degrees): a read-only mapping name -> float (one value "
                           "per time) or array (along the output's dimension), with `units` "
                           "(name -> unit) and `time` (s).")
      .def("__getitem__", [](const OutputValues& o, const std::string& name) -> py::object {
        if (!o.values.contains(name)) throw py::key_error(name);
        return o.values[py::str(name)];
      })
      .def("__contains__", [](const OutputValues& o, const std::string& name) {
        return o.values.contains(name);
      })
      .def("__iter__", [](const OutputValues& o) { return py::iter(o.values); })
      .def("__len__", [](const OutputValues& o) { return py::len(o.values); })
      .def("keys", [](const OutputValues& o) { return o.values.attr("keys")(); })
      .def("items", [](const OutputValues& o) { return o.values.attr("items")(); })
      .def("values", [](const OutputValues& o) { return o.values.attr("values")(); })
      .def("get", [](const OutputValues& o, const std::string& name, py::object fallback) {
        return o.values.contains(name) ? py::object(o.values[py::str(name)]) : fallback;
      }, py::arg("name"), py::arg("default") = py::none())
      .def_readonly("units", &OutputValues::units, "name -> unit")
      .def_readonly("time", &OutputValues::time, "s")
      .def("__repr__", [](const OutputValues& o) {
        std::string text = "OutputValues(t = " + std::to_string(o.time) + " s: ";
        int shown = 0;
        for (auto item : o.values) {
          if (shown++ == 4) break;
          text += py::str(item.first).cast<std::string>() + " = " +
                  py::repr(item.second).cast<std::string>() + " " +
                  o.units[item.first].cast<std::string>() + ", ";
        }
        return text + "… " + std::to_string(py::len(o.values)) + " outputs)";
      });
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
              out.push_back(cranes::to_string(mode));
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
          "current_outputs", [](Simulation& s) { return output_values(s, s.current_outputs()); },
          "The outputs (sensors) now, by name, in the API's units (angles in deg): an "
          "OutputValues mapping (values[name], units[name], time).")
      .def_property_readonly("output_catalog", &output_catalog,
                             "Every output the engine declares: name, dimension ('' for one "
                             "value per time), size, units, long_name, convention.")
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
           "rewinds it); the continuation appends. A state of an older version is refused.")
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
          "vessel_girder_stations",
          [](const Simulation& s) { return s.system().vessel_girder_stations(); },
          "The vessel's hull-girder stations x (m, vessel body x), empty for a rigid vessel.")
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
