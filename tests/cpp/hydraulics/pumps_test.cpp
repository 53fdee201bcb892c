// Where the network meets its limits (pipe_network.hpp, docs/physics.md §6): the boundary
// nodes' entrance and exit losses, the pumps' run-out and NPSH (cavitation) limits, and the
// valves' K over their whole opening range, each against a closed form on a small network;
// the analytic Jacobian of the new terms against central differences; the schema errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "floatdock/core/errors.hpp"
#include "floatdock/hydraulics/pipe_network.hpp"
#include "floatdock/hydraulics/steady_solver.hpp"

namespace floatdock::hydraulics {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kG = 9.80665;
constexpr double kRated = 2400.0 / 3600.0;  // FD150's ballast pump, m³/s

NodeSpec node(const std::string& name, NodeKind kind = NodeKind::kJunction) {
  return {name, kind};
}
NodeSpec boundary(const std::string& name, NodeKind kind, double entrance, double exit) {
  NodeSpec s{name, kind};
  s.entrance_loss_coefficient = entrance;
  s.exit_loss_coefficient = exit;
  return s;
}
LinkSpec butterfly(const std::string& name, const std::string& a, const std::string& b,
                   double d) {
  LinkSpec s;
  s.name = name;
  s.kind = LinkKind::kValve;
  s.from = a;
  s.to = b;
  s.diameter = d;
  for (double deg : {20.0, 30.0, 40.0, 45.0, 50.0, 60.0, 70.0, 80.0, 90.0}) {
    s.valve_opening.push_back(deg * kPi / 180.0);
  }
  s.valve_loss_coefficient = {751, 118, 32.6, 18.7, 10.8, 3.91, 1.54, 0.52, 0.24};
  return s;
}
LinkSpec check_valve(const std::string& name, const std::string& a, const std::string& b,
                     double d, double k) {
  LinkSpec s;
  s.name = name;
  s.kind = LinkKind::kCheckValve;
  s.from = a;
  s.to = b;
  s.diameter = d;
  s.loss_coefficient = k;
  return s;
}
LinkSpec pipe(const std::string& name, const std::string& a, const std::string& b, double d,
              double l, double k = 0.0) {
  LinkSpec s;
  s.name = name;
  s.kind = LinkKind::kPipe;
  s.from = a;
  s.to = b;
  s.diameter = d;
  s.length = l;
  s.roughness = 1e-4;
  s.loss_coefficient = k;
  return s;
}
// H = 18 − 6 (Q/Q_r)², run-out 0.8 m³/s (1.2 Q_r, the default) unless given; NPSH_R as given.
LinkSpec pump(const std::string& name, const std::string& a, const std::string& b,
              double npsh_required, double max_flow = 1.2 * kRated) {
  LinkSpec s;
  s.name = name;
  s.kind = LinkKind::kPump;
  s.from = a;
  s.to = b;
  s.shutoff_head = 18.0;
  s.rated_flow = kRated;
  s.head_quadratic = -6.0 / (kRated * kRated);
  s.max_flow = max_flow;
  s.npsh_required = npsh_required;
  return s;
}

SteadySolution solve(const PipeNetwork& net, const NetworkInputs& in) {
  SteadySolution s = solve_steady(net, in);
  EXPECT_EQ(s.report.status, SteadyStatus::kConverged) << s.report.message;
  return s;
}

struct Conditions {
  double npsh_available, npsh_required, runout, cavitating;
};
Conditions conditions(const PipeNetwork& net, const NetworkInputs& in, const Eigen::VectorXd& x,
                      int p = 0) {
  const int np = net.pump_count();
  Eigen::VectorXd a(np), r(np), ro(np), c(np);
  pump_conditions(net, in, x, a, r, ro, c);
  return {a[p], r[p], ro[p], c[p]};
}

// --- entrance and exit losses ------------------------------------------------------------------

TEST(BoundaryLosses, EntranceOrExitByTheFlowsDirection) {
  // A DN300 valve between a tank A (K_in 0.5, K_out 1.0) and a sea chest B (K_in 0.8,
  // K_out 0.9), Δh = 3 m either way. Closed form (Bernoulli between two reservoirs at rest):
  // Δh = (K_in(upstream) + K(θ) + K_out(downstream)) V²/(2g). Forward A → B: 0.5 + K + 0.9;
  // backward B → A: 0.8 + K + 1.0; at 45° (K 18.7) the boundary losses add to K(θ), they are
  // not scaled by the opening. Tolerance 1e-7 relative: the regularised Q|Q| moves Q by
  // (v_ε/v)²/4 < 1e-7 (v_ε 1e-3 m/s, v > 1 m/s).
  NetworkSpec spec;
  spec.nodes = {boundary("A", NodeKind::kTank, 0.5, 1.0),
                boundary("B", NodeKind::kSeaChest, 0.8, 0.9)};
  spec.links = {butterfly("v", "A", "B", 0.3)};
  const PipeNetwork net = build_pipe_network(spec);
  const double area = 0.25 * kPi * 0.09;
  NetworkInputs in = default_inputs(net);
  for (auto [deg, k] : std::vector<std::pair<double, double>>{{90.0, 0.24}, {45.0, 18.7}}) {
    in.valve_opening << deg * kPi / 180.0;
    in.boundary_head << 3.0, 0.0;
    const double forward = area * std::sqrt(2.0 * kG * 3.0 / (0.5 + k + 0.9));
    EXPECT_NEAR(solve(net, in).state[0], forward, 1e-7 * forward) << deg;
    in.boundary_head << 0.0, 3.0;
    const double backward = area * std::sqrt(2.0 * kG * 3.0 / (0.8 + k + 1.0));
    EXPECT_NEAR(solve(net, in).state[0], -backward, 1e-7 * backward) << deg;
  }
  // K = 0 at both nodes: the valve's own K alone (the model before the boundary losses).
  spec.nodes = {boundary("A", NodeKind::kTank, 0.0, 0.0),
                boundary("B", NodeKind::kSeaChest, 0.0, 0.0)};
  const PipeNetwork bare = build_pipe_network(spec);
  NetworkInputs bare_in = default_inputs(bare);
  bare_in.boundary_head << 3.0, 0.0;
  const double valve_only = area * std::sqrt(2.0 * kG * 3.0 / 0.24);
  EXPECT_NEAR(solve(bare, bare_in).state[0], valve_only, 1e-7 * valve_only);
}

TEST(BoundaryLosses, DefaultsAreASharpEntranceAndASubmergedExit) {
  const NodeSpec n{"T", NodeKind::kTank};
  EXPECT_EQ(n.entrance_loss_coefficient, 0.5);
  EXPECT_EQ(n.exit_loss_coefficient, 1.0);
  // A check valve (K 1.2) from a tank to an outlet: K_total = 0.5 + 1.2 + 1.0 = 2.7.
  NetworkSpec spec;
  spec.nodes = {node("T", NodeKind::kTank), node("O", NodeKind::kOutlet)};
  spec.links = {check_valve("nrv", "T", "O", 0.5, 1.2)};
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  in.boundary_head << 2.0, 0.0;
  const double area = 0.25 * kPi * 0.25;
  const double q = area * std::sqrt(2.0 * kG * 2.0 / 2.7);
  EXPECT_NEAR(solve(net, in).state[0], q, 1e-7 * q);
  EXPECT_EQ(net.boundary_entrance_loss, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(net.boundary_exit_loss, (std::vector<double>{1.0, 1.0}));
}

// --- run-out -----------------------------------------------------------------------------------

TEST(Runout, FlowBeyondTheCurvesRangeIsHeldAtTheRunOut) {
  // A pump alone between a tank (head 0) and an outlet (head h_o): on its curve the flow would
  // be Q_r √((18 n² − h_o)/6), 1.31 m³/s at h_o = −5 m (the sea below the tank: gravity
  // helps), far beyond the curve's valid range. The curve continues vertically at n Q_max
  // (0.8 n m³/s, the default 1.2 Q_r): the flow is n Q_max, the head the pump gives h_o − 0
  // (less than its curve's H(n Q_max)), and the run-out flag is set. Exact where the head the
  // curve would give at n Q_max exceeds h_o by more than the smoothing band ε = 0.01 n²H₀ (every
  // case here); tolerance 1e-12 relative (the solve tolerance over the law's slope).
  NetworkSpec spec;
  spec.nodes = {node("T", NodeKind::kTank), node("O", NodeKind::kOutlet)};
  spec.links = {pump("p", "T", "O", 0.0)};
  const PipeNetwork net = build_pipe_network(spec);
  EXPECT_NEAR(net.pump_max_flow[0], 0.8, 1e-12);  // the default, 1.2 × rated
  for (double n : {1.0, 0.8}) {
    for (double h_o : {-5.0, -40.0, 5.0}) {
      const double curve_at_limit = 18.0 * n * n - 6.0 * std::pow(n * 0.8 / kRated, 2);
      ASSERT_GT(curve_at_limit - h_o, 0.01 * 18.0 * n * n);
      NetworkInputs in = default_inputs(net);
      in.boundary_head << 0.0, h_o;
      in.pump_speed << n;
      const SteadySolution s = solve(net, in);
      EXPECT_NEAR(s.state[0], n * 0.8, 1e-12 * n) << n << " " << h_o;
      EXPECT_LT(s.state[0], kRated * std::sqrt((18.0 * n * n - h_o) / 6.0));
      EXPECT_EQ(conditions(net, in, s.state).runout, 1.0);
      Eigen::VectorXd heads(1);
      pump_heads(net, in, s.state, heads);
      EXPECT_NEAR(heads[0], h_o, 1e-9);  // the head the pump gives: h_O − h_T
    }
  }
  // Within the range: on the parabola, no flag (h_o = 12 m: Q = Q_r).
  NetworkInputs in = default_inputs(net);
  in.boundary_head << 0.0, 12.0;
  const SteadySolution s = solve(net, in);
  EXPECT_NEAR(s.state[0], kRated, 1e-9);
  EXPECT_EQ(conditions(net, in, s.state).runout, 0.0);
  // A stopped pump has no run-out: the passive resistance |a₂|Q|Q| of the curve,
  // Q = Q_r √(5/6) at 5 m of gravity head.
  in.boundary_head << 0.0, -5.0;
  in.pump_speed << 0.0;
  const SteadySolution stopped = solve(net, in);
  EXPECT_NEAR(stopped.state[0], kRated * std::sqrt(5.0 / 6.0), 1e-8);
  EXPECT_EQ(conditions(net, in, stopped.state).runout, 0.0);
}

TEST(Runout, TheLimitIsSmoothAcrossItsBand) {
  // Sweeping the outlet head through the point where the curve reaches n Q_max (h_o = H(0.8)
  // = 9.36 m): the flow is continuous and monotone, n Q_max where the curve would give more
  // than ε above h_o, on the curve where it gives less than ε below, and in between at most
  // the smaller of the two (the smooth minimum lies below both laws), by less than 1e-3 m³/s.
  NetworkSpec spec;
  spec.nodes = {node("T", NodeKind::kTank), node("O", NodeKind::kOutlet)};
  spec.links = {pump("p", "T", "O", 0.0)};
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  const double h_limit = 18.0 - 6.0 * std::pow(0.8 / kRated, 2), eps = 0.01 * 18.0;
  double previous = 1e9;
  for (int i = 0; i <= 100; ++i) {
    const double dh = -0.5 + 0.01 * i;
    in.boundary_head << 0.0, h_limit + dh;
    const double q = solve(net, in).state[0];
    const double on_curve = kRated * std::sqrt((18.0 - h_limit - dh) / 6.0);
    EXPECT_LE(q, previous + 1e-12) << dh;
    previous = q;
    if (dh <= -eps) {
      EXPECT_NEAR(q, 0.8, 1e-12) << dh;
    }
    if (dh >= 1.01 * eps) {
      EXPECT_NEAR(q, on_curve, 1e-9) << dh;
    }
    EXPECT_LE(q, std::min(0.8, on_curve) + 1e-12) << dh;
    EXPECT_GE(q, std::min(0.8, on_curve) - 1e-3) << dh;
  }
}

TEST(Runout, MaxFlowFromTheSpec) {
  NetworkSpec spec;
  spec.nodes = {node("T", NodeKind::kTank), node("O", NodeKind::kOutlet)};
  spec.links = {pump("p", "T", "O", 0.0, 0.9)};
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  in.boundary_head << 0.0, -5.0;
  EXPECT_NEAR(solve(net, in).state[0], 0.9, 1e-12);
}

// --- NPSH --------------------------------------------------------------------------------------

// (p_atm − p_v)/(ρ g) with the default options.
double atmospheric_margin(const NetworkOptions& o) {
  return (o.atmospheric_pressure - o.vapour_pressure) / (o.density * o.g);
}

TEST(Npsh, CavitationHoldsTheFlowWhereNpshAvailableMeetsRequired) {
  // A pump drawing straight from a tank (head h_T = 0; no line, so NPSH_a = A + h_T − z_p,
  // A = (p_atm − p_v)/(ρg) = 9.91 m) set z_p = 3 m above the tank's surface, delivering to an
  // outlet at head 0; NPSH_R = 8 m; the run-out far away (2 m³/s). On its curve it would run at
  // x = (Q/Q_r)² = 3 n², where NPSH_r = 8 (n² + x)/2 far exceeds NPSH_a. The flow is held where
  // NPSH_a = NPSH_r: x = 2 NPSH_a/8 − n², exactly (the curve's head there exceeds what the
  // outlet needs by more than the band ε); the head it gives is 0, less than its curve's.
  // Tolerance 1e-12 relative.
  NetworkSpec spec;
  spec.nodes = {node("T", NodeKind::kTank), node("O", NodeKind::kOutlet)};
  spec.links = {pump("p", "T", "O", 8.0, 2.0)};
  const PipeNetwork net = build_pipe_network(spec);
  const double margin = atmospheric_margin(net.options);
  EXPECT_NEAR(margin, (101325.0 - 1700.0) / (1025.0 * kG), 1e-12);
  for (double n : {1.0, 0.9}) {
    NetworkInputs in = default_inputs(net);
    in.boundary_head << 0.0, 0.0;
    in.pump_speed << n;
    in.pump_elevation << 3.0;
    const double available = margin - 3.0;
    const double x = 2.0 * available / 8.0 - n * n;
    ASSERT_GT(18.0 * n * n - 6.0 * x, 0.01 * 18.0 * n * n);
    const SteadySolution s = solve(net, in);
    const double q = kRated * std::sqrt(x);
    EXPECT_NEAR(s.state[0], q, 1e-12 * q) << n;
    const Conditions k = conditions(net, in, s.state);
    EXPECT_NEAR(k.npsh_available, available, 1e-12);
    EXPECT_NEAR(k.npsh_required, available, 1e-10);
    EXPECT_EQ(k.cavitating, 1.0);
    EXPECT_EQ(k.runout, 0.0);
    Eigen::VectorXd heads(1);
    pump_heads(net, in, s.state, heads);
    EXPECT_NEAR(heads[0], 0.0, 1e-9);
  }
  // The pump 8 m below the tank's surface (a flooded suction): NPSH_a = 17.9 m exceeds
  // NPSH_r = 8 (1 + 3)/2 = 16 m at its uncavitated point, so it runs on its curve, x = 3.
  NetworkInputs in = default_inputs(net);
  in.boundary_head << 0.0, 0.0;
  in.pump_elevation << -8.0;
  const SteadySolution s = solve(net, in);
  EXPECT_NEAR(s.state[0], kRated * std::sqrt(3.0), 1e-9);
  EXPECT_EQ(conditions(net, in, s.state).cavitating, 0.0);
}

TEST(Npsh, SuctionLineLossesLowerTheNpshAvailable) {
  // Tank (head h_T = 1 m) → DN300 check valve (K 1.3, entrance 0.5) → junction S → pump
  // (z_p = 0, NPSH_R 6 m) → outlet at head 2 m. The suction head h_S = h_T − k_s x with
  // k_s = 1.8 Q_r²/(2gA²), x = (Q/Q_r)², so NPSH_a = A + h_T − z_p − k_s x, and the flow is
  // held where it meets NPSH_r = 6 (1 + x)/2: x = (A + h_T − z_p − 3)/(k_s + 3). The pump's
  // row then depends on h_S alone (its NPSH): the solver takes its LU path. Tolerance 1e-8
  // relative (the check valve's regularised Q|Q|, (v_ε/v)²/2).
  NetworkSpec spec;
  spec.nodes = {node("T", NodeKind::kTank), node("S"), node("O", NodeKind::kOutlet)};
  spec.links = {check_valve("cv", "T", "S", 0.3, 1.3), pump("p", "S", "O", 6.0, 2.0)};
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  in.boundary_head << 1.0, 2.0;
  in.pump_elevation << 0.0;
  const double area = 0.25 * kPi * 0.09;
  const double ks = 1.8 * kRated * kRated / (2.0 * kG * area * area);
  const double a0 = atmospheric_margin(net.options) + 1.0;  // A + h_T − z_p
  const double x = (a0 - 3.0) / (ks + 3.0);
  const SteadySolution s = solve(net, in);
  const double q = kRated * std::sqrt(x);
  EXPECT_NEAR(s.state[0], q, 1e-8 * q);
  EXPECT_NEAR(s.state[1], q, 1e-8 * q);
  EXPECT_NEAR(s.state[2], 1.0 - ks * x, 1e-7);  // h_S
  const Conditions k = conditions(net, in, s.state);
  EXPECT_NEAR(k.npsh_available, a0 - ks * x, 1e-7);
  EXPECT_NEAR(k.npsh_available, k.npsh_required, 1e-9);
  EXPECT_EQ(k.cavitating, 1.0);
}

TEST(Npsh, APumpRunningDryHoldsItsSuctionAtTheCavitationLimit) {
  // Tank T (head −1.6 m) → valve → J → DN300 → S → pump (NPSH_R 8 m, z_p = −1.6 m) → non-return
  // valve → DN400 → outlet (head 0), pumping; then T's gate closes (it is empty: outflow factor
  // 0, which also stops the closed links' leak), the pump keeps running against nothing. The
  // flow is 0 and the suction head settles where the water cavitates, NPSH_a = NPSH_r(0) =
  // NPSH_R/2: h_S = NPSH_R/2 − A + z_p = −7.51 m, not at h_O − H₀ = −18 m (a vacuum the
  // water cannot hold). The solve starts warm from the pumping state. Tolerance 1e-6 m: the
  // flow is resolved to ~1e-12 m³/s, which the non-return valve (nearly shut, its leak
  // conductance 1e-6 m²/s) turns into h_P − h_O = Q/g_leak ~ 1e-6 m.
  NetworkSpec spec;
  spec.nodes = {node("T", NodeKind::kTank), node("J"), node("S"), node("P"), node("N"),
                node("O", NodeKind::kOutlet)};
  spec.links = {butterfly("v", "T", "J", 0.3), pipe("branch", "J", "S", 0.3, 15.0, 1.5),
                pump("p", "S", "P", 8.0), check_valve("nrv", "P", "N", 0.4, 1.2),
                pipe("discharge", "N", "O", 0.4, 10.0)};
  spec.links[2].rated_flow = 0.3;
  spec.links[2].head_quadratic = -6.0 / 0.09;
  spec.links[2].max_flow = 0.36;
  spec.options.closed_link_conductance = 1e-6;  // as the coupled simulation's
  spec.options.regularisation_velocity = 1e-2;
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  in.boundary_head << -1.6, 0.0;
  in.pump_elevation << -1.6;
  SteadySolver solver(net);
  Eigen::VectorXd x(net.state_size());
  initial_state(net, in, x);
  ASSERT_EQ(solver.solve(in, x).status, SteadyStatus::kConverged);
  EXPECT_GT(x[2], 0.2);  // pumping
  in.outflow_factor << 0.0, 1.0;
  const SteadyReport report = solver.solve(in, x);
  ASSERT_EQ(report.status, SteadyStatus::kConverged) << report.message;
  EXPECT_NEAR(x[2], 0.0, 1e-12);
  const double h_s = 4.0 - atmospheric_margin(net.options) - 1.6;
  EXPECT_NEAR(x[net.link_count() + net.node_unknown[net.node_index("S")]], h_s, 1e-6);
  const Conditions k = conditions(net, in, x);
  EXPECT_EQ(k.cavitating, 1.0);
  EXPECT_NEAR(k.npsh_required, 4.0, 1e-12);
  EXPECT_NEAR(k.npsh_available, 4.0, 1e-6);
  std::printf("dry-running pump: h_S %.4f m (a vacuum would be %.1f m), %d iterations\n", h_s,
              -18.0, report.iterations);
}

TEST(Npsh, DefaultRuleAndOptions) {
  // NPSH_R = (n √Q_r / S)^(4/3), n = 1450 rpm, S = 165 (rpm, m³/s, m): 13.8 m for FD150's pump.
  const double expected = std::pow(1450.0 * std::sqrt(kRated) / 165.0, 4.0 / 3.0);
  EXPECT_NEAR(default_npsh_required(kRated), expected, 1e-12 * expected);
  EXPECT_NEAR(expected, 13.8, 0.05);
  NetworkSpec spec;
  spec.nodes = {node("T", NodeKind::kTank), node("O", NodeKind::kOutlet)};
  LinkSpec p = pump("p", "T", "O", 0.0);
  p.npsh_required.reset();
  p.max_flow.reset();
  p.position = {1.0, 2.0, 3.5};
  spec.links = {p};
  const PipeNetwork net = build_pipe_network(spec);
  EXPECT_NEAR(net.pump_npsh_required[0], expected, 1e-12 * expected);
  EXPECT_NEAR(net.pump_max_flow[0], kDefaultRunoutRatio * kRated, 1e-15);
  EXPECT_EQ(default_inputs(net).pump_elevation[0], 3.5);  // the position's z
}

// --- valves over their whole range ----------------------------------------------------------

TEST(Valves, KCurveCoversZeroToNinetyDegrees) {
  // κ(θ) = K(90°)/K(θ): 1 at 90°, the table's ratios at its openings, log-linear between,
  // κ(20°)(θ/20°)⁴ below the first opening down to 0 at 0°; continuous and non-decreasing over
  // [0, 90°] (sampled every 0.01°: a jump would exceed the largest slope × the step).
  NetworkSpec spec;
  spec.nodes = {node("A", NodeKind::kTank), node("B", NodeKind::kTank)};
  spec.links = {butterfly("v", "A", "B", 0.3)};
  const PipeNetwork net = build_pipe_network(spec);
  const std::vector<double> deg = {20, 30, 40, 45, 50, 60, 70, 80, 90};
  const std::vector<double> k = {751, 118, 32.6, 18.7, 10.8, 3.91, 1.54, 0.52, 0.24};
  double kappa = 0.0, slope = 0.0;
  for (std::size_t i = 0; i < deg.size(); ++i) {
    valve_kappa(net, 0, deg[i] * kPi / 180.0, kappa, slope);
    EXPECT_NEAR(kappa, 0.24 / k[i], 1e-12 * kappa) << deg[i];
  }
  valve_kappa(net, 0, 10.0 * kPi / 180.0, kappa, slope);
  EXPECT_NEAR(kappa, 0.24 / 751.0 / 16.0, 1e-15);
  valve_kappa(net, 0, 0.0, kappa, slope);
  EXPECT_EQ(kappa, 0.0);
  double previous = 0.0, largest_slope = 0.0;
  for (int i = 0; i <= 9000; ++i) {
    const double theta = i * 0.01 * kPi / 180.0;
    valve_kappa(net, 0, theta, kappa, slope);
    EXPECT_GE(kappa, previous) << i * 0.01;
    largest_slope = std::max(largest_slope, slope);
    EXPECT_LE(kappa - previous, 1.01 * largest_slope * 0.01 * kPi / 180.0 + 1e-15) << i * 0.01;
    previous = kappa;
  }
  EXPECT_EQ(previous, 1.0);
  // A table with an entry at 0°: the closed valve's finite K (a valve that does not seal).
  spec.links[0].valve_opening.insert(spec.links[0].valve_opening.begin(), 0.0);
  spec.links[0].valve_loss_coefficient.insert(spec.links[0].valve_loss_coefficient.begin(),
                                              24000.0);
  const PipeNetwork leaky = build_pipe_network(spec);
  valve_kappa(leaky, 0, 0.0, kappa, slope);
  EXPECT_NEAR(kappa, 1e-5, 1e-18);
}

void expect_input_error(const NetworkSpec& spec, const std::string& fragment) {
  try {
    build_pipe_network(spec);
    FAIL() << "expected InputError containing: " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Schema, LimitsErrors) {
  NetworkSpec good;
  good.nodes = {node("T", NodeKind::kTank), node("J"), node("O", NodeKind::kOutlet)};
  good.links = {butterfly("v", "T", "J", 0.3), pump("p", "J", "O", 5.0)};
  EXPECT_NO_THROW(build_pipe_network(good));
  NetworkSpec s = good;
  s.links[0].valve_opening.pop_back();
  s.links[0].valve_loss_coefficient.pop_back();
  expect_input_error(s, "valve 'v': valve_opening ends at 80 deg; expected the table to reach 90");
  s = good;
  s.links[1].max_flow = kRated;
  expect_input_error(s, "pump 'p': max_flow 0.6666666667 m³/s; expected a run-out flow above");
  s = good;
  s.links[1].npsh_required = -1.0;
  expect_input_error(s, "pump 'p': npsh_required -1 m; expected a nonnegative NPSH");
  s = good;
  s.nodes[0].exit_loss_coefficient = -0.1;
  expect_input_error(s, "node 'T': exit_loss_coefficient -0.1; expected a nonnegative");
  s = good;
  s.options.vapour_pressure = 2e5;
  expect_input_error(s, "vapour_pressure 200000 Pa");
}

// --- the Jacobian of the new terms ------------------------------------------------------------

// Central differences of the residual in x and in the boundary heads against the analytic
// Jacobian, h = 1e-7 (1 + |x|): truncation O(h² r''') and round-off O(ε r/h) both below 1e-7
// of the entries' scale; the limits' smooth minima are C¹ (their second derivatives jump at
// the edges of their bands), which adds O(h r'') only within h of such an edge.
void expect_jacobian_matches(const PipeNetwork& net, const NetworkInputs& in,
                             const Eigen::VectorXd& x) {
  NetworkWorkspace ws(net);
  const int n = net.state_size();
  Eigen::VectorXd r(n), values(net.jacobian_nonzeros()), rp(n), rm(n);
  network_residual_jacobian(net, ws, in, x, r, values);
  Eigen::MatrixXd analytic = Eigen::MatrixXd::Zero(n, n);
  for (int c = 0; c < n; ++c) {
    for (int k = net.column_starts[c]; k < net.column_starts[c + 1]; ++k) {
      analytic(net.row_indices[k], c) = values[k];
    }
  }
  for (int c = 0; c < n; ++c) {
    const double h = 1e-7 * (1.0 + std::abs(x[c]));
    Eigen::VectorXd xp = x, xm = x;
    xp[c] += h;
    xm[c] -= h;
    network_residual(net, ws, in, xp, rp);
    network_residual(net, ws, in, xm, rm);
    const Eigen::VectorXd fd = (rp - rm) / (2 * h);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(analytic(i, c), fd[i], 1e-6 * (1.0 + std::abs(fd[i])))
          << "row " << i << " column " << c;
    }
  }
  Eigen::VectorXd bvalues(net.boundary_row_indices.size());
  network_boundary_jacobian(net, ws, in, x, bvalues);
  for (int b = 0; b < net.boundary_count(); ++b) {
    NetworkInputs ip = in, im = in;
    ip.boundary_head[b] += 1e-7;
    im.boundary_head[b] -= 1e-7;
    network_residual(net, ws, ip, x, rp);
    network_residual(net, ws, im, x, rm);
    Eigen::VectorXd fd = (rp - rm) / 2e-7;
    for (int k = net.boundary_column_starts[b]; k < net.boundary_column_starts[b + 1]; ++k) {
      const int row = net.boundary_row_indices[k];
      EXPECT_NEAR(bvalues[k], fd[row], 1e-6 * (1 + std::abs(fd[row]))) << "boundary " << b;
      fd[row] = 0.0;
    }
    EXPECT_LT(fd.lpNorm<Eigen::Infinity>(), 1e-9) << "entry outside the boundary pattern";
  }
}

struct Limits {
  PipeNetwork net;
  NetworkInputs in;
};

// Two tanks (own entrance/exit K) on valves into a main, a suction junction, one pump with a
// junction inlet (NPSH from the solved head) and one straight from a tank, both to outlets
// through pipes; a sea chest with a flooding valve.
Limits limits_network() {
  NetworkSpec spec;
  spec.nodes = {boundary("T1", NodeKind::kTank, 0.5, 1.0),
                boundary("T2", NodeKind::kTank, 0.04, 0.9),
                node("J"), node("S"), node("P"),
                boundary("O1", NodeKind::kOutlet, 0.3, 1.0),
                boundary("O2", NodeKind::kOutlet, 0.5, 1.0),
                boundary("C", NodeKind::kSeaChest, 0.7, 1.1), node("Q")};
  spec.links = {butterfly("v1", "J", "T1", 0.3), butterfly("v2", "J", "T2", 0.3),
                pipe("main", "J", "S", 0.5, 18.75), pump("p1", "S", "P", 8.0),
                pipe("out1", "P", "O1", 0.5, 20.0, 1.2), butterfly("flood", "C", "S", 0.5),
                pump("p2", "T2", "Q", 9.0, 0.75), pipe("out2", "Q", "O2", 0.4, 10.0)};
  Limits k{build_pipe_network(spec), {}};
  k.in = default_inputs(k.net);
  k.in.boundary_head << -1.0, -2.0, 0.2, 0.0, 0.0;
  k.in.valve_opening << 55 * kPi / 180, 90 * kPi / 180, 12 * kPi / 180;
  k.in.pump_speed << 0.95, 1.0;
  k.in.pump_elevation << 1.5, 0.5;
  return k;
}

TEST(Jacobian, NewTermsMatchCentralDifferences) {
  Limits k = limits_network();
  const int nl = k.net.link_count();
  const auto head = [&](const char* name) {
    return nl + k.net.node_unknown[k.net.node_index(name)];
  };
  // At the solution: p1 and p2 both cavitate (NPSH_R 8 and 9 m at z_p 1.5 and 0.5 m).
  const SteadySolution s = solve(k.net, k.in);
  const Eigen::VectorXd at = s.state;
  Eigen::VectorXd a(2), r(2), ro(2), cav(2);
  pump_conditions(k.net, k.in, at, a, r, ro, cav);
  EXPECT_EQ(cav[0], 1.0);
  EXPECT_EQ(cav[1], 1.0);
  expect_jacobian_matches(k.net, k.in, at);
  // Each law alone and the blends between them, and reverse flows at the boundaries.
  const int p1 = k.net.link_index("p1"), p2 = k.net.link_index("p2");
  Eigen::VectorXd x = at;
  x[p2] = 0.75 * 1.5;    // far beyond run-out
  x[head("S")] = -12.0;  // a deep NPSH deficit
  expect_jacobian_matches(k.net, k.in, x);
  x = at;
  x[head("P")] = 25.0;  // p1: the curve's law far below the others
  for (double dq : {-2e-3, -3e-4, -5e-5, 5e-5, 3e-4, 2e-3}) {  // p1 across its run-out law
    x[p1] = 0.95 * 0.8 * (1.0 + dq);
    expect_jacobian_matches(k.net, k.in, x);
  }
  x = at;
  x[k.net.link_index("v1")] = -0.3;     // out of T1 (entrance) instead of into it
  x[k.net.link_index("out1")] = -0.2;   // out of O1 into the pipe
  x[k.net.link_index("flood")] = -0.1;  // into the sea chest (exit)
  x[head("S")] = at[head("S")] + 0.05;  // NPSH deficit within the band
  expect_jacobian_matches(k.net, k.in, x);
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> flow(-1.2, 1.2), heads(-6.0, 4.0);
  for (int trial = 0; trial < 30; ++trial) {
    for (int l = 0; l < nl; ++l) x[l] = flow(rng);
    for (int j = 0; j < k.net.junction_count(); ++j) x[nl + j] = heads(rng);
    if (trial % 5 == 0) x.head(nl) *= 1e-3;  // near zero flow: the φ and Q² terms
    expect_jacobian_matches(k.net, k.in, x);
  }
}

TEST(SteadySolver, ConvergesWithCavitatingPumpsFromAColdStart) {
  // The limits network from EPANET's start and from a warm start after a change of heads: the
  // LU path (the cavitating pump's asymmetric row) converges, and the rows are satisfied.
  Limits k = limits_network();
  const SteadySolution s = solve(k.net, k.in);
  NetworkWorkspace ws(k.net);
  Eigen::VectorXd r(k.net.state_size());
  network_residual(k.net, ws, k.in, s.state, r);
  EXPECT_LT(r.head(k.net.link_count()).lpNorm<Eigen::Infinity>(), 1e-9);
  SteadySolver solver(k.net);
  Eigen::VectorXd warm = s.state;
  k.in.boundary_head[0] -= 0.5;
  const SteadyReport report = solver.solve(k.in, warm);
  EXPECT_EQ(report.status, SteadyStatus::kConverged) << report.message;
  EXPECT_LE(report.iterations, 6);
}

}  // namespace
}  // namespace floatdock::hydraulics
