// Numerics of the ballast network: friction laws, hand calculations (one pipe, series,
// parallel), a pump against its curve, valves, check valves, orifices, the one-sided factors,
// the analytic Jacobian against finite differences, and the schema errors. The hand
// calculations include the boundary nodes' entrance (0.5) and exit (1.0) losses on the link's
// bore (pipe_network.hpp); pumps_test.cpp checks those losses, the run-out and the NPSH limits
// against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "floatdock/core/errors.hpp"
#include "floatdock/hydraulics/friction.hpp"
#include "floatdock/hydraulics/pipe_network.hpp"
#include "floatdock/hydraulics/steady_solver.hpp"

namespace floatdock::hydraulics {
namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kG = 9.80665;
constexpr double kNu = 1.19e-6;

// --- an independent hand calculation of Darcy–Weisbach with Colebrook–White ----------------
// Colebrook by plain fixed-point iteration on 1/√f (not the Newton of friction.cpp).
double hand_colebrook(double re, double rel) {
  double x = 8.0;
  for (int i = 0; i < 200; ++i) x = -2.0 * std::log10(rel / 3.7 + 2.51 * x / re);
  return 1.0 / (x * x);
}
// Head loss of a turbulent pipe with fittings, flow q > 0.
double hand_head_loss(double q, double d, double l, double eps, double k) {
  const double a = 0.25 * kPi * d * d, v = q / a, re = v * d / kNu;
  return (hand_colebrook(re, eps / d) * l / d + k) * v * v / (2.0 * kG);
}
// Root of a monotone increasing function on [lo, hi] by bisection.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

LinkSpec pipe(const std::string& name, const std::string& a, const std::string& b, double d,
              double l, double eps = 1e-4, double k = 0.0) {
  LinkSpec s;
  s.name = name;
  s.kind = LinkKind::kPipe;
  s.from = a;
  s.to = b;
  s.diameter = d;
  s.length = l;
  s.roughness = eps;
  s.loss_coefficient = k;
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
// The FD150 ballast pump: H = 18 − 6 (Q/0.6667)² (docs/reference_dock.md), its curve alone:
// no NPSH check (npsh_required 0; pumps_test.cpp checks it) and the default run-out, 0.8 m³/s.
LinkSpec ballast_pump(const std::string& name, const std::string& a, const std::string& b) {
  LinkSpec s;
  s.name = name;
  s.kind = LinkKind::kPump;
  s.from = a;
  s.to = b;
  s.shutoff_head = 18.0;
  s.rated_flow = 2400.0 / 3600.0;
  s.head_quadratic = -6.0 / (s.rated_flow * s.rated_flow);
  s.npsh_required = 0.0;
  return s;
}
LinkSpec orifice(const std::string& name, const std::string& a, const std::string& b,
                 double area, double cd) {
  LinkSpec s;
  s.name = name;
  s.kind = LinkKind::kOrifice;
  s.from = a;
  s.to = b;
  s.area = area;
  s.discharge_coefficient = cd;
  return s;
}
NodeSpec node(const std::string& name, NodeKind kind = NodeKind::kJunction) {
  return {name, kind};
}

SteadySolution solve(const PipeNetwork& net, const NetworkInputs& in) {
  SteadySolution s = solve_steady(net, in);
  EXPECT_EQ(s.report.status, SteadyStatus::kConverged) << s.report.message;
  return s;
}

// --- friction ---------------------------------------------------------------------------------

TEST(Friction, LaminarIsHagenPoiseuille) {
  // f = 64/Re exactly below Re = 2000 (White eq. 6.47).
  for (double re : {10.0, 500.0, 1999.0}) {
    EXPECT_NEAR(darcy_friction_factor(re, 1e-3, FrictionLaw::kColebrookWhite), 64.0 / re,
                1e-14 * 64.0 / re);
  }
}

TEST(Friction, ColebrookSatisfiesItsEquation) {
  // The solved f satisfies Colebrook (1939) eq. 1 to round-off, and equals an independent
  // fixed-point iteration to 1e-12 relative.
  for (double rel : {0.0, 1e-6, 2e-4, 1e-2}) {
    for (double re : {4e3, 1e5, 1e6, 1e8}) {
      const double f = turbulent_friction_factor(re, rel, FrictionLaw::kColebrookWhite).f;
      const double lhs = 1.0 / std::sqrt(f);
      const double rhs = -2.0 * std::log10(rel / 3.7 + 2.51 / (re * std::sqrt(f)));
      EXPECT_NEAR(lhs, rhs, 1e-12 * lhs);
      EXPECT_NEAR(f, hand_colebrook(re, rel), 1e-12 * f);
    }
  }
}

TEST(Friction, SwameeJainWithinItsStatedAccuracy) {
  // Swamee & Jain (1976) quote |Δf/f| ≤ 1 % vs Colebrook for 1e-6 ≤ ε/D ≤ 1e-2,
  // 5e3 ≤ Re ≤ 1e8; against the independent fixed-point Colebrook above their fit reaches
  // about 3 % at the low-Re, rough corner of that range (Re 5e3, ε/D 1e-2), so the bound here
  // is 3 %: it catches a wrong constant or exponent (which gives tens of %), not the fit's
  // own error. The FD150 pipes (ε/D 2–3e-4, Re ~1e6) sit where both agree to ~1 %.
  double worst = 0.0;
  for (double rel : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
    for (double re = 5e3; re <= 1e8; re *= 1.7) {
      const double sj = turbulent_friction_factor(re, rel, FrictionLaw::kSwameeJain).f;
      const double cw = hand_colebrook(re, rel);
      worst = std::max(worst, std::abs(sj / cw - 1.0));
    }
  }
  EXPECT_LT(worst, 0.03);
}

TEST(Friction, DerivativesMatchFiniteDifferencesAndPsiIsC1) {
  // Central differences, step 1e-6 relative: truncation ~1e-12, round-off ~1e-10 → 1e-6 rel.
  for (auto law : {FrictionLaw::kColebrookWhite, FrictionLaw::kSwameeJain}) {
    for (double re : {300.0, 2000.0 - 1e-3, 2500.0, 3999.0, 4000.0 + 1e-3, 2e4, 3e6}) {
      const double h = 1e-6 * re;
      const FrictionPsi p = friction_psi(re, 2e-4, law);
      const double fd =
          (friction_psi(re + h, 2e-4, law).psi - friction_psi(re - h, 2e-4, law).psi) / (2 * h);
      EXPECT_NEAR(p.dpsi_dre, fd, 1e-6 * std::abs(fd)) << re;
      EXPECT_GT(p.dpsi_dre, 0.0);
    }
    for (double edge : {kLaminarReynolds, kTurbulentReynolds}) {
      const FrictionPsi below = friction_psi(edge * (1 - 1e-12), 2e-4, law);
      const FrictionPsi above = friction_psi(edge * (1 + 1e-12), 2e-4, law);
      EXPECT_NEAR(below.psi, above.psi, 1e-8 * above.psi);
      EXPECT_NEAR(below.dpsi_dre, above.dpsi_dre, 1e-6 * above.dpsi_dre);
    }
  }
}

// --- hand calculations ------------------------------------------------------------------------

TEST(HandCalculation, OnePipeBetweenTwoTanks) {
  // 10 m of head across DN300, 100 m, ε = 0.1 mm, K = 1.5, plus the entrance from tank A (0.5)
  // and the exit into tank B (1.0): K 3.0 in all. Reference: Q from the hand Colebrook loss by
  // bisection. Tolerance 1e-8 relative: the φ(Q) regularisation changes the K term by
  // (Q_ε/Q)²/2 ≈ 1e-7 of K's share (v ≈ 5 m/s, v_ε = 1e-3 m/s → 2e-8).
  NetworkSpec spec;
  spec.nodes = {node("A", NodeKind::kTank), node("B", NodeKind::kTank)};
  spec.links = {pipe("p", "A", "B", 0.3, 100.0, 1e-4, 1.5)};
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  in.boundary_head << 10.0, 0.0;
  const SteadySolution s = solve(net, in);
  const double q = bisect(
      [](double flow) { return hand_head_loss(flow, 0.3, 100, 1e-4, 3.0) - 10; }, 1e-6, 10.0);
  EXPECT_NEAR(s.state[0], q, 1e-8 * q);
  // Reversed heads give the opposite flow.
  in.boundary_head << 0.0, 10.0;
  EXPECT_NEAR(solve(net, in).state[0], -q, 1e-8 * q);
}

TEST(HandCalculation, SeriesPipes) {
  // A → DN400 200 m → J → DN250 80 m (K 2) → B, 12 m of head; the entrance (0.5) on the DN400,
  // the exit (1.0) on the DN250. Reference: bisection on the sum of the hand losses; J's head =
  // h_A − loss of the first pipe. Tolerances as above.
  NetworkSpec spec;
  spec.nodes = {node("A", NodeKind::kTank), node("J"), node("B", NodeKind::kSeaChest)};
  spec.links = {pipe("p1", "A", "J", 0.4, 200.0), pipe("p2", "J", "B", 0.25, 80.0, 1e-4, 2.0)};
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  in.boundary_head << 12.0, 0.0;
  const SteadySolution s = solve(net, in);
  const auto total = [](double q) {
    return hand_head_loss(q, 0.4, 200, 1e-4, 0.5) + hand_head_loss(q, 0.25, 80, 1e-4, 3.0) - 12;
  };
  const double q = bisect(total, 1e-6, 10.0);
  EXPECT_NEAR(s.state[0], q, 1e-8 * q);
  EXPECT_NEAR(s.state[1], q, 1e-8 * q);
  EXPECT_NEAR(s.state[2], 12.0 - hand_head_loss(q, 0.4, 200, 1e-4, 0.5), 1e-7);
}

TEST(HandCalculation, ParallelPipes) {
  // A → {DN300 50 m, DN200 40 m K 3} → J → DN400 100 m → B, 8 m; entrances (0.5) on the two
  // pipes leaving A, the exit (1.0) on the DN400. Reference: nested bisection (flow of each
  // pipe from its head drop; J's head from continuity).
  NetworkSpec spec;
  spec.nodes = {node("A", NodeKind::kTank), node("J"), node("B", NodeKind::kOutlet)};
  spec.links = {pipe("a", "A", "J", 0.3, 50.0), pipe("b", "A", "J", 0.2, 40.0, 1e-4, 3.0),
                pipe("c", "J", "B", 0.4, 100.0)};
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  in.boundary_head << 8.0, 0.0;
  const SteadySolution s = solve(net, in);
  const auto flow = [](double dh, double d, double l, double k) {
    return bisect([&](double q) { return hand_head_loss(q, d, l, 1e-4, k) - dh; }, 1e-9, 20.0);
  };
  const double hj = bisect(
      [&](double h) {
        return flow(h, 0.4, 100, 1.0) - flow(8 - h, 0.3, 50, 0.5) - flow(8 - h, 0.2, 40, 3.5);
      },
      1e-6, 8 - 1e-6);
  EXPECT_NEAR(s.state[3], hj, 1e-7);
  EXPECT_NEAR(s.state[0], flow(8 - hj, 0.3, 50, 0.5), 1e-7);
  EXPECT_NEAR(s.state[1], flow(8 - hj, 0.2, 40, 3.5), 1e-7);
  EXPECT_NEAR(s.state[2], s.state[0] + s.state[1], 1e-12);
}

TEST(HandCalculation, PumpOnItsCurveAndAffinity) {
  // Tank (0 m) → DN500 5 m → pump → J → DN500 30 m → outlet at 9 m, with the entrance (0.5)
  // and exit (1.0) losses on the DN500 bore; the flow stays below the run-out (0.8 n m³/s).
  // Reference: the operating point H(Q) = 9 + loss(Q) by bisection with
  // H = n²·18 − 6 (Q/0.6667)² (affinity laws). Head
  // across the pump equals the curve at the solved flow to 1e-8 m (the regularisation changes
  // H by a₂ Q_ε²/2 ≈ 3e-12 m with Q_ε = 1e-6 Q_r; the solve tolerance is 1e-10 m).
  NetworkSpec spec;
  spec.nodes = {node("T", NodeKind::kTank), node("S"), node("J"), node("O", NodeKind::kOutlet)};
  LinkSpec suction = pipe("suction", "T", "S", 0.5, 5.0);
  spec.links = {suction, ballast_pump("pump", "S", "J"), pipe("discharge", "J", "O", 0.5, 30.0)};
  const PipeNetwork net = build_pipe_network(spec);
  for (double n : {1.0, 0.8}) {
    NetworkInputs in = default_inputs(net);
    in.boundary_head << 0.0, 9.0;
    in.pump_speed << n;
    const SteadySolution s = solve(net, in);
    const double qr = 2400.0 / 3600.0;
    const auto curve = [&](double q) { return n * n * 18.0 - 6.0 * (q / qr) * (q / qr); };
    const double q = bisect(
        [&](double flow) { return 9.0 + hand_head_loss(flow, 0.5, 35, 1e-4, 1.5) - curve(flow); },
        1e-6, 1.5);
    EXPECT_NEAR(s.state[1], q, 1e-8 * q) << n;
    EXPECT_LT(q, 0.8 * n);
    const double head = s.state[4] - s.state[3];  // h_J − h_S
    EXPECT_NEAR(head, curve(s.state[1]), 1e-8) << n;
    Eigen::VectorXd heads(1);
    pump_heads(net, in, s.state, heads);
    EXPECT_NEAR(heads[0], curve(s.state[1]), 1e-8);
  }
}

TEST(HandCalculation, ButterflyValveTableAndClosedValve) {
  // DN300 valve alone between two tanks, 2 m: Q = A √(2gΔh/(K(θ) + 1.5)) (Idelchik:
  // Δh = K V²/2g; 1.5 = the entrance from A and the exit into B, added to K(θ) at any opening).
  // At table openings K is the table's; at 42.5° it is √(32.6·18.7) (log interpolation);
  // closed (0°): only the closed-link conductance 1e-9 m²/s remains (resolved to the solve
  // tolerance / R'(0) ≈ 1e-10 / (R Q_ε) ≈ 2e-7 m³/s, hence the 1e-6 bound). Open-valve
  // tolerance (v_ε/v)²/4 + 1e-8 relative: φ(Q) = Q√(Q²+Q_ε²) shifts Q by (v_ε/v)²/4, v_ε = 1e-3 m/s.
  NetworkSpec spec;
  spec.nodes = {node("A", NodeKind::kTank), node("B", NodeKind::kTank)};
  spec.links = {butterfly("v", "A", "B", 0.3)};
  const PipeNetwork net = build_pipe_network(spec);
  const double area = 0.25 * kPi * 0.09;
  NetworkInputs in = default_inputs(net);
  in.boundary_head << 2.0, 0.0;
  for (auto [deg, k] : std::vector<std::pair<double, double>>{
           {90, 0.24}, {45, 18.7}, {20, 751}, {42.5, std::sqrt(32.6 * 18.7)}}) {
    in.valve_opening << deg * kPi / 180.0;
    const double q = area * std::sqrt(2 * kG * 2.0 / (k + 1.5));
    const double v = q / area;
    EXPECT_NEAR(solve(net, in).state[0], q, (0.25 * 1e-6 / (v * v) + 1e-8) * q) << deg;
  }
  in.valve_opening << 0.0;
  EXPECT_NEAR(solve(net, in).state[0], 0.0, 1e-6);
  // Stuck valve: the command is ignored.
  in.valve_opening << 0.5 * kPi;
  in.valve_stuck = {true};
  in.valve_stuck_opening << 45 * kPi / 180.0;
  EXPECT_NEAR(solve(net, in).state[0], area * std::sqrt(2 * kG * 2.0 / (18.7 + 1.5)), 1e-6);
}

TEST(HandCalculation, CheckValveAndOrifice) {
  // Check valve K = 1.3 + 1.5 (entrance, exit; forward: Q = A √(2gΔh/K) once Δh ≥ δ = 0.01 m;
  // reverse: no flow
  // beyond the closed-link conductance, resolved to ~1e-6 m³/s as above). Orifice:
  // Q = C_d A √(2gΔh) (Torricelli/Idelchik ch. 4); 1e-7 relative as the valves above.
  NetworkSpec spec;
  spec.nodes = {node("A", NodeKind::kTank), node("B", NodeKind::kSeaChest)};
  spec.links = {check_valve("cv", "A", "B", 0.5, 1.3), orifice("hole", "A", "B", 0.01, 0.6)};
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  const double area = 0.25 * kPi * 0.25;
  in.boundary_head << 3.0, 0.0;
  SteadySolution s = solve(net, in);
  EXPECT_NEAR(s.state[0], area * std::sqrt(2 * kG * 3 / (1.3 + 1.5)), 1e-6);
  EXPECT_NEAR(s.state[1], 0.6 * 0.01 * std::sqrt(2 * kG * 3), 1e-7 * 0.05);
  in.boundary_head << 0.0, 3.0;
  in.orifice_area << 0.005;  // half the hole area
  s = solve(net, in);
  EXPECT_NEAR(s.state[0], 0.0, 1e-6);
  EXPECT_NEAR(s.state[1], -0.6 * 0.005 * std::sqrt(2 * kG * 3), 1e-7 * 0.03);
}

TEST(Malfunction, FailedPumpAndPowerLossStopPumping) {
  // Tank at 0 m → pump → check valve → outlet at 5 m. A failed pump (n = 0) is a passive
  // resistance; the check valve then stops the back-flow (Q ≤ closed-link conductance × 5 m).
  NetworkSpec spec;
  spec.nodes = {node("T", NodeKind::kTank), node("S"), node("P"), node("O", NodeKind::kOutlet)};
  spec.links = {pipe("suction", "T", "S", 0.5, 5.0), ballast_pump("pump", "S", "P"),
                check_valve("nrv", "P", "O", 0.5, 1.3)};
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  in.boundary_head << 0.0, 5.0;
  EXPECT_GT(solve(net, in).state[1], 0.4);
  in.pump_failed = {true};
  EXPECT_NEAR(solve(net, in).state[1], 0.0, 1e-6);
  in.pump_failed = {false};
  in.power_loss = true;
  EXPECT_NEAR(solve(net, in).state[1], 0.0, 1e-6);
}

TEST(BoundaryFactors, EmptyTankGivesNoWaterButTakesIt) {
  // Tank T (outflow factor 0: at its suction bell) drained by a pump to the sea: no flow
  // out of T. With the sea above the tank and the pump stopped, water still flows in.
  NetworkSpec spec;
  spec.nodes = {node("T", NodeKind::kTank), node("S"), node("P"), node("O", NodeKind::kOutlet)};
  spec.links = {butterfly("valve", "T", "S", 0.3), ballast_pump("pump", "S", "P"),
                pipe("discharge", "P", "O", 0.5, 20.0)};
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  in.boundary_head << -2.0, 0.0;
  in.outflow_factor << 0.0, 1.0;
  EXPECT_NEAR(solve(net, in).state[0], 0.0, 1e-6);
  in.power_loss = true;
  EXPECT_LT(solve(net, in).state[0], -0.01);
  in.inflow_factor << 0.0, 1.0;  // and a full tank (factor 0) takes nothing either
  EXPECT_NEAR(solve(net, in).state[0], 0.0, 1e-6);
}

TEST(SteadySolver, ClosedOffSectionStaysSolvable) {
  // A junction whose every link is closed: its head is fixed only by the closed-link
  // conductance; the Jacobian stays nonsingular and the solve converges with zero flows.
  NetworkSpec spec;
  spec.nodes = {node("A", NodeKind::kTank), node("J"), node("K"), node("B", NodeKind::kTank)};
  spec.links = {butterfly("v1", "A", "J", 0.3), pipe("p", "J", "K", 0.3, 10.0),
                butterfly("v2", "K", "B", 0.3)};
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  in.boundary_head << 4.0, 1.0;
  in.valve_opening << 0.0, 0.0;
  const SteadySolution s = solve(net, in);
  EXPECT_NEAR(s.state[0], 0.0, 1e-6);
  EXPECT_NEAR(s.state[3], 2.5, 1e-3);  // equal leaks on both sides: the mean head
}

TEST(SteadySolver, WarmStartAndGeneralPathAgreeWithTheResidualTest) {
  // Reference: the same solve ended by the residual test alone (flow/head tolerances 0).
  // A warm start 1 mm away ends after one factorisation by the chord error estimate; its state
  // agrees with the reference to 1e-10 relative (the estimate's bound 1e-8 times the step's
  // relative size, ~1e-4, with margin).
  NetworkSpec spec;
  spec.nodes = {node("T", NodeKind::kTank), node("J"), node("S"), node("P"),
                node("O", NodeKind::kOutlet)};
  spec.links = {butterfly("v", "T", "J", 0.3), pipe("b", "J", "S", 0.3, 10, 1e-4, 1.5),
                ballast_pump("pump", "S", "P"), pipe("out", "P", "O", 0.3, 20)};
  const PipeNetwork net = build_pipe_network(spec);
  NetworkInputs in = default_inputs(net);
  in.boundary_head << -2.0, 0.5;
  SteadyOptions strict;
  strict.flow_tolerance = strict.head_tolerance = 0.0;
  const SteadySolution base = solve_steady(net, in, Eigen::VectorXd(), strict);
  ASSERT_EQ(base.report.status, SteadyStatus::kConverged) << base.report.message;
  in.boundary_head[0] += 1e-3;
  SteadySolver solver(net);
  Eigen::VectorXd warm = base.state, reference = base.state;
  const SteadyReport report = solver.solve(in, warm);
  ASSERT_EQ(report.status, SteadyStatus::kConverged) << report.message;
  EXPECT_EQ(report.iterations, 1);
  ASSERT_EQ(solver.solve(in, reference, strict).status, SteadyStatus::kConverged);
  for (int i = 0; i < net.state_size(); ++i) {
    EXPECT_NEAR(warm[i], reference[i], 1e-10 * (1.0 + std::abs(reference[i]))) << i;
  }
  // A pump curve rising at low flow (a₁ > 0: ∂r/∂Q > 0 there) takes the general LU path on the
  // first steps; the solution satisfies the rows (independent check: the residual itself).
  // (A steeper rise, a₁ = 40 s/m², peaking at 2.2 Q_r, gives the series' head balance a
  // stationary point at reverse flow, Q = −a₁/(2(|a₂| + R)), a local minimum of the merit
  // function where this start's Newton path ends: the line search's known limit with curves
  // that are not monotone, which the warm-started coupled solves do not meet.)
  spec.links[2].head_linear = 20.0;
  const PipeNetwork rising = build_pipe_network(spec);
  NetworkInputs rin = default_inputs(rising);
  rin.boundary_head << -2.0, 0.5;
  Eigen::VectorXd x(rising.state_size());
  initial_state(rising, rin, x);
  x[2] = 0.0;  // the pump at zero flow: ∂r/∂Q = a₁ + a₂ Q_ε > 0
  SteadySolver rising_solver(rising);
  ASSERT_EQ(rising_solver.solve(rin, x, strict).status, SteadyStatus::kConverged);
  NetworkWorkspace ws(rising);
  Eigen::VectorXd r(rising.state_size());
  network_residual(rising, ws, rin, x, r);
  EXPECT_LT(r.lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_GT(x[2], 0.1);  // pumping
}

// --- Jacobian against finite differences ------------------------------------------------------

struct AllKinds {
  PipeNetwork net;
  NetworkInputs in;
};

AllKinds all_kinds_network() {
  NetworkSpec spec;
  spec.nodes = {node("T1", NodeKind::kTank), node("T2", NodeKind::kTank), node("J1"),
                node("J2"), node("S"), node("P"), node("N"), node("O", NodeKind::kOutlet),
                node("C", NodeKind::kSeaChest)};
  spec.links = {butterfly("v1", "J1", "T1", 0.3), pipe("b1", "J2", "J1", 0.3, 10, 1e-4, 1.5),
                butterfly("v2", "J2", "T2", 0.3), pipe("main", "J2", "S", 0.5, 18.75),
                ballast_pump("pump", "S", "P"), check_valve("nrv", "P", "N", 0.5, 1.2),
                pipe("out", "N", "O", 0.5, 20), butterfly("flood", "C", "S", 0.5),
                orifice("hole", "T1", "C", 0.05, 0.6)};
  AllKinds k{build_pipe_network(spec), {}};
  k.in = default_inputs(k.net);
  k.in.boundary_head << -3.0, -1.0, 0.5, 0.0;
  k.in.valve_opening << 35 * kPi / 180, 62 * kPi / 180, 12 * kPi / 180;
  k.in.outflow_factor << 0.4, 1.0, 1.0, 0.7;
  k.in.inflow_factor << 1.0, 0.2, 1.0, 1.0;
  k.in.pump_speed << 0.9;
  return k;
}

void expect_jacobian_matches(const PipeNetwork& net, const NetworkInputs& in,
                             const Eigen::VectorXd& x) {
  NetworkWorkspace ws(net);
  const int n = net.state_size();
  Eigen::VectorXd r(n), values(net.jacobian_nonzeros());
  network_residual_jacobian(net, ws, in, x, r, values);
  Eigen::MatrixXd analytic = Eigen::MatrixXd::Zero(n, n);
  for (int c = 0; c < n; ++c) {
    for (int k = net.column_starts[c]; k < net.column_starts[c + 1]; ++k) {
      analytic(net.row_indices[k], c) = values[k];
    }
  }
  Eigen::VectorXd rp(n), rm(n), r_only(n);
  network_residual(net, ws, in, x, r_only);
  EXPECT_LT((r_only - r).lpNorm<Eigen::Infinity>(), 1e-14);
  // Central differences, h = 1e-7 (1 + |x|): truncation O(h² r''') and round-off
  // O(ε r/h) are both below 1e-7 of the entries' scale (≈ 1..1e3), hence 1e-6 (1 + |J|).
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
  // ∂r/∂(boundary heads).
  Eigen::VectorXd bvalues(net.boundary_row_indices.size());
  network_boundary_jacobian(net, ws, in, x, bvalues);
  for (int b = 0; b < net.boundary_count(); ++b) {
    NetworkInputs ip = in, im = in;
    const double h = 1e-7;
    ip.boundary_head[b] += h;
    im.boundary_head[b] -= h;
    network_residual(net, ws, ip, x, rp);
    network_residual(net, ws, im, x, rm);
    Eigen::VectorXd fd = (rp - rm) / (2 * h);
    for (int k = net.boundary_column_starts[b]; k < net.boundary_column_starts[b + 1]; ++k) {
      EXPECT_NEAR(bvalues[k], fd[net.boundary_row_indices[k]], 1e-6 * (1 + std::abs(fd[net.boundary_row_indices[k]])));
      fd[net.boundary_row_indices[k]] = 0.0;
    }
    EXPECT_LT(fd.lpNorm<Eigen::Infinity>(), 1e-9) << "entry outside the boundary pattern";
  }
}

TEST(Jacobian, MatchesFiniteDifferencesAtRandomStates) {
  AllKinds k = all_kinds_network();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> flow(-0.4, 0.4), head(-4.0, 4.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd x(k.net.state_size());
    for (int l = 0; l < k.net.link_count(); ++l) x[l] = flow(rng);
    for (int j = 0; j < k.net.junction_count(); ++j) {
      x[k.net.link_count() + j] = head(rng);
    }
    if (trial % 4 == 0) x.head(k.net.link_count()) *= 1e-3;  // laminar / φ branch near Q = 0
    expect_jacobian_matches(k.net, k.in, x);
  }
}

TEST(Jacobian, MatchesFiniteDifferencesAtTheSolutionAndInTheBands) {
  AllKinds k = all_kinds_network();
  const SteadySolution s = solve(k.net, k.in);
  expect_jacobian_matches(k.net, k.in, s.state);
  // Heads placing the check valve and the tank factors inside their smooth bands.
  Eigen::VectorXd x = s.state;
  const int nl = k.net.link_count();
  x[nl + k.net.node_unknown[k.net.node_index("P")]] = 0.5 + 0.004;  // N head below
  x[nl + k.net.node_unknown[k.net.node_index("N")]] = 0.5;
  x[nl + k.net.node_unknown[k.net.node_index("J1")]] = -3.0 + 0.006;  // T1 gate band
  expect_jacobian_matches(k.net, k.in, x);
}

TEST(Jacobian, PatternIsCscWithSortedRows) {
  AllKinds k = all_kinds_network();
  const auto& cs = k.net.column_starts;
  ASSERT_EQ(static_cast<int>(cs.size()), k.net.state_size() + 1);
  EXPECT_EQ(cs.front(), 0);
  EXPECT_EQ(cs.back(), k.net.jacobian_nonzeros());
  for (int c = 0; c < k.net.state_size(); ++c) {
    for (int i = cs[c] + 1; i < cs[c + 1]; ++i) {
      EXPECT_LT(k.net.row_indices[i - 1], k.net.row_indices[i]);
    }
  }
}

// --- schema errors ----------------------------------------------------------------------------

void expect_input_error(const NetworkSpec& spec, const std::string& fragment) {
  try {
    build_pipe_network(spec);
    FAIL() << "expected InputError containing: " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Schema, ClearErrors) {
  NetworkSpec good;
  good.nodes = {node("A", NodeKind::kTank), node("J"), node("B", NodeKind::kTank)};
  good.links = {pipe("p1", "A", "J", 0.3, 10), pipe("p2", "J", "B", 0.3, 10)};
  EXPECT_NO_THROW(build_pipe_network(good));

  NetworkSpec s = good;
  s.links[1].name = "p1";
  expect_input_error(s, "pipe 'p1': name also used by another link");
  s = good;
  s.links[1].name = "J";
  expect_input_error(s, "name also used by another node");
  s = good;
  s.links[1].to = "X";
  expect_input_error(s, "pipe 'p2': to 'X' is not a node");
  s = good;
  s.nodes.push_back(node("lonely"));
  expect_input_error(s, "node 'lonely': no link connects this node");
  s = good;
  s.links[0].diameter = -0.3;
  expect_input_error(s, "pipe 'p1': diameter -0.3 m; expected a positive number");
  s = good;
  s.links[0].to = "A";
  expect_input_error(s, "equals from");
  s = good;
  s.nodes[0].kind = NodeKind::kJunction;
  s.nodes[2].kind = NodeKind::kJunction;
  expect_input_error(s, "no tank, sea chest or outlet node");
  s = good;
  s.links[0] = check_valve("p1", "A", "J", 0.3, 0.0);
  expect_input_error(s, "check valve 'p1': loss_coefficient 0; expected a positive K");
  s = good;
  s.links[0] = butterfly("p1", "A", "J", 0.3);
  s.links[0].valve_loss_coefficient[3] = 1000.0;
  expect_input_error(s, "valve_loss_coefficient [3] 1000");
  s = good;
  s.links[0] = ballast_pump("p1", "A", "J");
  s.links[0].head_quadratic = 1.0;
  expect_input_error(s, "expected a negative a₂");
}

TEST(Inputs, CheckedSizesAndRanges) {
  AllKinds k = all_kinds_network();
  NetworkInputs in = k.in;
  in.valve_opening.resize(2);
  EXPECT_THROW(check_inputs(k.net, in), InputError);
  in = k.in;
  in.outflow_factor[0] = 1.5;
  EXPECT_THROW(check_inputs(k.net, in), InputError);
  in = k.in;
  in.boundary_head[0] = std::nan("");
  EXPECT_THROW(check_inputs(k.net, in), InputError);
}

}  // namespace
}  // namespace floatdock::hydraulics
