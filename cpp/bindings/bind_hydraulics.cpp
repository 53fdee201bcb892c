// Python bindings of the hydraulics area (names as in C++). Angles (valve openings) are
// degrees at this boundary, radians in C++ (docs/conventions.md).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "bindings.hpp"
#include "floatdock/core/errors.hpp"
#include "floatdock/hydraulics/friction.hpp"
#include "floatdock/hydraulics/pipe_network.hpp"
#include "floatdock/hydraulics/steady_solver.hpp"

namespace py = pybind11;

namespace floatdock::bindings {
namespace {

using namespace floatdock::hydraulics;
constexpr double kDegree = 3.141592653589793 / 180.0;

Eigen::VectorXd degrees(const Eigen::VectorXd& radians) { return radians / kDegree; }
Eigen::VectorXd radians(const Eigen::VectorXd& degrees) { return degrees * kDegree; }

void check_state(const PipeNetwork& network, const Eigen::VectorXd& state) {
  if (state.size() != network.state_size()) {
    throw InputError("state: " + std::to_string(state.size()) + " entries; expected " +
                     std::to_string(network.state_size()) + " (links + junctions)");
  }
  if (!state.allFinite()) throw InputError("state: expected finite values");
}

}  // namespace

void bind_hydraulics(py::module_& m) {
  py::enum_<NodeKind>(m, "NodeKind", "What a network node is.")
      .value("junction", NodeKind::kJunction)
      .value("tank", NodeKind::kTank)
      .value("sea_chest", NodeKind::kSeaChest)
      .value("outlet", NodeKind::kOutlet);
  py::enum_<LinkKind>(m, "LinkKind", "What a network link is.")
      .value("pipe", LinkKind::kPipe)
      .value("valve", LinkKind::kValve)
      .value("check_valve", LinkKind::kCheckValve)
      .value("pump", LinkKind::kPump)
      .value("orifice", LinkKind::kOrifice);
  py::enum_<FrictionLaw>(m, "FrictionLaw", "Turbulent friction-factor formula of the pipes.")
      .value("colebrook_white", FrictionLaw::kColebrookWhite)
      .value("swamee_jain", FrictionLaw::kSwameeJain);
  py::enum_<SteadyStatus>(m, "SteadyStatus", "Outcome of a steady network solve.")
      .value("converged", SteadyStatus::kConverged)
      .value("max_iterations", SteadyStatus::kMaxIterations)
      .value("singular", SteadyStatus::kSingular)
      .value("line_search_failed", SteadyStatus::kLineSearchFailed);

  m.def(
      "darcy_friction_factor",
      [](double reynolds, double relative_roughness, FrictionLaw law) {
        require_positive("reynolds", reynolds);
        require_finite("relative_roughness", relative_roughness);
        if (relative_roughness < 0.0) {
          throw InputError("relative_roughness: " + format_number(relative_roughness) +
                           "; expected ≥ 0");
        }
        return darcy_friction_factor(reynolds, relative_roughness, law);
      },
      py::arg("reynolds"),
        py::arg("relative_roughness"),
        py::arg_v("law", FrictionLaw::kColebrookWhite, "FrictionLaw.colebrook_white"),
        "Darcy friction factor f(Re, ε/D): laminar 64/Re, C¹ transition, turbulent law.");

  py::class_<NodeSpec>(m, "NodeSpec", "A node of a network description.")
      .def(py::init([](std::string name, NodeKind kind, double entrance, double exit) {
             return NodeSpec{std::move(name), kind, entrance, exit};
           }),
           py::arg("name"), py::arg_v("kind", NodeKind::kJunction, "NodeKind.junction"),
           py::arg("entrance_loss_coefficient") = kSharpEntranceLoss,
           py::arg("exit_loss_coefficient") = kSubmergedExitLoss)
      .def_readwrite("name", &NodeSpec::name)
      .def_readwrite("kind", &NodeSpec::kind)
      .def_readwrite("entrance_loss_coefficient", &NodeSpec::entrance_loss_coefficient,
                     "boundary node: K of the flow out of it into a link (default 0.5)")
      .def_readwrite("exit_loss_coefficient", &NodeSpec::exit_loss_coefficient,
                     "boundary node: K of the flow from a link into it (default 1.0)");

  py::class_<LinkSpec>(m, "LinkSpec",
                       "A link of a network description (SI units; valve openings in degrees).")
      .def(py::init<>())
      .def_readwrite("name", &LinkSpec::name)
      .def_readwrite("kind", &LinkSpec::kind)
      .def_readwrite("from_node", &LinkSpec::from, "upstream node (positive flow from → to)")
      .def_readwrite("to_node", &LinkSpec::to, "downstream node")
      .def_readwrite("diameter", &LinkSpec::diameter, "m")
      .def_readwrite("length", &LinkSpec::length, "m")
      .def_readwrite("roughness", &LinkSpec::roughness, "m")
      .def_readwrite("loss_coefficient", &LinkSpec::loss_coefficient, "K")
      .def_property(
          "valve_opening",
          [](const LinkSpec& s) {
            return degrees(Eigen::Map<const Eigen::VectorXd>(s.valve_opening.data(),
                                                             s.valve_opening.size()));
          },
          [](LinkSpec& s, const Eigen::VectorXd& deg) {
            const Eigen::VectorXd rad = radians(deg);
            s.valve_opening.assign(rad.data(), rad.data() + rad.size());
          },
          "valve table openings, deg (90 = fully open)")
      .def_readwrite("valve_loss_coefficient", &LinkSpec::valve_loss_coefficient,
                     "K at each table opening")
      .def_readwrite("shutoff_head", &LinkSpec::shutoff_head, "pump H0, m")
      .def_readwrite("head_linear", &LinkSpec::head_linear, "pump a1, s/m²")
      .def_readwrite("head_quadratic", &LinkSpec::head_quadratic, "pump a2, s²/m⁵ (< 0)")
      .def_readwrite("rated_flow", &LinkSpec::rated_flow, "pump rated flow, m³/s")
      .def_readwrite("max_flow", &LinkSpec::max_flow,
                     "pump run-out flow at rated speed, m³/s (None: 1.2 × rated flow)")
      .def_readwrite("npsh_required", &LinkSpec::npsh_required,
                     "pump NPSH required at the rated point, m (None: the default rule; 0: "
                     "not checked)")
      .def_readwrite("position", &LinkSpec::position, "pump impeller position, body frame, m")
      .def_readwrite("discharge_coefficient", &LinkSpec::discharge_coefficient, "orifice C_d")
      .def_readwrite("area", &LinkSpec::area, "orifice nominal area, m²");

  py::class_<NetworkOptions>(m, "NetworkOptions", "Constants and regularisation of the laws.")
      .def(py::init<>())
      .def_readwrite("friction_law", &NetworkOptions::friction_law)
      .def_readwrite("kinematic_viscosity", &NetworkOptions::kinematic_viscosity, "m²/s")
      .def_readwrite("g", &NetworkOptions::g, "m/s²")
      .def_readwrite("regularisation_velocity", &NetworkOptions::regularisation_velocity, "m/s")
      .def_readwrite("pump_regularisation_fraction", &NetworkOptions::pump_regularisation_fraction,
                     "pumps' Q_ε / rated flow")
      .def_readwrite("check_valve_band", &NetworkOptions::check_valve_band, "m")
      .def_readwrite("gate_band", &NetworkOptions::gate_band, "m")
      .def_readwrite("closed_link_conductance", &NetworkOptions::closed_link_conductance,
                     "m²/s")
      .def_readwrite("density", &NetworkOptions::density, "kg/m³ (NPSH)")
      .def_readwrite("atmospheric_pressure", &NetworkOptions::atmospheric_pressure, "Pa")
      .def_readwrite("vapour_pressure", &NetworkOptions::vapour_pressure, "Pa")
      .def_readwrite("limit_band", &NetworkOptions::limit_band,
                     "ε of the pump limits' smooth minima, fraction of n² H₀");

  py::class_<NetworkSpec>(m, "NetworkSpec", "Nodes, links and options of a network.")
      .def(py::init<>())
      .def_readwrite("nodes", &NetworkSpec::nodes)
      .def_readwrite("links", &NetworkSpec::links)
      .def_readwrite("options", &NetworkSpec::options);

  py::class_<PipeNetwork>(m, "PipeNetwork",
                          "The immutable network model (build with build_pipe_network).")
      .def_readonly("options", &PipeNetwork::options)
      .def_readonly("node_names", &PipeNetwork::node_names)
      .def_readonly("node_kinds", &PipeNetwork::node_kinds)
      .def_readonly("link_names", &PipeNetwork::link_names)
      .def_property_readonly("link_kinds",
                             [](const PipeNetwork& n) {
                               std::vector<LinkKind> kinds;
                               for (const auto& l : n.links) kinds.push_back(l.kind);
                               return kinds;
                             })
      .def_property_readonly("junction_names",
                             [](const PipeNetwork& n) {
                               std::vector<std::string> names;
                               for (int i : n.junction_nodes) names.push_back(n.node_names[i]);
                               return names;
                             })
      .def_property_readonly("boundary_names",
                             [](const PipeNetwork& n) {
                               std::vector<std::string> names;
                               for (int i : n.boundary_nodes) names.push_back(n.node_names[i]);
                               return names;
                             })
      .def_property_readonly("valve_names",
                             [](const PipeNetwork& n) {
                               std::vector<std::string> names;
                               for (int i : n.valve_links) names.push_back(n.link_names[i]);
                               return names;
                             })
      .def_property_readonly("pump_names",
                             [](const PipeNetwork& n) {
                               std::vector<std::string> names;
                               for (int i : n.pump_links) names.push_back(n.link_names[i]);
                               return names;
                             })
      .def_property_readonly("orifice_names",
                             [](const PipeNetwork& n) {
                               std::vector<std::string> names;
                               for (int i : n.orifice_links) names.push_back(n.link_names[i]);
                               return names;
                             })
      .def_property_readonly("node_count", &PipeNetwork::node_count)
      .def_property_readonly("link_count", &PipeNetwork::link_count)
      .def_property_readonly("junction_count", &PipeNetwork::junction_count)
      .def_property_readonly("boundary_count", &PipeNetwork::boundary_count)
      .def_property_readonly("state_size", &PipeNetwork::state_size)
      .def_readonly("column_starts", &PipeNetwork::column_starts)
      .def_readonly("row_indices", &PipeNetwork::row_indices)
      .def_readonly("pump_rated_flow", &PipeNetwork::pump_rated_flow, "m³/s")
      .def_readonly("pump_max_flow", &PipeNetwork::pump_max_flow, "run-out flow, m³/s")
      .def_readonly("pump_npsh_required", &PipeNetwork::pump_npsh_required,
                    "NPSH required at the rated point, m")
      .def_readonly("pump_position", &PipeNetwork::pump_position, "body frame, m")
      .def_readonly("boundary_entrance_loss", &PipeNetwork::boundary_entrance_loss)
      .def_readonly("boundary_exit_loss", &PipeNetwork::boundary_exit_loss)
      .def_readonly("boundary_column_starts", &PipeNetwork::boundary_column_starts)
      .def_readonly("boundary_row_indices", &PipeNetwork::boundary_row_indices)
      .def("node_index", &PipeNetwork::node_index, py::arg("name"))
      .def("link_index", &PipeNetwork::link_index, py::arg("name"));

  m.def("build_pipe_network", &build_pipe_network, py::arg("spec"),
        "Validate a NetworkSpec and build the model (InputError → ValueError on bad input).");

  py::class_<NetworkInputs>(m, "NetworkInputs",
                            "Inputs of one evaluation: boundary heads (m, earth frame), in/out "
                            "flow factors [0, 1], valve openings (deg), pump speeds, orifice "
                            "areas (m²), malfunctions.")
      .def(py::init(&default_inputs), py::arg("network"))
      .def_readwrite("boundary_head", &NetworkInputs::boundary_head)
      .def_readwrite("outflow_factor", &NetworkInputs::outflow_factor)
      .def_readwrite("inflow_factor", &NetworkInputs::inflow_factor)
      .def_property(
          "valve_opening", [](const NetworkInputs& in) { return degrees(in.valve_opening); },
          [](NetworkInputs& in, const Eigen::VectorXd& deg) { in.valve_opening = radians(deg); },
          "commanded openings, deg (0 closed, 90 open)")
      .def_property(
          "valve_stuck_opening",
          [](const NetworkInputs& in) { return degrees(in.valve_stuck_opening); },
          [](NetworkInputs& in, const Eigen::VectorXd& deg) {
            in.valve_stuck_opening = radians(deg);
          },
          "openings of stuck valves, deg")
      .def_readwrite("pump_speed", &NetworkInputs::pump_speed)
      .def_readwrite("orifice_area", &NetworkInputs::orifice_area)
      .def_readwrite("pump_failed", &NetworkInputs::pump_failed)
      .def_readwrite("valve_stuck", &NetworkInputs::valve_stuck)
      .def_readwrite("power_loss", &NetworkInputs::power_loss)
      .def_readwrite("pump_elevation", &NetworkInputs::pump_elevation,
                     "per pump: impeller elevation in the earth frame, m")
      .def("check", [](const NetworkInputs& in, const PipeNetwork& n) { check_inputs(n, in); },
           py::arg("network"), "Raise ValueError unless the inputs fit the network.");

  m.def(
      "network_residual",
      [](const PipeNetwork& n, const NetworkInputs& in, const Eigen::VectorXd& x) {
        check_inputs(n, in);
        check_state(n, x);
        NetworkWorkspace ws(n);
        Eigen::VectorXd r(n.state_size());
        network_residual(n, ws, in, x, r);
        return r;
      },
      py::arg("network"), py::arg("inputs"), py::arg("state"),
      "Residual rows [links; junctions] at state [Q; h].");
  m.def(
      "network_jacobian",
      [](const PipeNetwork& n, const NetworkInputs& in, const Eigen::VectorXd& x) {
        check_inputs(n, in);
        check_state(n, x);
        NetworkWorkspace ws(n);
        Eigen::VectorXd r(n.state_size()), values(n.jacobian_nonzeros());
        network_residual_jacobian(n, ws, in, x, r, values);
        return values;
      },
      py::arg("network"), py::arg("inputs"), py::arg("state"),
      "Jacobian values in the order of network.column_starts / row_indices (CSC).");
  m.def(
      "network_boundary_jacobian",
      [](const PipeNetwork& n, const NetworkInputs& in, const Eigen::VectorXd& x) {
        check_inputs(n, in);
        check_state(n, x);
        NetworkWorkspace ws(n);
        Eigen::VectorXd values(n.boundary_row_indices.size());
        network_boundary_jacobian(n, ws, in, x, values);
        return values;
      },
      py::arg("network"), py::arg("inputs"), py::arg("state"),
      "∂r/∂(boundary heads) in the order of boundary_column_starts / boundary_row_indices.");
  m.def(
      "pump_heads",
      [](const PipeNetwork& n, const NetworkInputs& in, const Eigen::VectorXd& x) {
        check_inputs(n, in);
        check_state(n, x);
        Eigen::VectorXd h(n.pump_count());
        pump_heads(n, in, x, h);
        return h;
      },
      py::arg("network"), py::arg("inputs"), py::arg("state"),
      "Pump heads H_eff, m: the head each pump gives (its curve less what its limits take).");
  m.def(
      "pump_conditions",
      [](const PipeNetwork& n, const NetworkInputs& in, const Eigen::VectorXd& x) {
        check_inputs(n, in);
        check_state(n, x);
        const int np = n.pump_count();
        Eigen::VectorXd available(np), required(np), runout(np), cavitating(np);
        pump_conditions(n, in, x, available, required, runout, cavitating);
        py::dict out;
        out["npsh_available"] = available;
        out["npsh_required"] = required;
        out["runout"] = runout;
        out["cavitating"] = cavitating;
        return out;
      },
      py::arg("network"), py::arg("inputs"), py::arg("state"),
      "Per pump: npsh_available, npsh_required (m), runout and cavitating (1/0), as a dict.");
  m.def("default_npsh_required", &default_npsh_required, py::arg("rated_flow"),
        "NPSH_R (m) of the default rule (n √Q_r / S)^(4/3), n = 1450 rpm, S = 165.");
  m.def(
      "boundary_inflows",
      [](const PipeNetwork& n, const Eigen::VectorXd& x) {
        check_state(n, x);
        Eigen::VectorXd q(n.boundary_count());
        boundary_inflows(n, x, q);
        return q;
      },
      py::arg("network"), py::arg("state"),
      "Net inflow into each boundary node, m³/s (+ into the tank / sea).");
  m.def(
      "node_heads",
      [](const PipeNetwork& n, const NetworkInputs& in, const Eigen::VectorXd& x) {
        check_inputs(n, in);
        check_state(n, x);
        Eigen::VectorXd h(n.node_count());
        node_heads(n, in, x, h);
        return h;
      },
      py::arg("network"), py::arg("inputs"), py::arg("state"), "Head at every node, m.");
  m.def(
      "initial_state",
      [](const PipeNetwork& n, const NetworkInputs& in) {
        check_inputs(n, in);
        Eigen::VectorXd x(n.state_size());
        initial_state(n, in, x);
        return x;
      },
      py::arg("network"), py::arg("inputs"), "A cold starting state [Q; h].");

  py::class_<SteadyOptions>(m, "SteadyOptions", "Controls of the steady Newton solve.")
      .def(py::init<>())
      .def_readwrite("max_iterations", &SteadyOptions::max_iterations)
      .def_readwrite("tolerance", &SteadyOptions::tolerance, "on the scaled residual, m")
      .def_readwrite("continuity_scale", &SteadyOptions::continuity_scale, "s/m²")
      .def_readwrite("flow_tolerance", &SteadyOptions::flow_tolerance,
                     "on the estimated flow error, relative to |Q| + Q_ε")
      .def_readwrite("head_tolerance", &SteadyOptions::head_tolerance,
                     "on the estimated head error, m");
  py::class_<SteadyReport>(m, "SteadyReport", "Report of a steady solve.")
      .def_readonly("status", &SteadyReport::status)
      .def_readonly("message", &SteadyReport::message)
      .def_readonly("iterations", &SteadyReport::iterations)
      .def_readonly("residual_norm", &SteadyReport::residual_norm)
      .def_property_readonly("converged", [](const SteadyReport& r) {
        return r.status == SteadyStatus::kConverged;
      });
  py::class_<SteadySolution>(m, "SteadySolution", "A steady report and the state [Q; h].")
      .def_readonly("report", &SteadySolution::report)
      .def_readonly("state", &SteadySolution::state);
  py::class_<SteadySolver>(m, "SteadySolver",
                           "Newton solver bound to a network (keeps its factorisation).")
      .def(py::init<const PipeNetwork&>(), py::arg("network"), py::keep_alive<1, 2>())
      .def(
          "solve",
          [](SteadySolver& solver, const NetworkInputs& in, const Eigen::VectorXd& state,
             const SteadyOptions& options) {
            SteadySolution solution;
            solution.state = state;
            {
              py::gil_scoped_release release;
              solution.report = solver.solve(in, solution.state, options);
            }
            return solution;
          },
          py::arg("inputs"), py::arg("state"),
          py::arg_v("options", SteadyOptions(), "SteadyOptions()"),
          "Solve from `state` (warm start); returns a SteadySolution.")
      .def(
          "solve_in_place",
          [](SteadySolver& solver, const NetworkInputs& in,
             Eigen::Ref<Eigen::VectorXd> state, const SteadyOptions& options) {
            py::gil_scoped_release release;
            return solver.solve(in, state, options);
          },
          py::arg("inputs"), py::arg("state").noconvert(),
          py::arg_v("options", SteadyOptions(), "SteadyOptions()"),
          "Solve from `state` (a writable contiguous float64 array of state_size, the warm "
          "start), overwritten by the solution [Q; h] as C++ SteadySolver::solve does; returns "
          "the SteadyReport. No copies: the fast path for repeated solves.");
  m.def("solve_steady", [](const PipeNetwork& n, const NetworkInputs& in,
                           const std::optional<Eigen::VectorXd>& initial,
                           const SteadyOptions& options) {
          return solve_steady(n, in, initial.value_or(Eigen::VectorXd()), options);
        },
        py::arg("network"), py::arg("inputs"), py::arg("initial_state") = py::none(),
        py::arg_v("options", SteadyOptions(), "SteadyOptions()"),
        "One-shot steady solve (cold start from initial_state() when none is given).");
}

}  // namespace floatdock::bindings
