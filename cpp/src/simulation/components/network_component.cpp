#include "floatdock/simulation/components/network_component.hpp"

#include <algorithm>
#include <cmath>

#include "floatdock/core/errors.hpp"
#include "floatdock/core/rotation.hpp"

namespace floatdock::simulation {

namespace {

// C¹ step: 0 for u ≤ 0, 1 for u ≥ 1, 3u² − 2u³ between (a sea chest emerging).
double smooth_step(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 1.0;
  return u * u * (3.0 - 2.0 * u);
}

}  // namespace

NetworkComponent::NetworkComponent(const CoupledModel& model, CouplingContext& context)
    : model_(model), context_(context), steady_(model.network) {
  const auto& net = model.network;
  commands_ = hydraulics::default_inputs(net);
  commands_.pump_speed.setZero();
  commands_.valve_opening.setZero();
  inputs_ = commands_;
  // Tight: the flows' noise must stay far below the Jacobian's difference steps.
  options_.tolerance = 1e-12;
  options_.max_iterations = 50;
  x_.setZero(net.state_size());
  base_.setZero(net.state_size());
  boundary_inflow_.resize(net.boundary_count());
  context.commands = &commands_;
  context.network_inputs = &inputs_;
  context.tank_inflow.setZero(static_cast<Eigen::Index>(model.tanks.size()));
}

void NetworkComponent::absolute_tolerances(Eigen::Ref<Eigen::VectorXd> atol) const {
  atol[offset()] = 1e-3;  // m³
}

void NetworkComponent::pattern(PatternBuilder& pattern) const {
  // The flows depend on the dock's pose (sea heads, tank levels), on every tank (levels) and on
  // every valve: the tank rows and the sea row see all of them.
  const CoupledLayout& l = context_.layout;
  auto reach = [&](int begin, int end) {
    pattern.add_block(l.tanks, l.tanks + l.tank_count, begin, end);
    pattern.add_block(offset(), offset() + 1, begin, end);
  };
  reach(l.position, l.position + 7);
  reach(l.tanks, l.tanks + l.tank_count);
  reach(l.valves, l.valves + l.valve_count);
  pattern.add(offset(), offset());
}

void NetworkComponent::prepare_inputs(const CouplingContext& c,
                                      const Eigen::Ref<const Eigen::VectorXd>& y) {
  hydraulics::NetworkInputs& in = inputs_;
  // Commands and malfunctions (same sizes: assignment does not allocate).
  in.pump_speed = commands_.pump_speed;
  in.orifice_area = commands_.orifice_area;
  in.valve_stuck_opening = commands_.valve_stuck_opening;
  for (std::size_t i = 0; i < in.pump_failed.size(); ++i) in.pump_failed[i] = commands_.pump_failed[i];
  for (std::size_t i = 0; i < in.valve_stuck.size(); ++i) in.valve_stuck[i] = commands_.valve_stuck[i];
  in.power_loss = commands_.power_loss;
  // The valves open as far as their actuators are.
  const double seal = model_.valve_seal_angle, quarter = 0.5 * core::kPi;
  const int valves = c.layout.valves;
  for (int v = 0; v < c.layout.valve_count; ++v) {
    const double disc = (y[valves + v] - seal) * quarter / (quarter - seal);
    in.valve_opening[v] = std::clamp(disc, 0.0, quarter);
  }
  // Boundary heads and in/outflow factors from the tanks and the pose.
  const auto& net = model_.network;
  const Eigen::Vector3d p = y.segment<3>(c.layout.position);
  for (int b = 0; b < net.boundary_count(); ++b) {
    const BoundaryBinding& binding = model_.boundaries[static_cast<std::size_t>(b)];
    if (binding.kind == BoundaryKind::kTank) {
      const auto j = static_cast<std::size_t>(binding.tank);
      in.boundary_head[b] = (*c.water)[j].level;
      in.outflow_factor[b] = (*c.tank_gives)[j] ? 1.0 : 0.0;
      in.inflow_factor[b] = (*c.tank_takes)[j] ? 1.0 : 0.0;
    } else {
      const double z = (c.dock->R_WB * binding.p_DN_D).z() + p.z();
      in.boundary_head[b] = std::max(z, 0.0);
      in.outflow_factor[b] = smooth_step(-z / model_.sea_chest_band);
      in.inflow_factor[b] = 1.0;
    }
  }
  // The pumps' elevations in the earth frame (their NPSH available: the pump_npsh outputs).
  for (int k = 0; k < net.pump_count(); ++k) {
    const auto& q = net.pump_position[static_cast<std::size_t>(k)];
    in.pump_elevation[k] = (c.dock->R_WB * Eigen::Vector3d(q[0], q[1], q[2])).z() + p.z();
  }
}

void NetworkComponent::publish_flows(CouplingContext& c) {
  hydraulics::boundary_inflows(model_.network, x_, boundary_inflow_);
  double sea = 0.0;  // Σ Q into the sea nodes
  for (int b = 0; b < model_.network.boundary_count(); ++b) {
    const BoundaryBinding& binding = model_.boundaries[static_cast<std::size_t>(b)];
    if (binding.kind == BoundaryKind::kTank) {
      c.tank_inflow[binding.tank] = boundary_inflow_[b];
    } else {
      sea += boundary_inflow_[b];
    }
  }
  c.sea_inflow = sea;
}

bool NetworkComponent::solve_here(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y) {
  prepare_inputs(c, y);
  report_ = steady_.solve(inputs_, x_, options_);
  publish_flows(c);
  return report_.status == hydraulics::SteadyStatus::kConverged;
}

bool NetworkComponent::solve(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                             const Eigen::Ref<const Eigen::VectorXd>& /*yp*/) {
  return solve_here(c, y);
}

bool NetworkComponent::resolve_network(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y) {
  x_ = base_;
  return solve_here(c, y);
}

bool NetworkComponent::start(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                             std::string& message) {
  prepare_inputs(c, y);
  hydraulics::initial_state(model_.network, inputs_, x_);
  return solve_at(c, y, message);
}

bool NetworkComponent::solve_at(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                                std::string& message) {
  if (!solve_here(c, y)) {
    message = "network steady solve: " + report_.message;
    x_ = base_;
    return false;
  }
  base_ = x_;
  message.clear();
  return true;
}

void NetworkComponent::set_solution(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != base_.size() || !x.allFinite()) {
    throw InputError("network state: " + std::to_string(x.size()) + " finite values expected " +
                     std::to_string(base_.size()));
  }
  x_ = x;
  base_ = x;
}

void NetworkComponent::rows(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                            const Eigen::Ref<const Eigen::VectorXd>& yp,
                            Eigen::Ref<Eigen::VectorXd> r) {
  r[offset()] = yp[offset()] + c.sea_inflow;
}

void NetworkComponent::analytic_jacobian(CouplingContext& /*c*/, double cj,
                                         const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                                         Eigen::Ref<Eigen::MatrixXd> J) const {
  J(offset(), offset()) += cj;
}

// Saved: the commands and malfunctions, then the base and the current iterate.
std::vector<double> NetworkComponent::save() const {
  std::vector<double> out;
  auto put = [&](const Eigen::VectorXd& v) { out.insert(out.end(), v.data(), v.data() + v.size()); };
  auto flags = [&](const std::vector<bool>& v) {
    for (bool b : v) out.push_back(b ? 1.0 : 0.0);
  };
  const auto& c = commands_;
  put(c.boundary_head);
  put(c.outflow_factor);
  put(c.inflow_factor);
  put(c.valve_opening);
  put(c.pump_speed);
  put(c.orifice_area);
  flags(c.pump_failed);
  flags(c.valve_stuck);
  put(c.valve_stuck_opening);
  out.push_back(c.power_loss ? 1.0 : 0.0);
  put(base_);
  put(x_);
  return out;
}

void NetworkComponent::restore(const std::vector<double>& values) {
  hydraulics::NetworkInputs c = commands_;
  const auto expected = static_cast<std::size_t>(
      3 * c.boundary_head.size() + c.valve_opening.size() + c.pump_speed.size() +
      c.orifice_area.size() + static_cast<Eigen::Index>(c.pump_failed.size()) +
      static_cast<Eigen::Index>(c.valve_stuck.size()) + c.valve_stuck_opening.size() + 1 +
      2 * base_.size());
  if (values.size() != expected) {
    throw InputError("saved network: " + std::to_string(values.size()) + " values; expected " +
                     std::to_string(expected) + " (a state of the same network)");
  }
  std::size_t k = 0;
  auto get = [&](Eigen::VectorXd& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = values[k++];
  };
  auto flags = [&](std::vector<bool>& v) {
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = values[k++] != 0.0;
  };
  get(c.boundary_head);
  get(c.outflow_factor);
  get(c.inflow_factor);
  get(c.valve_opening);
  get(c.pump_speed);
  get(c.orifice_area);
  flags(c.pump_failed);
  flags(c.valve_stuck);
  get(c.valve_stuck_opening);
  c.power_loss = values[k++] != 0.0;
  Eigen::VectorXd base = base_, current = x_;
  get(base);
  get(current);
  hydraulics::check_inputs(model_.network, c);  // InputError, nothing changed yet
  if (!base.allFinite() || !current.allFinite()) {
    throw InputError("saved network: the solution is not finite");
  }
  commands_ = c;
  base_ = base;
  x_ = current;
}

void NetworkComponent::declare_outputs(OutputCatalog& catalog) {
  const auto& net = model_.network;
  const int pumps = net.pump_count();
  out_pump_ = catalog.vector("pump_flow", "pump", pumps, "m3/s", "flow through the pump");
  catalog.vector("pump_head", "pump", pumps, "m", "head of the pump");
  catalog.vector("pump_speed", "pump", pumps, "1", "effective relative pump speed",
                 "0 stopped, 1 rated");
  catalog.vector("pump_running", "pump", pumps, "bool", "pump running (effective speed > 0)");
  catalog.vector("pump_npsh_available", "pump", pumps, "m",
                 "net positive suction head available at the pump's inlet");
  catalog.vector("pump_npsh_required", "pump", pumps, "m",
                 "net positive suction head the pump requires at its flow and speed");
  catalog.vector("pump_cavitating", "pump", pumps, "bool",
                 "pump cavitating: its flow held where NPSH available = required");
  catalog.vector("pump_runout", "pump", pumps, "bool",
                 "pump at its run-out: its flow held at speed × max_flow, the curve's end");
  out_link_ = catalog.vector("link_flow", "link", net.link_count(), "m3/s",
                             "flow through the pipe-network link");
  out_sea_ = catalog.scalar("water_from_sea", "m3",
                            "net volume of water taken in from the sea since the start");
}

void NetworkComponent::outputs(CouplingContext& /*c*/, const Eigen::Ref<const Eigen::VectorXd>& y,
                               const Eigen::Ref<const Eigen::VectorXd>& /*yp*/, OutputFrame& frame) {
  const auto& net = model_.network;
  const int pumps = net.pump_count();
  frame.segment(out_link_, net.link_count()) = x_.head(net.link_count());
  hydraulics::pump_heads(net, inputs_, x_, frame.segment(out_pump_ + pumps, pumps));
  for (int k = 0; k < pumps; ++k) {
    frame[out_pump_ + k] = x_[net.pump_links[static_cast<std::size_t>(k)]];
    const double speed = hydraulics::effective_pump_speed(inputs_, k);
    frame[out_pump_ + 2 * pumps + k] = speed;
    frame[out_pump_ + 3 * pumps + k] = speed > 0.0 ? 1.0 : 0.0;
  }
  hydraulics::pump_conditions(net, inputs_, x_, frame.segment(out_pump_ + 4 * pumps, pumps),
                              frame.segment(out_pump_ + 5 * pumps, pumps),
                              frame.segment(out_pump_ + 7 * pumps, pumps),
                              frame.segment(out_pump_ + 6 * pumps, pumps));
  frame[out_sea_] = y[offset()];
}

}  // namespace floatdock::simulation
