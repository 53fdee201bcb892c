#include "floatdock/simulation/coupled_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "floatdock/core/errors.hpp"
#include "floatdock/core/quaternion_kinematics.hpp"
#include "floatdock/core/rotation.hpp"
#include "floatdock/hydraulics/steady_solver.hpp"
#include "floatdock/hydrostatics/hull_hydrostatics.hpp"

namespace floatdock::simulation {

using dynamics::Matrix6d;
using dynamics::Vector6d;
using hydrostatics::FloatingPose;

namespace {

// C¹ step: 0 for u ≤ 0, 1 for u ≥ 1, 3u² − 2u³ between (a sea chest emerging).
double smooth_step(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 1.0;
  return u * u * (3.0 - 2.0 * u);
}

}  // namespace

// Everything one residual evaluation needs, sized once.
struct CoupledSystem::Workspace {
  explicit Workspace(const CoupledModel& model)
      : dock(model.dock.sections),
        tanks(model.tanks),
        mooring(model.mooring),
        links(model.vessel_links),
        blocks(model.blocks),
        network(model.network),
        steady(model.network),
        volumes(static_cast<Eigen::Index>(model.tanks.size())),
        no_offsets(0) {
    if (model.vessel) vessel.emplace(model.vessel->body.sections);
    const auto cranes = static_cast<Eigen::Index>(model.cranes.size());
    rail.resize(model.cranes.size());
    rail_x.setZero(cranes);
    rail_m.setZero(cranes);
    for (std::size_t i = 0; i < model.cranes.size(); ++i) {
      rail[i].mass = model.cranes[i].mass;
      rail[i].p_BC_B = model.cranes[i].p_DC_D;
      rail_m[static_cast<Eigen::Index>(i)] = model.cranes[i].mass;
    }
    if (model.girder && model.girder->coupling != GirderCoupling::kNone) {
      girder.emplace(*model.girder, model.dock.sections.stations, model.tanks, model.blocks,
                     cranes);
      girder_base = girder->deflection();
    }
  }

  FloatingBodyState dock;
  std::optional<FloatingBodyState> vessel;
  hydrostatics::TankSetWorkspace tanks;
  mooring::MooringLineSetWorkspace mooring;
  mooring::DockVesselLinksWorkspace links;
  contact::DockingBlocksWorkspace blocks;
  contact::DockingBlockLoads block_loads;
  hydraulics::NetworkWorkspace network;
  hydraulics::SteadySolver steady;
  Eigen::VectorXd volumes;     // clamped tank volumes (m³)
  Eigen::VectorXd no_offsets;  // empty: no deflection
  mooring::MooringLoad mooring_load;
  mooring::DockVesselLoads link_loads;
  // Network scratch.
  hydraulics::NetworkInputs inputs;  // commands + actuator positions + boundary heads
  hydraulics::SteadyOptions steady_options;
  Eigen::VectorXd net_x;       // the network's solution [Q; h]: warm start of the next solve
  Eigen::VectorXd net_x_base;  // the solution at the Jacobian's base point
  Eigen::VectorXd boundary_inflow;
  hydraulics::SteadyReport steady_report;
  // Jacobian scratch.
  Eigen::MatrixXd J;           // dense n × n
  Eigen::VectorXd r0, r1, y1;  // residual at y, perturbed residual, perturbed state
  hydrostatics::TankState saved_tank;
  // The girder (PHYSICS.md §9) and, for two-way coupling, the deflection at the last accepted
  // residual (the warm start, restored like the network's solution).
  std::optional<GirderSolver> girder;
  Eigen::VectorXd girder_base;
  // The rail cranes at the current evaluation (positions and rates from y, y').
  std::vector<RailPointMass> rail;
  Eigen::VectorXd rail_x, rail_m;
};

const char* to_string(CraneMode mode) {
  switch (mode) {
    case CraneMode::kBraked: return "braked";
    case CraneMode::kDriven: return "driven";
    case CraneMode::kFree: return "free";
  }
  return "unknown";
}

CoupledSystem::CoupledSystem(CoupledModel model) : model_(std::move(model)) {
  validate_coupled_model(model_);
  const auto& net = model_.network;
  layout_.tank_count = static_cast<int>(model_.tanks.size());
  layout_.valve_count = net.valve_count();
  layout_.network_size = net.state_size();
  layout_.bodies = model_.vessel ? 2 : 1;
  layout_.vessel = model_.vessel ? 13 : -1;
  layout_.tanks = 13 * layout_.bodies;
  layout_.valves = layout_.tanks + layout_.tank_count;
  layout_.sea = layout_.valves + layout_.valve_count;
  layout_.crane_count = static_cast<int>(model_.cranes.size());
  layout_.cranes = layout_.sea + 1;
  layout_.size = layout_.cranes + 2 * layout_.crane_count;
  crane_commands_.mode.assign(model_.cranes.size(), CraneMode::kBraked);
  crane_commands_.target.resize(layout_.crane_count);
  for (int i = 0; i < layout_.crane_count; ++i) {
    crane_commands_.target[i] = model_.cranes[static_cast<std::size_t>(i)].p_DC_D.x();
  }
  commands_ = hydraulics::default_inputs(net);
  commands_.pump_speed.setZero();
  commands_.valve_opening.setZero();
  ws_ = std::make_unique<Workspace>(model_);
  ws_->inputs = commands_;
  // Tight: the flows' noise must stay far below the Jacobian's difference steps.
  ws_->steady_options.tolerance = 1e-12;
  ws_->steady_options.max_iterations = 50;
  tank_gives_.assign(static_cast<std::size_t>(layout_.tank_count), 1);
  tank_takes_.assign(static_cast<std::size_t>(layout_.tank_count), 1);
  const int n = layout_.size;
  ws_->net_x.setZero(layout_.network_size);
  ws_->net_x_base.setZero(layout_.network_size);
  ws_->boundary_inflow.resize(net.boundary_count());
  ws_->J.setZero(n, n);
  ws_->r0.resize(n);
  ws_->r1.resize(n);
  ws_->y1.resize(n);
  build_pattern();
}

CoupledSystem::~CoupledSystem() = default;

// --- the state of the body: hull, tanks, mooring, hydrodynamic coefficients ------------------

void CoupledSystem::evaluate_tanks_only(const Eigen::Ref<const Eigen::VectorXd>& y) {
  for (int j = 0; j < layout_.tank_count; ++j) {
    const double cap = model_.tanks[static_cast<std::size_t>(j)].capacity();
    ws_->volumes[j] = std::clamp(y[layout_.tanks + j], 0.0, cap);
  }
  hydrostatics::evaluate_tanks(model_.tanks, ws_->dock.pose, ws_->volumes, ws_->tanks);
}

void CoupledSystem::evaluate_body_state(const Eigen::Ref<const Eigen::VectorXd>& y) {
  Workspace& w = *ws_;
  evaluate_floating_body(model_.dock, y.segment(0, 13),
                         two_way() ? w.girder->deflection() : w.no_offsets, w.dock);
  evaluate_tanks_only(y);
  if (!model_.mooring.lines.empty()) {
    w.mooring_load = mooring::evaluate_mooring_line_set(model_.mooring, w.mooring, w.dock.X_WB);
  }
  if (model_.vessel) {
    evaluate_floating_body(model_.vessel->body, y.segment(layout_.vessel, 13), w.no_offsets,
                           *w.vessel);
    w.link_loads = mooring::evaluate_dock_vessel_links(model_.vessel_links, w.links, w.dock.X_WB,
                                                       w.vessel->X_WB);
  }
}

namespace {

// A wrench about a body origin in W axes, as the 6-vector in body axes.
Vector6d in_body_axes(const Eigen::Matrix3d& R_WB, const core::Wrench& F_W) {
  Vector6d tau;
  tau.head<3>() = R_WB.transpose() * F_W.force;
  tau.tail<3>() = R_WB.transpose() * F_W.torque;
  return tau;
}

}  // namespace

// The blocks between the dock and the vessel at the poses and velocities of y (needs only y:
// the roots use it too). False when there are no blocks or no vessel.
bool CoupledSystem::evaluate_blocks(const Eigen::Ref<const Eigen::VectorXd>& y) {
  if (!model_.vessel || model_.blocks.blocks.empty()) return false;
  Workspace& w = *ws_;
  auto state_of = [&](int o) {
    contact::BodyState b;
    Eigen::Quaterniond q(y[o + 3], y[o + 4], y[o + 5], y[o + 6]);
    q.normalize();
    b.X_WB.p_AB_A = y.segment<3>(o);
    b.X_WB.q_AB = q;
    b.v_WBo_B = y.segment<3>(o + 7);
    b.w_WB_B = y.segment<3>(o + 10);
    return b;
  };
  w.block_loads = contact::evaluate_docking_blocks(
      model_.blocks, w.blocks, state_of(0), state_of(layout_.vessel), *model_.vessel->bottom,
      two_way() ? w.girder->block_offsets() : w.no_offsets);
  return true;
}

// --- the girder ----------------------------------------------------------------------------

bool CoupledSystem::two_way() const {
  return ws_->girder && model_.girder->coupling == GirderCoupling::kTwoWay;
}

// The network's and the girder's inner solutions back at the last accepted residual.
void CoupledSystem::restore_inner_solutions() {
  ws_->net_x = ws_->net_x_base;
  if (two_way()) ws_->girder->set_deflection(ws_->girder_base);
}

// The girder's loads from the evaluated dock (needs evaluate_body_state; `blocks`: the blocks
// were evaluated at y).
void CoupledSystem::girder_loads(const Eigen::Ref<const Eigen::VectorXd>& y,
                                 const Eigen::Ref<const Eigen::VectorXd>& yp, bool blocks) {
  Workspace& w = *ws_;
  GirderLoadState s;
  s.hull = &w.dock.hull;
  s.pose = w.dock.pose;
  s.R_WB = w.dock.R_WB;
  s.water = &w.tanks.states;
  s.blocks = blocks ? &w.blocks : nullptr;
  if (layout_.crane_count > 0) {
    for (int i = 0; i < layout_.crane_count; ++i) w.rail_x[i] = y[layout_.cranes + 2 * i];
    s.rail_mass_x = &w.rail_x;
    s.rail_mass = &w.rail_m;
  }
  // ν for the centripetal terms; ν̇ stays 0: the rigid-body relief of the loads' imbalance
  // is the d'Alembert load of the acceleration they cause, distributed like the mass — the
  // same as −μ ν̇ plus the relief of the added-mass and damping forces — and it keeps F linear
  // in y' as IDA's iteration matrix and consistent_derivative assume.
  if (model_.motion == BodyMotion::kFree) s.nu = y.segment<6>(layout_.velocity);
  (void)yp;
  s.rho = model_.environment.rho;
  s.g = model_.environment.g;
  if (two_way()) w.girder->update_tangent(s);
  w.girder->assemble_loads(s, !two_way());  // two-way: no relief (girder_coupling.hpp)
}

// Two-way coupling: the deflection consistent with the loads of the deflected dock at (y, y')
// by modified Newton (girder_coupling.hpp), leaving the hull and the blocks evaluated at it.
// False when it does not converge.
bool CoupledSystem::solve_girder(const Eigen::Ref<const Eigen::VectorXd>& y,
                                 const Eigen::Ref<const Eigen::VectorXd>& yp) {
  if (!two_way()) return true;
  Workspace& w = *ws_;
  GirderSolver& girder = *w.girder;
  const GirderModel& m = *model_.girder;
  for (int it = 1;; ++it) {
    girder_loads(y, yp, evaluate_blocks(y));
    const double change = girder.solve(it > 8 ? 0.5 : 1.0);
    girder.iterations = it;
    // Converged: the hull stays as evaluated at the previous iterate (within the tolerance).
    if (change < m.tolerance) return true;
    if (it >= m.max_iterations || !std::isfinite(change)) return false;
    evaluate_floating_body(model_.dock, y.segment(0, 13), girder.deflection(), w.dock);
  }
}

Eigen::VectorXd CoupledSystem::girder_state() const {
  return two_way() ? ws_->girder_base : Eigen::VectorXd();
}

void CoupledSystem::set_girder_state(const Eigen::Ref<const Eigen::VectorXd>& w) {
  if (w.size() == 0 || !two_way()) return;
  ws_->girder->set_deflection(w);
  ws_->girder_base = ws_->girder->deflection();
}

Eigen::VectorXd CoupledSystem::warm_starts() const {
  const Workspace& w = *ws_;
  const Eigen::Index net = layout_.network_size;
  const Eigen::Index nodes = two_way() ? w.girder->deflection().size() : 0;
  const auto lines = static_cast<Eigen::Index>(model_.mooring.lines.size());
  Eigen::VectorXd x(net + 2 * nodes + 3 * lines);
  x.head(net) = w.net_x;
  if (nodes > 0) {
    x.segment(net, nodes) = w.girder->deflection();
    x.segment(net + nodes, nodes) = w.girder->tangent_springs();
  }
  for (Eigen::Index i = 0; i < lines; ++i) {
    const mooring::CatenarySolution& s = w.mooring.solutions[static_cast<std::size_t>(i)];
    x.segment<3>(net + 2 * nodes + 3 * i) << (s.converged() ? 1.0 : 0.0), s.fairlead_h,
        s.fairlead_v;
  }
  return x;
}

void CoupledSystem::set_warm_starts(const Eigen::Ref<const Eigen::VectorXd>& x) {
  Workspace& w = *ws_;
  const Eigen::Index net = layout_.network_size;
  const Eigen::Index nodes = two_way() ? w.girder->deflection().size() : 0;
  const auto lines = static_cast<Eigen::Index>(model_.mooring.lines.size());
  const Eigen::Index expected = net + 2 * nodes + 3 * lines;
  if (x.size() != expected || !x.allFinite()) {
    throw InputError("warm starts: " + std::to_string(x.size()) + " values; expected " +
                     std::to_string(expected) + " finite values (network " +
                     std::to_string(net) + ", girder 2 × " + std::to_string(nodes) +
                     ", mooring 3 × " + std::to_string(lines) + ": a state of the same model)");
  }
  w.net_x = x.head(net);
  if (nodes > 0) {
    w.girder->set_tangent_springs(x.segment(net + nodes, nodes));
    w.girder->set_deflection(x.segment(net, nodes));
  }
  for (Eigen::Index i = 0; i < lines; ++i) {
    mooring::CatenarySolution& s = w.mooring.solutions[static_cast<std::size_t>(i)];
    const Eigen::Index o = net + 2 * nodes + 3 * i;
    s.status = x[o] != 0.0 ? mooring::CatenaryStatus::kConverged : mooring::CatenaryStatus::kNoSolution;
    s.fairlead_h = x[o + 1];
    s.fairlead_v = x[o + 2];
  }
}

Eigen::VectorXd CoupledSystem::girder_stations() const {
  return ws_->girder ? ws_->girder->stations() : Eigen::VectorXd();
}

long CoupledSystem::girder_factorizations() const {
  return ws_->girder ? static_cast<long>(ws_->girder->factorization_count()) : 0;
}

// The 13 rows of each body; needs evaluate_body_state first.
void CoupledSystem::body_rows(const Eigen::Ref<const Eigen::VectorXd>& y,
                              const Eigen::Ref<const Eigen::VectorXd>& yp,
                              Eigen::Ref<Eigen::VectorXd> r) {
  Workspace& w = *ws_;
  const double rho = model_.environment.rho, g = model_.environment.g;
  FloatingBodyLoads dock;
  dock.water = &w.tanks.states;
  dock.fixed = model_.motion == BodyMotion::kFixed;
  if (!model_.mooring.lines.empty()) {
    dock.tau_B = in_body_axes(w.dock.R_WB, w.mooring_load.F_Bo_W);
    dock.horizontal_stiffness << w.mooring_load.stiffness(0, 0), w.mooring_load.stiffness(1, 1),
        w.mooring_load.stiffness(5, 5);
  }
  const bool blocks = evaluate_blocks(y);
  if (model_.vessel) dock.tau_B += in_body_axes(w.dock.R_WB, w.link_loads.F_Do_W);
  if (blocks) dock.tau_B += in_body_axes(w.dock.R_WB, w.block_loads.F_Do_W);
  if (layout_.crane_count > 0) {
    fill_rail_masses(y, yp);
    dock.rail_masses = &w.rail;
  }
  floating_body_rows(model_.dock, w.dock, rho, g, dock, y.segment(0, 13), yp.segment(0, 13),
                     r.segment(0, 13));
  if (model_.vessel) {
    FloatingBodyLoads vessel;
    vessel.tau_B = in_body_axes(w.vessel->R_WB, w.link_loads.F_So_W);
    if (blocks) vessel.tau_B += in_body_axes(w.vessel->R_WB, w.block_loads.F_So_W);
    floating_body_rows(model_.vessel->body, *w.vessel, rho, g, vessel,
                       y.segment(layout_.vessel, 13), yp.segment(layout_.vessel, 13),
                       r.segment(layout_.vessel, 13));
  }
}

// --- the rail cranes ---------------------------------------------------------------------------

namespace {

// Speed band (fraction of the travel speed) within which a crane's drive or brake eases off
// its full acceleration: a time constant δ_u / a of 0.1 s at the defaults.
constexpr double kCraneSpeedBand = 0.02;
// Time constant (s) of the regularised rolling resistance's stick: a crane whose driving
// acceleration is below the resistance comes to rest within a few τ_s.
constexpr double kCraneStickTime = 0.05;

double saturate(double u) { return std::clamp(u, -1.0, 1.0); }

}  // namespace

void CoupledSystem::fill_rail_masses(const Eigen::Ref<const Eigen::VectorXd>& y,
                                     const Eigen::Ref<const Eigen::VectorXd>& yp) {
  for (int i = 0; i < layout_.crane_count; ++i) {
    RailPointMass& c = ws_->rail[static_cast<std::size_t>(i)];
    const int o = layout_.cranes + 2 * i;
    c.p_BC_B.x() = y[o];
    c.speed = y[o + 1];
    c.acceleration = yp[o + 1];
  }
}

// The crane rows (see the file comment); needs evaluate_body_state first (the dock's attitude).
void CoupledSystem::crane_rows(const Eigen::Ref<const Eigen::VectorXd>& y,
                               const Eigen::Ref<const Eigen::VectorXd>& yp,
                               Eigen::Ref<Eigen::VectorXd> r) {
  if (layout_.crane_count == 0) return;
  const double g = model_.environment.g;
  const Eigen::Vector3d down_B = ws_->dock.R_WB.transpose() * Eigen::Vector3d(0.0, 0.0, -1.0);
  const Eigen::Vector3d v = y.segment<3>(layout_.velocity);
  const Eigen::Vector3d omega = y.segment<3>(layout_.velocity + 3);
  const Eigen::Vector3d v_dot = yp.segment<3>(layout_.velocity);
  const Eigen::Vector3d omega_dot = yp.segment<3>(layout_.velocity + 3);
  for (int i = 0; i < layout_.crane_count; ++i) {
    const RailCrane& crane = model_.cranes[static_cast<std::size_t>(i)];
    const int o = layout_.cranes + 2 * i;
    const double s = y[o], u = y[o + 1];
    r[o] = yp[o] - u;
    const double a = crane.acceleration, band = kCraneSpeedBand * crane.travel_speed;
    switch (crane_commands_.mode[static_cast<std::size_t>(i)]) {
      case CraneMode::kBraked:
        r[o + 1] = yp[o + 1] + a * saturate(u / band);
        break;
      case CraneMode::kDriven: {
        const double speed = crane.travel_speed, stop_distance = speed * speed / a;
        const double target = std::clamp(crane_commands_.target[i], crane.x_min, crane.x_max);
        const double desired = speed * saturate((target - s) / stop_distance);
        r[o + 1] = yp[o + 1] - a * saturate((desired - u) / band);
        break;
      }
      case CraneMode::kFree: {
        const Eigen::Vector3d c(s, crane.p_DC_D.y(), crane.p_DC_D.z());
        const double centripetal = (omega.cross(v) + omega.cross(omega.cross(c))).x();
        // End buffers: spring and damper beyond the rail's ends, never pulling.
        const double w_b = 2.0 * core::kPi / crane.buffer_period;
        const double k = w_b * w_b, damping = 2.0 * crane.buffer_damping_ratio * w_b;
        double buffer = 0.0;
        if (s > crane.x_max) buffer = std::min(0.0, -k * (s - crane.x_max) - damping * u);
        if (s < crane.x_min) buffer = std::max(0.0, k * (crane.x_min - s) - damping * u);
        const double driving = g * down_B.x() - centripetal + buffer;
        const double limit = crane.rolling_resistance * std::max(0.0, -g * down_B.z());
        const double resistance = -std::clamp(driving + u / kCraneStickTime, -limit, limit);
        const double rigid = v_dot.x() + omega_dot.cross(c).x();  // the rail point's, along x
        r[o + 1] = yp[o + 1] + rigid - driving - resistance;
        break;
      }
    }
  }
}

// --- the network ------------------------------------------------------------------------------


void CoupledSystem::prepare_network_inputs(const Eigen::Ref<const Eigen::VectorXd>& y) {
  Workspace& w = *ws_;
  hydraulics::NetworkInputs& in = w.inputs;
  // Commands and malfunctions (same sizes: assignment does not allocate).
  in.pump_speed = commands_.pump_speed;
  in.orifice_area = commands_.orifice_area;
  in.valve_stuck_opening = commands_.valve_stuck_opening;
  for (std::size_t i = 0; i < in.pump_failed.size(); ++i) in.pump_failed[i] = commands_.pump_failed[i];
  for (std::size_t i = 0; i < in.valve_stuck.size(); ++i) in.valve_stuck[i] = commands_.valve_stuck[i];
  in.power_loss = commands_.power_loss;
  // The valves open as far as their actuators are.
  const double seal = model_.valve_seal_angle, quarter = 0.5 * core::kPi;
  for (int v = 0; v < layout_.valve_count; ++v) {
    const double disc = (y[layout_.valves + v] - seal) * quarter / (quarter - seal);
    in.valve_opening[v] = std::clamp(disc, 0.0, quarter);
  }
  // Boundary heads and in/outflow factors from the tanks and the pose.
  const auto& net = model_.network;
  const Eigen::Vector3d p = y.segment<3>(layout_.position);
  for (int b = 0; b < net.boundary_count(); ++b) {
    const BoundaryBinding& binding = model_.boundaries[static_cast<std::size_t>(b)];
    if (binding.kind == BoundaryKind::kTank) {
      const std::size_t j = static_cast<std::size_t>(binding.tank);
      in.boundary_head[b] = w.tanks.states[j].level;
      in.outflow_factor[b] = tank_gives_[j] ? 1.0 : 0.0;
      in.inflow_factor[b] = tank_takes_[j] ? 1.0 : 0.0;
    } else {
      const double z = (w.dock.R_WB * binding.p_DN_D).z() + p.z();
      in.boundary_head[b] = std::max(z, 0.0);
      in.outflow_factor[b] = smooth_step(-z / model_.sea_chest_band);
      in.inflow_factor[b] = 1.0;
    }
  }
}

bool CoupledSystem::solve_network_state(const Eigen::Ref<const Eigen::VectorXd>& y) {
  prepare_network_inputs(y);
  ws_->steady_report = ws_->steady.solve(ws_->inputs, ws_->net_x, ws_->steady_options);
  return ws_->steady_report.status == hydraulics::SteadyStatus::kConverged;
}

// Tank, valve and sea rows, with the flows of the solved network.
void CoupledSystem::balance_rows(const Eigen::Ref<const Eigen::VectorXd>& y,
                                 const Eigen::Ref<const Eigen::VectorXd>& yp,
                                 Eigen::Ref<Eigen::VectorXd> r) {
  Workspace& w = *ws_;
  hydraulics::boundary_inflows(model_.network, w.net_x, w.boundary_inflow);
  double sea_inflow = 0.0;  // Σ Q into the sea nodes
  for (int b = 0; b < model_.network.boundary_count(); ++b) {
    const BoundaryBinding& binding = model_.boundaries[static_cast<std::size_t>(b)];
    if (binding.kind == BoundaryKind::kTank) {
      r[layout_.tanks + binding.tank] = yp[layout_.tanks + binding.tank] - w.boundary_inflow[b];
    } else {
      sea_inflow += w.boundary_inflow[b];
    }
  }
  r[layout_.sea] = yp[layout_.sea] + sea_inflow;
  for (int v = 0; v < layout_.valve_count; ++v) {
    const double theta = y[layout_.valves + v];
    const double command = std::clamp(commands_.valve_opening[v], 0.0, 0.5 * core::kPi);
    const double u = std::clamp((command - theta) / model_.valve_band, -1.0, 1.0);
    r[layout_.valves + v] =
        yp[layout_.valves + v] - model_.valve_rate[static_cast<std::size_t>(v)] * u;
  }
}

bool CoupledSystem::full_residual(const Eigen::Ref<const Eigen::VectorXd>& y,
                                  const Eigen::Ref<const Eigen::VectorXd>& yp,
                                  Eigen::Ref<Eigen::VectorXd> r) {
  evaluate_body_state(y);
  if (!solve_girder(y, yp)) return false;
  const bool solved = solve_network_state(y);
  body_rows(y, yp, r.head(layout_.tanks));
  balance_rows(y, yp, r);
  crane_rows(y, yp, r);
  return solved;
}

int CoupledSystem::residual(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& y,
                            const Eigen::Ref<const Eigen::VectorXd>& yp,
                            Eigen::Ref<Eigen::VectorXd> r) {
  ++residual_count_;
  if (!y.allFinite() || !yp.allFinite()) return 1;  // recoverable: IDA cuts the step
  if (!full_residual(y, yp, r)) {
    // The network (or the girder) did not converge from this warm start (e.g. a wild Newton
    // iterate): restart the next solve from the last good solution and let IDA cut the step.
    restore_inner_solutions();
    return 1;
  }
  ws_->net_x_base = ws_->net_x;
  if (two_way()) ws_->girder_base = ws_->girder->deflection();
  return r.allFinite() ? 0 : 1;
}

// --- Jacobian ---------------------------------------------------------------------------------

void CoupledSystem::build_pattern() {
  const int n = layout_.size;
  std::vector<std::vector<int>> rows(static_cast<std::size_t>(n));
  auto add = [&](int row, int col) { rows[static_cast<std::size_t>(col)].push_back(row); };
  const int balance_begin = layout_.tanks, balance_end = layout_.valves;  // tank rows
  const int body_rows_end = layout_.tanks;  // 13 per body
  // The bodies' rows couple through ropes, fenders and blocks: dense among them.
  for (int c = 0; c < body_rows_end; ++c) {
    for (int row = 0; row < body_rows_end; ++row) add(row, c);
  }
  // The network's flows depend on the dock's pose (sea heads, tank levels), on every tank
  // (levels) and on every valve: the tank rows and the sea row see all of them.
  auto add_balance = [&](int c) {
    for (int row = balance_begin; row < balance_end; ++row) add(row, c);
    add(layout_.sea, c);
  };
  for (int c = 0; c < 7; ++c) add_balance(c);
  for (int j = 0; j < layout_.tank_count; ++j) {
    const int c = layout_.tanks + j;
    for (int row = 7; row < 13; ++row) add(row, c);
    add_balance(c);
  }
  for (int v = 0; v < layout_.valve_count; ++v) {
    const int c = layout_.valves + v;
    add(c, c);
    add_balance(c);
  }
  add(layout_.sea, layout_.sea);
  // Rail cranes: their columns reach the body rows (mass, weight and inertia at s) and their
  // own rows; their rows see the dock's pose and velocity (gravity along the rail, ν̇, ν).
  for (int i = 0; i < layout_.crane_count; ++i) {
    const int o = layout_.cranes + 2 * i;
    for (int c = o; c < o + 2; ++c) {
      for (int row = 0; row < body_rows_end; ++row) add(row, c);
      add(o, c);
      add(o + 1, c);
    }
    for (int c = 0; c < 13; ++c) add(o + 1, c);
  }
  column_starts_.assign(1, 0);
  row_indices_.clear();
  for (auto& column : rows) {
    std::sort(column.begin(), column.end());
    column.erase(std::unique(column.begin(), column.end()), column.end());
    row_indices_.insert(row_indices_.end(), column.begin(), column.end());
    column_starts_.push_back(static_cast<int>(row_indices_.size()));
  }
}

void CoupledSystem::jacobian_pattern(std::vector<int>& column_starts,
                                     std::vector<int>& row_indices) const {
  column_starts = column_starts_;
  row_indices = row_indices_;
}

void CoupledSystem::assemble_jacobian(double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                                      const Eigen::Ref<const Eigen::VectorXd>& yp) {
  Workspace& w = *ws_;
  const int nb = layout_.tank_count + layout_.valve_count + 1;  // rows from layout_.tanks on
  Eigen::MatrixXd& J = w.J;
  J.setZero();
  restore_inner_solutions();
  full_residual(y, yp, w.r0);
  w.net_x_base = w.net_x;
  if (two_way()) w.girder_base = w.girder->deflection();
  const int nbody = layout_.tanks;  // body rows
  // The y' terms of the bodies: cj on ṗ, q̇; cj (M + A) on ν̇ (cj I for a held body).
  for (int b = 0; b < layout_.bodies; ++b) {
    const int o = 13 * b;
    for (int i = 0; i < 7; ++i) J(o + i, o + i) += cj;
    const FloatingBodyState& body = b == 0 ? w.dock : *w.vessel;
    const bool held = b == 0 && model_.motion == BodyMotion::kFixed;
    if (held) {
      for (int i = 7; i < 13; ++i) J(o + i, o + i) += cj;
    } else {
      J.block<6, 6>(o + 7, o + 7) += cj * body.MA;
    }
  }
  // The cranes' y' terms: cj on ṡ and u̇; a free crane's row sees the rail point's
  // acceleration eₓ·(v̇ + ω̇ × c) and the free dock's rows m u̇ (eₓ; c × eₓ).
  const int crane_rows_count = 2 * layout_.crane_count;
  for (int i = 0; i < layout_.crane_count; ++i) {
    const int o = layout_.cranes + 2 * i;
    J(o, o) += cj;
    J(o + 1, o + 1) += cj;
    const RailCrane& crane = model_.cranes[static_cast<std::size_t>(i)];
    Vector6d rail_row;  // ∂(eₓ·(v̇ + ω̇ × c))/∂ν̇ = (eₓ; c × eₓ)
    rail_row << 1.0, 0.0, 0.0, 0.0, crane.p_DC_D.z(), -crane.p_DC_D.y();
    if (model_.motion == BodyMotion::kFree) {
      if (crane_commands_.mode[static_cast<std::size_t>(i)] == CraneMode::kFree) {
        J.block<1, 6>(o + 1, 7) += cj * rail_row.transpose();
      }
      J.block<6, 1>(7, o + 1) += cj * crane.mass * rail_row;
    }
  }
  // Velocity columns: differences of the body rows (Coriolis, damping, ropes' and blocks'
  // damping and friction) and of the crane rows; the hull, tanks and network do not depend
  // on ν.
  w.y1 = y;
  for (int b = 0; b < layout_.bodies; ++b) {
    for (int k = 7; k < 13; ++k) {
      const int c = 13 * b + k;
      const double h = 1e-6 * std::max(1.0, std::abs(y[c]));
      w.y1[c] = y[c] + h;
      body_rows(w.y1, yp, w.r1.head(nbody));
      J.block(0, c, nbody, 1) += (w.r1.head(nbody) - w.r0.head(nbody)) / h;
      if (b == 0 && crane_rows_count > 0) {
        crane_rows(w.y1, yp, w.r1);
        J.block(layout_.cranes, c, crane_rows_count, 1) +=
            (w.r1.segment(layout_.cranes, crane_rows_count) -
             w.r0.segment(layout_.cranes, crane_rows_count)) / h;
      }
      w.y1[c] = y[c];
    }
  }
  // Crane columns (s, u): differences of the body rows and the crane rows.
  for (int c = layout_.cranes; c < layout_.cranes + crane_rows_count; ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(y[c]));
    w.y1[c] = y[c] + h;
    body_rows(w.y1, yp, w.r1.head(nbody));
    crane_rows(w.y1, yp, w.r1);
    J.block(0, c, nbody, 1) += (w.r1.head(nbody) - w.r0.head(nbody)) / h;
    J.block(layout_.cranes, c, crane_rows_count, 1) +=
        (w.r1.segment(layout_.cranes, crane_rows_count) -
         w.r0.segment(layout_.cranes, crane_rows_count)) / h;
    w.y1[c] = y[c];
  }
  body_rows(y, yp, w.r1.head(nbody));  // leave the bodies' matrices at y
  for (int j = 0; j < layout_.tank_count; ++j) J(layout_.tanks + j, layout_.tanks + j) += cj;
  J(layout_.sea, layout_.sea) += cj;
  for (int v = 0; v < layout_.valve_count; ++v) {
    const int c = layout_.valves + v;
    const double command = std::clamp(commands_.valve_opening[v], 0.0, 0.5 * core::kPi);
    const double u = (command - y[c]) / model_.valve_band;
    J(c, c) += cj;
    if (std::abs(u) < 1.0) J(c, c) += model_.valve_rate[static_cast<std::size_t>(v)] / model_.valve_band;
  }
  // Pose columns: differences of the body rows and of the flows (the network re-solved from
  // the base solution).
  for (int b = 0; b < layout_.bodies; ++b) {
    for (int k = 0; k < 7; ++k) {
      const int c = 13 * b + k;
      const double h = (k < 3 ? 1e-6 * std::max(1.0, std::abs(y[c])) : 1e-7);
      w.y1[c] = y[c] + h;
      restore_inner_solutions();
      full_residual(w.y1, yp, w.r1);
      J.block(0, c, nbody, 1) += (w.r1.head(nbody) - w.r0.head(nbody)) / h;
      J.block(layout_.tanks, c, nb, 1) +=
          (w.r1.segment(layout_.tanks, nb) - w.r0.segment(layout_.tanks, nb)) / h;
      if (b == 0 && crane_rows_count > 0) {
        J.block(layout_.cranes, c, crane_rows_count, 1) +=
            (w.r1.segment(layout_.cranes, crane_rows_count) -
             w.r0.segment(layout_.cranes, crane_rows_count)) / h;
      }
      w.y1[c] = y[c];
    }
  }
  restore_inner_solutions();
  evaluate_body_state(y);
  // Tank columns: one tank re-evaluated at a time (its weight, its level in the network).
  for (int j = 0; j < layout_.tank_count; ++j) {
    const std::size_t t = static_cast<std::size_t>(j);
    const double cap = model_.tanks[t].capacity();
    const double V = y[layout_.tanks + j];
    const double h = (V + 1e-6 * cap > cap ? -1.0 : 1.0) * 1e-6 * cap;
    w.saved_tank = w.tanks.states[t];
    w.y1[layout_.tanks + j] = V + h;
    hydrostatics::evaluate_tank(model_.tanks[t], w.dock.pose, std::clamp(V + h, 0.0, cap),
                                w.tanks.tanks[t], w.tanks.states[t]);
    w.net_x = w.net_x_base;
    solve_network_state(w.y1);
    body_rows(w.y1, yp, w.r1.head(nbody));
    balance_rows(w.y1, yp, w.r1);
    J.block<6, 1>(7, layout_.tanks + j) = (w.r1.segment<6>(7) - w.r0.segment<6>(7)) / h;
    J.block(layout_.tanks, layout_.tanks + j, nb, 1) +=
        (w.r1.segment(layout_.tanks, nb) - w.r0.segment(layout_.tanks, nb)) / h;
    w.tanks.states[t] = w.saved_tank;
    w.y1[layout_.tanks + j] = V;
  }
  // Valve columns: the flows re-solved with one valve moved (one-sided towards the interior
  // of the disc's travel: kinks at the seal and at 90°). The valve rows are analytic.
  for (int v = 0; v < layout_.valve_count; ++v) {
    const int c = layout_.valves + v;
    const double theta = y[c];
    const double h = theta > 0.25 * core::kPi ? -1e-6 : 1e-6;
    w.y1[c] = theta + h;
    w.net_x = w.net_x_base;
    solve_network_state(w.y1);
    balance_rows(w.y1, yp, w.r1);
    for (int row = layout_.tanks; row < layout_.valves; ++row) J(row, c) += (w.r1[row] - w.r0[row]) / h;
    J(layout_.sea, c) += (w.r1[layout_.sea] - w.r0[layout_.sea]) / h;
    w.y1[c] = theta;
  }
  // Leave the workspace at y.
  restore_inner_solutions();
  evaluate_body_state(y);
  body_rows(y, yp, w.r1.head(nbody));
  prepare_network_inputs(y);
}

int CoupledSystem::sparse_jacobian_values(double /*t*/, double cj,
                                          const Eigen::Ref<const Eigen::VectorXd>& y,
                                          const Eigen::Ref<const Eigen::VectorXd>& yp,
                                          Eigen::Ref<Eigen::VectorXd> values) {
  if (!y.allFinite() || !yp.allFinite()) return 1;
  assemble_jacobian(cj, y, yp);
  const int n = layout_.size;
  for (int c = 0; c < n; ++c) {
    for (int k = column_starts_[static_cast<std::size_t>(c)];
         k < column_starts_[static_cast<std::size_t>(c) + 1]; ++k) {
      values[k] = ws_->J(row_indices_[static_cast<std::size_t>(k)], c);
    }
  }
  return values.allFinite() ? 0 : 1;
}

int CoupledSystem::dense_jacobian(double /*t*/, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                                  const Eigen::Ref<const Eigen::VectorXd>& yp,
                                  Eigen::Ref<Eigen::MatrixXd> J) {
  if (!y.allFinite() || !yp.allFinite()) return 1;
  assemble_jacobian(cj, y, yp);
  J = ws_->J;
  return J.allFinite() ? 0 : 1;
}

// --- events -----------------------------------------------------------------------------------

namespace {
constexpr int kFixedRoots = 3;  // top deck awash, capsize heel, capsize trim
}

int CoupledSystem::num_roots() const {
  return kFixedRoots + 2 * layout_.tank_count + kMaxStopConditions;
}

EventKind CoupledSystem::root_kind(int i) const {
  if (i == 0) return EventKind::kTopDeckAwash;
  if (i == 1) return EventKind::kCapsizeHeel;
  if (i == 2) return EventKind::kCapsizeTrim;
  i -= kFixedRoots;
  if (i < layout_.tank_count) return EventKind::kTankEmpty;
  if (i < 2 * layout_.tank_count) return EventKind::kTankFull;
  return EventKind::kStopCondition;
}

int CoupledSystem::root_tank(int i) const {
  i -= kFixedRoots;
  if (i < 0 || i >= 2 * layout_.tank_count) return -1;
  return i % layout_.tank_count;
}

int CoupledSystem::root_stop(int i) const {
  i -= kFixedRoots + 2 * layout_.tank_count;
  return i >= 0 && i < kMaxStopConditions ? i : -1;
}

void CoupledSystem::reset_tank_gates(const Eigen::Ref<const Eigen::VectorXd>& y) {
  for (int j = 0; j < layout_.tank_count; ++j) {
    const double cap = model_.tanks[static_cast<std::size_t>(j)].capacity();
    const double eps = model_.tank_cutoff_fraction * cap;
    const double V = y[layout_.tanks + j];
    tank_gives_[static_cast<std::size_t>(j)] = V > eps;
    tank_takes_[static_cast<std::size_t>(j)] = V < cap - eps;
  }
}

bool CoupledSystem::update_tank_gates(const Eigen::Ref<const Eigen::VectorXd>& y,
                                      std::vector<std::pair<int, int>>& changes) {
  bool any = false;
  for (int j = 0; j < layout_.tank_count; ++j) {
    const std::size_t t = static_cast<std::size_t>(j);
    const double cap = model_.tanks[t].capacity();
    const double eps = model_.tank_cutoff_fraction * cap;
    // Roots are located to IDA's time tolerance: accept a switch within 1e-6 ε of its level.
    const double slack = 1e-6 * eps;
    const double V = y[layout_.tanks + j];
    if (tank_gives_[t] && V <= eps + slack) {
      tank_gives_[t] = 0;
      changes.push_back({j, -1});
      any = true;
    } else if (!tank_gives_[t] && V >= 2.0 * eps - slack) {
      tank_gives_[t] = 1;
      changes.push_back({j, +1});
      any = true;
    }
    if (tank_takes_[t] && V >= cap - eps - slack) {
      tank_takes_[t] = 0;
      changes.push_back({layout_.tank_count + j, -1});
      any = true;
    } else if (!tank_takes_[t] && V <= cap - 2.0 * eps + slack) {
      tank_takes_[t] = 1;
      changes.push_back({layout_.tank_count + j, +1});
      any = true;
    }
  }
  return any;
}

void CoupledSystem::set_tank_gates(const std::vector<char>& gives, const std::vector<char>& takes) {
  if (gives.size() != tank_gives_.size() || takes.size() != tank_takes_.size()) {
    throw InputError("tank gates: " + std::to_string(gives.size()) + " and " +
                     std::to_string(takes.size()) + " entries; expected one per tank (" +
                     std::to_string(tank_gives_.size()) + ")");
  }
  tank_gives_ = gives;
  tank_takes_ = takes;
}

void CoupledSystem::set_stop_conditions(std::vector<StopCondition> conditions) {
  if (static_cast<int>(conditions.size()) > kMaxStopConditions) {
    throw InputError("stop conditions: " + std::to_string(conditions.size()) +
                     " given; expected at most " + std::to_string(kMaxStopConditions));
  }
  for (const auto& c : conditions) {
    if (!std::isfinite(c.value)) throw InputError("stop condition: value is not finite");
  }
  stops_ = std::move(conditions);
}

void CoupledSystem::set_capsize_limits(double heel, double trim) {
  if (!(std::isfinite(heel) && heel > 0.0 && heel < 0.5 * core::kPi) ||
      !(std::isfinite(trim) && trim > 0.0 && trim < 0.5 * core::kPi)) {
    throw InputError("capsize limits: heel " + std::to_string(heel) + " rad, trim " +
                     std::to_string(trim) + " rad; expected angles in (0, π/2)");
  }
  capsize_heel_ = heel;
  capsize_trim_ = trim;
}

namespace {

struct PoseReadings {
  double heel, trim, draft_mid, draft_aft, draft_fwd, top_deck, pontoon_cl, pontoon_wing;
};

PoseReadings read_pose(const CoupledModel& model, const Eigen::Ref<const Eigen::VectorXd>& y) {
  Eigen::Quaterniond q(y[3], y[4], y[5], y[6]);
  q.normalize();
  const core::HeelTrimYaw a = core::heel_trim_yaw_from_rotation(q.toRotationMatrix());
  const FloatingPose pose{y[2], a.heel, a.trim};
  const double x0 = model.dock.sections.x_min, L = model.dock.sections.length;
  PoseReadings out{};
  out.heel = a.heel;
  out.trim = a.trim;
  out.draft_mid = hydrostatics::draft_at(pose, x0 + 0.5 * L);
  out.draft_aft = hydrostatics::draft_at(pose, x0);
  out.draft_fwd = hydrostatics::draft_at(pose, x0 + L);
  const hydrostatics::Freeboards f = hydrostatics::dock_freeboards(model.decks, pose);
  out.top_deck = f.top_deck;
  out.pontoon_cl = f.pontoon_centreline;
  out.pontoon_wing = f.pontoon_wing;
  return out;
}

}  // namespace

double CoupledSystem::block_load_fraction(const Eigen::Ref<const Eigen::VectorXd>& y) {
  if (!evaluate_blocks(y)) return 0.0;
  // The blocks' vertical (earth z) support of the vessel, as a share of its weight.
  const double weight = model_.vessel->body.mass.mass * model_.environment.g;
  return ws_->block_loads.F_So_W.force.z() / weight;
}

int CoupledSystem::roots(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& y,
                         const Eigen::Ref<const Eigen::VectorXd>& /*yp*/,
                         Eigen::Ref<Eigen::VectorXd> g) {
  if (!y.allFinite()) return -1;
  const PoseReadings p = read_pose(model_, y);
  g[0] = p.top_deck;
  g[1] = capsize_heel_ - std::abs(p.heel);
  g[2] = capsize_trim_ - std::abs(p.trim);
  for (int j = 0; j < layout_.tank_count; ++j) {
    const std::size_t t = static_cast<std::size_t>(j);
    const double cap = model_.tanks[t].capacity();
    const double eps = model_.tank_cutoff_fraction * cap;
    const double V = y[layout_.tanks + j];
    g[kFixedRoots + j] = V - (tank_gives_[t] ? eps : 2.0 * eps);
    g[kFixedRoots + layout_.tank_count + j] = (tank_takes_[t] ? cap - eps : cap - 2.0 * eps) - V;
  }
  const int stop_base = kFixedRoots + 2 * layout_.tank_count;
  for (int s = 0; s < kMaxStopConditions; ++s) g[stop_base + s] = 1.0;  // unused slots
  for (std::size_t s = 0; s < stops_.size(); ++s) {
    double value = 0.0;
    switch (stops_[s].quantity) {
      case StopQuantity::kDraftMid: value = p.draft_mid; break;
      case StopQuantity::kDraftAft: value = p.draft_aft; break;
      case StopQuantity::kDraftFwd: value = p.draft_fwd; break;
      case StopQuantity::kHeel: value = p.heel; break;
      case StopQuantity::kTrim: value = p.trim; break;
      case StopQuantity::kPontoonFreeboard: value = p.pontoon_cl; break;
      case StopQuantity::kBlockLoadFraction: value = block_load_fraction(y); break;
    }
    g[stop_base + static_cast<int>(s)] = value - stops_[s].value;
  }
  return 0;
}

void CoupledSystem::monitors(const Eigen::Ref<const Eigen::VectorXd>& y,
                             Eigen::Ref<Eigen::VectorXd> g) const {
  g[0] = read_pose(model_, y).pontoon_cl;
}

// --- initial state, mask, tolerances ----------------------------------------------------------

void CoupledSystem::initial_state(const Eigen::Vector3d& p_WDo_W, const Eigen::Quaterniond& q_WD,
                                  const Eigen::Ref<const Eigen::VectorXd>& volumes,
                                  const Eigen::Ref<const Eigen::VectorXd>& valve_openings,
                                  const std::optional<core::Pose>& X_WS,
                                  Eigen::Ref<Eigen::VectorXd> y, std::string& message) {
  if (model_.vessel.has_value() != X_WS.has_value()) {
    throw InputError(model_.vessel ? "initial state: the model has a vessel; expected its pose"
                                   : "initial state: a vessel pose was given but the model has no "
                                     "vessel");
  }
  if (X_WS && (!X_WS->p_AB_A.allFinite() || !X_WS->q_AB.coeffs().allFinite() ||
               X_WS->q_AB.norm() < 0.5)) {
    throw InputError("initial state: the vessel pose is not finite (or not a unit quaternion)");
  }
  if (y.size() != layout_.size || volumes.size() != layout_.tank_count ||
      valve_openings.size() != layout_.valve_count) {
    throw InputError("initial state: " + std::to_string(volumes.size()) + " tank volumes and " +
                     std::to_string(valve_openings.size()) + " valve openings; expected " +
                     std::to_string(layout_.tank_count) + " and " +
                     std::to_string(layout_.valve_count));
  }
  if (!p_WDo_W.allFinite() || !q_WD.coeffs().allFinite() || q_WD.norm() < 0.5) {
    throw InputError("initial state: the pose is not finite (or the quaternion is not unit)");
  }
  for (int j = 0; j < layout_.tank_count; ++j) {
    const auto& tank = model_.tanks[static_cast<std::size_t>(j)];
    if (!(std::isfinite(volumes[j]) && volumes[j] >= 0.0 &&
          volumes[j] <= tank.capacity() * (1.0 + 1e-9))) {
      throw InputError("initial state: tank '" + tank.name() + "' volume " +
                       std::to_string(volumes[j]) + " m³; expected in [0, " +
                       std::to_string(tank.capacity()) + "] (its capacity)");
    }
  }
  for (int v = 0; v < layout_.valve_count; ++v) {
    if (!(std::isfinite(valve_openings[v]) && valve_openings[v] >= 0.0 &&
          valve_openings[v] <= 0.5 * core::kPi + 1e-12)) {
      throw InputError("initial state: valve '" +
                       model_.network.link_names[static_cast<std::size_t>(model_.network.valve_links[static_cast<std::size_t>(v)])] +
                       "' opening " + std::to_string(valve_openings[v]) +
                       " rad; expected in [0, π/2]");
    }
  }
  y.setZero();
  y.segment<3>(layout_.position) = p_WDo_W;
  const Eigen::Quaterniond q = q_WD.normalized();
  y.segment<4>(layout_.quaternion) << q.w(), q.x(), q.y(), q.z();
  if (X_WS) {
    const Eigen::Quaterniond qs = X_WS->q_AB.normalized();
    y.segment<3>(layout_.vessel) = X_WS->p_AB_A;
    y.segment<4>(layout_.vessel + 3) << qs.w(), qs.x(), qs.y(), qs.z();
  }
  y.segment(layout_.tanks, layout_.tank_count) = volumes;
  y.segment(layout_.valves, layout_.valve_count) = valve_openings;
  for (int i = 0; i < layout_.crane_count; ++i) {  // at their start positions, braked
    y[layout_.cranes + 2 * i] = model_.cranes[static_cast<std::size_t>(i)].p_DC_D.x();
    crane_commands_.mode[static_cast<std::size_t>(i)] = CraneMode::kBraked;
    crane_commands_.target[i] = y[layout_.cranes + 2 * i];
  }
  commands_.valve_opening = valve_openings;
  reset_tank_gates(y);
  evaluate_body_state(y);
  prepare_network_inputs(y);
  hydraulics::initial_state(model_.network, ws_->inputs, ws_->net_x);
  solve_network(y, message);
}

bool CoupledSystem::solve_network(const Eigen::Ref<const Eigen::VectorXd>& y,
                                  std::string& message) {
  evaluate_body_state(y);
  if (!solve_network_state(y)) {
    message = "network steady solve: " + ws_->steady_report.message;
    ws_->net_x = ws_->net_x_base;
    return false;
  }
  ws_->net_x_base = ws_->net_x;
  message.clear();
  return true;
}

const Eigen::VectorXd& CoupledSystem::network_state() const { return ws_->net_x_base; }

void CoupledSystem::set_network_state(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != layout_.network_size || !x.allFinite()) {
    throw InputError("network state: " + std::to_string(x.size()) +
                     " finite values expected " + std::to_string(layout_.network_size));
  }
  ws_->net_x = x;
  ws_->net_x_base = x;
}

void CoupledSystem::consistent_derivative(const Eigen::Ref<const Eigen::VectorXd>& y,
                                          Eigen::Ref<Eigen::VectorXd> yp) {
  yp.setZero();
  ws_->net_x = ws_->net_x_base;
  full_residual(y, yp, ws_->r1);
  const int n_diff = layout_.size;
  yp.head(n_diff) = -ws_->r1.head(n_diff);
  const int nc = layout_.crane_count;
  if (nc == 0 && model_.motion == BodyMotion::kFree) {
    const Vector6d rhs = ws_->r1.segment<6>(7);
    yp.segment<6>(7) = -ws_->dock.MA.ldlt().solve(rhs);
  } else if (nc > 0) {
    // The dock's ν̇ and the cranes' u̇ together: [M + A, Σ m Jᵀ; K J, I] (K: free cranes).
    const bool free_dock = model_.motion == BodyMotion::kFree;
    Eigen::MatrixXd E = Eigen::MatrixXd::Identity(6 + nc, 6 + nc);
    Eigen::VectorXd rhs(6 + nc);
    rhs.head<6>() = ws_->r1.segment<6>(7);
    if (free_dock) E.topLeftCorner<6, 6>() = ws_->dock.MA;
    for (int i = 0; i < nc; ++i) {
      const RailCrane& crane = model_.cranes[static_cast<std::size_t>(i)];
      const int o = layout_.cranes + 2 * i;
      rhs[6 + i] = ws_->r1[o + 1];
      if (!free_dock) continue;
      Vector6d rail_row;
      rail_row << 1.0, 0.0, 0.0, 0.0, crane.p_DC_D.z(), -crane.p_DC_D.y();
      E.block<6, 1>(0, 6 + i) = crane.mass * rail_row;
      if (crane_commands_.mode[static_cast<std::size_t>(i)] == CraneMode::kFree) {
        E.block<1, 6>(6 + i, 0) = rail_row.transpose();
      }
    }
    const Eigen::VectorXd x = -E.partialPivLu().solve(rhs);
    yp.segment<6>(7) = x.head<6>();
    for (int i = 0; i < nc; ++i) yp[layout_.cranes + 2 * i + 1] = x[6 + i];
  }
  if (model_.vessel) {
    const Vector6d rhs = ws_->r1.segment<6>(layout_.vessel + 7);
    yp.segment<6>(layout_.vessel + 7) = -ws_->vessel->MA.ldlt().solve(rhs);
  }
}

Eigen::VectorXd CoupledSystem::differential_mask() const {
  return Eigen::VectorXd::Ones(layout_.size);
}

Eigen::VectorXd CoupledSystem::absolute_tolerances(double scale) const {
  Eigen::VectorXd atol(layout_.size);
  for (int b = 0; b < layout_.bodies; ++b) {
    const int o = 13 * b;
    atol.segment<3>(o).setConstant(1e-4);       // position, m
    atol.segment<4>(o + 3).setConstant(1e-7);   // quaternion
    atol.segment<3>(o + 7).setConstant(1e-5);   // velocity, m/s
    atol.segment<3>(o + 10).setConstant(1e-7);  // angular velocity, rad/s
  }
  atol.segment(layout_.tanks, layout_.tank_count).setConstant(1e-3);  // m³
  atol.segment(layout_.valves, layout_.valve_count).setConstant(1e-5);  // rad
  atol[layout_.sea] = 1e-3;  // m³
  for (int i = 0; i < layout_.crane_count; ++i) {
    atol[layout_.cranes + 2 * i] = 1e-4;      // crane position, m
    atol[layout_.cranes + 2 * i + 1] = 1e-5;  // crane speed, m/s
  }
  return atol * scale;
}

double CoupledSystem::tolerance_factor() const {
  const double n = layout_.size, cranes = 2.0 * layout_.crane_count;
  return std::sqrt((n - cranes) / n);
}

// --- outputs ----------------------------------------------------------------------------------

void CoupledSystem::evaluate_outputs(const Eigen::Ref<const Eigen::VectorXd>& y,
                                     const Eigen::Ref<const Eigen::VectorXd>& yp,
                                     CoupledOutputs& out) {
  Workspace& w = *ws_;
  const auto& net = model_.network;
  restore_inner_solutions();
  full_residual(y, yp, w.r1);
  if (w.girder) {
    // One-way: the beam under the rigid loads; two-way: the converged solve of full_residual.
    if (!two_way()) {
      girder_loads(y, yp, evaluate_blocks(y));
      w.girder->solve();
    }
    w.girder->outputs(out.girder);
  }
  const PoseReadings p = read_pose(model_, y);
  out.position = y.segment<3>(layout_.position);
  out.heel = p.heel;
  out.trim = p.trim;
  out.yaw = core::heel_trim_yaw_from_rotation(w.dock.R_WB).yaw;
  out.draft_mid = p.draft_mid;
  out.draft_aft = p.draft_aft;
  out.draft_fwd = p.draft_fwd;
  out.freeboard_top_deck = p.top_deck;
  out.freeboard_pontoon_cl = p.pontoon_cl;
  out.freeboard_pontoon_wing = p.pontoon_wing;
  out.velocity = y.segment<6>(layout_.velocity);
  const int nt = layout_.tank_count;
  out.tank_volume = y.segment(layout_.tanks, nt);
  out.tank_level.resize(nt);
  out.tank_flow.resize(nt);
  hydraulics::boundary_inflows(net, w.net_x, w.boundary_inflow);
  for (int b = 0; b < net.boundary_count(); ++b) {
    const BoundaryBinding& binding = model_.boundaries[static_cast<std::size_t>(b)];
    if (binding.kind == BoundaryKind::kTank) out.tank_flow[binding.tank] = w.boundary_inflow[b];
  }
  double water_mass = 0.0;
  Eigen::Vector3d water_moment = Eigen::Vector3d::Zero();
  for (int j = 0; j < nt; ++j) {
    const auto& s = w.tanks.states[static_cast<std::size_t>(j)];
    out.tank_level[j] = s.level_body;
    water_mass += s.mass;
    water_moment += s.mass * s.centroid_body;
  }
  out.valve_opening.resize(layout_.valve_count);
  for (int v = 0; v < layout_.valve_count; ++v) {
    out.valve_opening[v] = hydraulics::effective_valve_opening(w.inputs, v);
  }
  out.valve_command = commands_.valve_opening;
  const Eigen::VectorXd& x = w.net_x;
  out.link_flow = x.head(net.link_count());
  out.pump_flow.resize(net.pump_count());
  out.pump_speed.resize(net.pump_count());
  out.pump_head.resize(net.pump_count());
  hydraulics::pump_heads(net, w.inputs, x, out.pump_head);
  for (int k = 0; k < net.pump_count(); ++k) {
    out.pump_flow[k] = x[net.pump_links[static_cast<std::size_t>(k)]];
    out.pump_speed[k] = hydraulics::effective_pump_speed(w.inputs, k);
  }
  out.line_tension.resize(static_cast<Eigen::Index>(model_.mooring.lines.size()));
  for (std::size_t i = 0; i < model_.mooring.lines.size(); ++i) {
    out.line_tension[static_cast<Eigen::Index>(i)] = w.mooring.solutions[i].fairlead_tension();
  }
  const double rho = model_.environment.rho, g = model_.environment.g;
  const hydrostatics::HydrostaticProperties h =
      hydrostatics::hydrostatic_properties(model_.dock.sections, w.dock.pose, w.dock.hull, rho, g);
  // The rail cranes count with the water as masses at their current positions.
  const int nc = layout_.crane_count;
  out.crane_position.resize(nc);
  out.crane_velocity.resize(nc);
  for (int i = 0; i < nc; ++i) {
    const RailCrane& crane = model_.cranes[static_cast<std::size_t>(i)];
    const double s = y[layout_.cranes + 2 * i];
    out.crane_position[i] = s;
    out.crane_velocity[i] = y[layout_.cranes + 2 * i + 1];
    water_mass += crane.mass;
    water_moment += crane.mass * Eigen::Vector3d(s, crane.p_DC_D.y(), crane.p_DC_D.z());
  }
  const auto& lightship = model_.dock.mass;
  out.total_mass = lightship.mass + water_mass;
  out.kg = (lightship.mass * lightship.p_BoBcm_B.z() + water_moment.z()) / out.total_mass;
  out.displacement = h.displacement;
  if (h.volume > 0.0) {
    const hydrostatics::FreeSurfaceCorrection fs =
        hydrostatics::free_surface_correction(w.tanks.states, rho, h.volume);
    out.free_surface_t = fs.transverse;
    out.free_surface_l = fs.longitudinal;
    out.gm_t = h.kmt - out.kg - fs.transverse;
    out.gm_l = h.kml - out.kg - fs.longitudinal;
  } else {
    out.free_surface_t = out.free_surface_l = out.gm_t = out.gm_l = 0.0;
  }
  out.water_from_sea = y[layout_.sea];
  out.tank_water_total = out.tank_volume.sum();
  const std::size_t ropes = model_.vessel_links.ropes.size();
  const std::size_t fenders = model_.vessel_links.fenders.size();
  out.rope_tension.resize(static_cast<Eigen::Index>(ropes));
  out.fender_force.resize(static_cast<Eigen::Index>(fenders));
  if (model_.vessel) {
    const FloatingBodyState& v = *w.vessel;
    const auto& sections = model_.vessel->body.sections;
    out.vessel_position = v.X_WB.p_AB_A;
    const core::HeelTrimYaw a = core::heel_trim_yaw_from_rotation(v.R_WB);
    out.vessel_heel = a.heel;
    out.vessel_trim = a.trim;
    out.vessel_yaw = a.yaw;
    out.vessel_draft_mid = hydrostatics::draft_at(v.pose, sections.x_min + 0.5 * sections.length);
    out.vessel_draft_aft = hydrostatics::draft_at(v.pose, sections.x_min);
    out.vessel_draft_fwd = hydrostatics::draft_at(v.pose, sections.x_min + sections.length);
    out.vessel_velocity = y.segment<6>(layout_.vessel + 7);
    out.vessel_displacement = rho * v.hull.total.volume;
    for (std::size_t i = 0; i < ropes; ++i) {
      out.rope_tension[static_cast<Eigen::Index>(i)] = w.links.rope_tension[i];
    }
    for (std::size_t i = 0; i < fenders; ++i) {
      out.fender_force[static_cast<Eigen::Index>(i)] = w.links.fender_force[i];
    }
  }
  const std::size_t nb = model_.blocks.blocks.size();
  out.block_force.setZero(static_cast<Eigen::Index>(nb));
  out.block_penetration.setZero(static_cast<Eigen::Index>(nb));
  out.block_slip.setZero(static_cast<Eigen::Index>(nb));
  out.block_load_fraction = 0.0;
  if (evaluate_blocks(y)) {
    for (std::size_t i = 0; i < nb; ++i) {
      const Eigen::Index k = static_cast<Eigen::Index>(i);
      out.block_force[k] = w.blocks.normal_force[i];
      out.block_penetration[k] = w.blocks.over_hull[i] ? w.blocks.penetration[i]
                                                       : std::numeric_limits<double>::quiet_NaN();
      out.block_slip[k] = w.blocks.slip_speed[i];
    }
    out.block_load_fraction =
        w.block_loads.F_So_W.force.z() / (model_.vessel->body.mass.mass * model_.environment.g);
  }
  out.gm_t_system = 0.0;
  if (model_.vessel) {
    // Both bodies' clipped integrals are in their own level frames E (origins above each body
    // origin); shift the vessel's to the dock's by the earth offset of the two origins.
    const auto& d = w.dock.hull.total;
    const auto& v = w.vessel->hull.total;
    const Eigen::Vector3d offset = w.vessel->X_WB.p_AB_A - w.dock.X_WB.p_AB_A;
    const double volume = d.volume + v.volume;
    const double area = d.area + v.area;
    if (volume > 0.0 && area > 0.0) {
      const double oy = offset.y();
      const double area_y = d.area_y + v.area_y + oy * v.area;
      const double area_yy = d.area_yy + v.area_yy + 2.0 * oy * v.area_y + oy * oy * v.area;
      const double y_f = area_y / area;
      const double i_t = area_yy - area * y_f * y_f;
      const double z_b = (d.first_moment.z() + v.first_moment.z()) / volume;  // both: from the water
      const auto& vm = model_.vessel->body.mass;
      const double mass = out.total_mass + vm.mass;
      const Eigen::Vector3d cog_dock =
          (lightship.mass * lightship.p_BoBcm_B + water_moment) / out.total_mass;
      const double z_g_dock = (w.dock.R_WB * cog_dock).z() + w.dock.pose.z_origin;
      const double z_g_vessel = (w.vessel->R_WB * vm.p_BoBcm_B).z() + w.vessel->pose.z_origin;
      const double z_g = (out.total_mass * z_g_dock + vm.mass * z_g_vessel) / mass;
      double fs = 0.0;
      for (const auto& t : w.tanks.states) fs += t.free_surface_moment_t;
      out.gm_t_system = i_t / volume + z_b - z_g - fs / (rho * volume);
    }
  }
}

}  // namespace floatdock::simulation
