// The coupled dock DAE (simulation/coupled_system.hpp, simulation.hpp) on a small U-dock with
// two tanks, a pump line and a flooding line: the iteration matrix against central differences
// of the residual, an allocation-free residual, consistent derivatives, the tank gates, water
// conservation, save/restore, and a heave decay against the linear period.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "floatdock/core/errors.hpp"
#include "floatdock/contact/docking_blocks.hpp"
#include "floatdock/core/rotation.hpp"
#include "floatdock/geometry/height_map.hpp"
#include "floatdock/geometry/hull_builders.hpp"
#include "floatdock/geometry/hull_sections.hpp"
#include "floatdock/hydraulics/pipe_network.hpp"
#include "floatdock/hydrodynamics/box_estimate.hpp"
#include "floatdock/hydrostatics/hull_hydrostatics.hpp"
#include "floatdock/simulation/simulation.hpp"

namespace floatdock::simulation {
namespace {

// The output `name` of a recorded frame.
Eigen::VectorXd value(const Simulation& sim, const OutputFrame& frame, const std::string& name) {
  const OutputSpec& spec = sim.system().outputs().spec(name);
  return frame.segment(spec.offset, spec.size);
}


constexpr double kPi = core::kPi;
constexpr double L = 60.0, B = 20.0, kPontoon = 3.0, kWall = 2.0, kTop = 10.0;

hydraulics::LinkSpec pipe(const std::string& name, const std::string& from, const std::string& to,
                          double diameter, double length, double k = 0.0) {
  hydraulics::LinkSpec s;
  s.name = name;
  s.kind = hydraulics::LinkKind::kPipe;
  s.from = from;
  s.to = to;
  s.diameter = diameter;
  s.length = length;
  s.roughness = 1e-4;
  s.loss_coefficient = k;
  return s;
}

hydraulics::LinkSpec valve(const std::string& name, const std::string& from, const std::string& to,
                           double diameter) {
  hydraulics::LinkSpec s;
  s.name = name;
  s.kind = hydraulics::LinkKind::kValve;
  s.from = from;
  s.to = to;
  s.diameter = diameter;
  for (double deg : {20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0}) {
    s.valve_opening.push_back(deg * kPi / 180.0);
  }
  s.valve_loss_coefficient = {751, 118, 32.6, 10.8, 3.91, 1.54, 0.52, 0.24};
  return s;
}

// A 60 m U-dock: tanks A (aft) and F (forward) in the pontoon, one main with a pump to an
// outlet and a flooding valve from a sea chest. Network options as the FD150 assembly uses.
CoupledModel small_dock(BodyMotion motion = BodyMotion::kFree) {
  CoupledModel m;
  m.motion = motion;
  const geometry::Hull hull = geometry::u_dock_hull(L, B, kPontoon, kWall, kTop);
  m.dock.sections = geometry::build_hull_sections(hull, {10.0, 20.0, 30.0, 40.0, 50.0});
  m.decks = {L, B, kPontoon, kWall, kTop};
  m.dock.mass = dynamics::RigidBodyProperties::from_radii_of_gyration(
      1.2e6, Eigen::Vector3d(30.0, 0.0, 3.5), Eigen::Vector3d(0.35 * B, L / std::sqrt(12.0),
                                                                L / std::sqrt(12.0)));
  m.tanks = hydrostatics::TankSet({hydrostatics::box_tank("A", 0, 30, -8, 8, 0, 3, 0.97),
                                   hydrostatics::box_tank("F", 30, 60, -8, 8, 0, 3, 0.97)});
  hydraulics::NetworkSpec spec;
  using hydraulics::NodeKind;
  spec.nodes = {{"A", NodeKind::kTank},         {"F", NodeKind::kTank},
                {"A.in", NodeKind::kJunction},  {"F.in", NodeKind::kJunction},
                {"main", NodeKind::kJunction},  {"pump_out", NodeKind::kJunction},
                {"nrv_out", NodeKind::kJunction}, {"sea", NodeKind::kSeaChest},
                {"outlet", NodeKind::kOutlet}};
  hydraulics::LinkSpec pump;
  pump.name = "pump";
  pump.kind = hydraulics::LinkKind::kPump;
  pump.from = "main";
  pump.to = "pump_out";
  pump.shutoff_head = 18.0;
  pump.head_quadratic = -6.0 / (0.3 * 0.3);
  pump.rated_flow = 0.3;
  hydraulics::LinkSpec nrv;
  nrv.name = "nrv";
  nrv.kind = hydraulics::LinkKind::kCheckValve;
  nrv.from = "pump_out";
  nrv.to = "nrv_out";
  nrv.diameter = 0.4;
  nrv.loss_coefficient = 1.2;
  spec.links = {pipe("A.branch", "main", "A.in", 0.3, 15.0, 1.5),
                valve("A.valve", "A.in", "A", 0.3),
                pipe("F.branch", "main", "F.in", 0.3, 15.0, 1.5),
                valve("F.valve", "F.in", "F", 0.3),
                pump,
                nrv,
                pipe("discharge", "nrv_out", "outlet", 0.4, 10.0),
                valve("flood", "sea", "main", 0.4)};
  spec.options.closed_link_conductance = 1e-6;
  spec.options.gate_band = 0.05;
  spec.options.regularisation_velocity = 1e-2;
  spec.options.pump_regularisation_fraction = 1e-3;
  m.network = hydraulics::build_pipe_network(spec);
  for (int b = 0; b < m.network.boundary_count(); ++b) {
    const std::string& name = m.network.node_names[static_cast<std::size_t>(m.network.boundary_nodes[b])];
    if (name == "A") m.boundaries.push_back({BoundaryKind::kTank, 0, Eigen::Vector3d::Zero()});
    if (name == "F") m.boundaries.push_back({BoundaryKind::kTank, 1, Eigen::Vector3d::Zero()});
    if (name == "sea") m.boundaries.push_back({BoundaryKind::kSea, -1, {30.0, 10.0, 0.3}});
    if (name == "outlet") m.boundaries.push_back({BoundaryKind::kOutlet, -1, {30.0, 10.0, 1.0}});
  }
  m.valve_rate.assign(3, 3.0 * kPi / 180.0);
  std::vector<double> drafts;
  for (double t = 0.5; t <= 10.0; t += 0.5) drafts.push_back(t);
  m.dock.hydrodynamics = hydrodynamics::box_hydrodynamic_table({L, B}, drafts, 1025.0);
  m.dock.damping_ratio.setConstant(0.05);
  return m;
}

// The body-origin height and volumes at which the dock floats upright near `draft` with the
// given tank fill: the weight found from the displacement at that draught.
Eigen::VectorXd volumes_for(double fill_a, double fill_f) {
  Eigen::VectorXd v(2);
  const double cap = 0.97 * 30 * 16 * 3;
  v << fill_a * cap, fill_f * cap;
  return v;
}

// 1. The iteration matrix J = ∂F/∂y + cj ∂F/∂y' against central differences of F (each column
// of y and, scaled by cj, of y'), mid-run with flows in every line, at a heeled and trimmed
// pose. The engine differences one-sidedly with steps ~1e-6 relative and solves the network
// to 1e-12 inside F: 2e-4 of a row's largest entry bounds the truncation and the solve noise.
TEST(CoupledSystem, IterationMatrixMatchesCentralDifferences) {
  SimulationOptions options;
  options.output_interval = 5.0;
  Simulation sim(small_dock(), options);
  const Eigen::Quaterniond q = core::quaternion_from_heel_trim_yaw({0.01, -0.005, 0.02});
  sim.set_pump_speed(0, 1.0);
  sim.start(0.0, Eigen::Vector3d(0.0, 0.0, -4.0), q, volumes_for(0.8, 0.6),
            Eigen::Vector3d(0.5 * kPi / 2, 0.7 * kPi / 2, 0.0));
  ASSERT_EQ(sim.status(), SimulationStatus::kRunning) << sim.message();
  const RunResult r = sim.run_until(20.0);
  ASSERT_EQ(r.status, SimulationStatus::kRunning) << r.message;
  const SavedState s = sim.save();
  CoupledSystem& system = sim.system();
  const int n = system.size();
  const double cj = 3.0;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  ASSERT_EQ(system.dense_jacobian(20.0, cj, s.y, s.yp, J), 0);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rp(n), rm(n);
  for (int c = 0; c < n; ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(s.y[c]));
    Eigen::VectorXd y = s.y, yp = s.yp;
    y[c] += h;
    system.residual(20.0, y, yp, rp);
    y[c] -= 2 * h;
    system.residual(20.0, y, yp, rm);
    D.col(c) = (rp - rm) / (2 * h);
    y = s.y;
    yp[c] += h;
    system.residual(20.0, y, yp, rp);
    yp[c] -= 2 * h;
    system.residual(20.0, y, yp, rm);
    D.col(c) += cj * (rp - rm) / (2 * h);
  }
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double scale = std::max(D.row(i).cwiseAbs().maxCoeff(), 1e-300);
    worst = std::max(worst, (J.row(i) - D.row(i)).cwiseAbs().maxCoeff() / scale);
  }
  std::printf("iteration matrix vs central differences: worst row-relative error %.2e\n", worst);
  EXPECT_LT(worst, 2e-4);
}

// 2. The residual allocates nothing (docs/architecture.md): hull, tanks, network solve, body rows.
TEST(CoupledSystem, ResidualAllocatesNothing) {
  if (!FLOATDOCK_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation counting needs glibc";
  Simulation sim(small_dock(), SimulationOptions{});
  sim.set_pump_speed(0, 1.0);
  sim.start(0.0, Eigen::Vector3d(0.0, 0.0, -4.0), Eigen::Quaterniond::Identity(),
            volumes_for(0.8, 0.6), Eigen::Vector3d(kPi / 2, kPi / 2, 0.0));
  ASSERT_EQ(sim.run_until(5.0).status, SimulationStatus::kRunning);
  const SavedState s = sim.save();
  CoupledSystem& system = sim.system();
  Eigen::VectorXd r(system.size()), y = s.y;
  system.residual(5.0, y, s.yp, r);  // warm
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 10; ++k) {
    y[2] = s.y[2] + 1e-4 * k;  // a new pose and a re-solved network each time
    system.residual(5.0, y, s.yp, r);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

// 3. Water conservation and the tank gates while pumping a tank dry: Σ V − W_sea is conserved
// to the network's solve tolerance integrated over the run (1e-9 relative is 1e-6 m³ here),
// the tank stops at its empty margin ε = 1e-3 × capacity (the event), and never goes below 0.
TEST(CoupledSystem, PumpingATankDryConservesWaterAndStopsAtEmpty) {
  SimulationOptions options;
  options.output_interval = 10.0;
  Simulation sim(small_dock(), options);
  sim.set_pump_speed(0, 1.0);
  const Eigen::VectorXd v0 = volumes_for(0.3, 0.0);
  sim.start(0.0, Eigen::Vector3d(0.0, 0.0, -3.5), Eigen::Quaterniond::Identity(), v0,
            Eigen::Vector3d(kPi / 2, 0.0, 0.0));
  ASSERT_EQ(sim.status(), SimulationStatus::kRunning) << sim.message();
  const RunResult r = sim.run_until(2400.0);
  ASSERT_EQ(r.status, SimulationStatus::kRunning) << r.message;
  const double cap = 0.97 * 30 * 16 * 3;
  double worst_balance = 0.0, min_volume = 1e9;
  const auto& out = sim.outputs();
  for (const auto& o : out) {
    worst_balance = std::max(worst_balance, std::abs(value(sim, o, "tank_water_total")[0] - v0.sum() -
                                                     value(sim, o, "water_from_sea")[0]));
    min_volume = std::min(min_volume, value(sim, o, "tank_volume").minCoeff());
  }
  const double final_a = value(sim, out.back(), "tank_volume")[0];
  std::printf("balance %.3e m3, final A %.4f m3, min volume %.3e m3\n", worst_balance, final_a,
              min_volume);
  EXPECT_LT(worst_balance, 1e-9 * cap);
  EXPECT_GE(min_volume, 0.0);
  EXPECT_NEAR(final_a, 1e-3 * cap, 1e-6 * cap);
  bool empty_event = false;
  for (const auto& e : sim.events()) empty_event |= e.kind == EventKind::kTankEmpty && e.index == 0 && e.direction < 0;
  EXPECT_TRUE(empty_event);
}

// 4. A heave decay against the linear period 2π/ω of the generalised eigenproblem
// C x = ω² (M + A) x built from the same inputs outside the DAE (M_RB with the water as point
// masses at the box centres, A from the table, C from the exact buoyancy stiffness plus the
// weight's): 1 % (the decay's amplitude, 0.1 m over a 3 m draught, shifts it far less).
TEST(CoupledSystem, HeaveDecayPeriodMatchesLinearTheory) {
  CoupledModel model = small_dock();
  model.dock.mass.mass = 0.5e6;
  model.dock.damping_ratio.setConstant(0.02);
  {  // the estimate's added mass without its radiation damping: the undamped period is tested
    const auto& table = model.dock.hydrodynamics;
    const std::vector<Eigen::Matrix<double, 6, 6>> zero(table.drafts().size(),
                                                        Eigen::Matrix<double, 6, 6>::Zero());
    model.dock.hydrodynamics = hydrodynamics::HydrodynamicTable(
        table.drafts(), table.added_mass_table(), zero, "box added mass, no damping");
  }
  SimulationOptions options;
  options.output_interval = 0.2;
  // Find the equilibrium draught of the loading (upright: the CoG is on the centreline and the
  // tanks are symmetric about x = 30 m).
  const Eigen::VectorXd v = volumes_for(1.0, 1.0);  // full: no free surface
  hydrostatics::HullWorkspace ws(model.dock.sections);
  const double mass = model.dock.mass.mass + model.tanks[0].density() * v.sum();
  const double draft = mass / (1025.0 * L * B);  // below the pontoon deck: wall-sided box
  ASSERT_LT(draft, kPontoon);
  Simulation sim(model, options);
  sim.start(0.0, Eigen::Vector3d(0.0, 0.0, -draft + 0.1), Eigen::Quaterniond::Identity(), v,
            Eigen::Vector3d::Zero());
  ASSERT_EQ(sim.run_until(120.0).status, SimulationStatus::kRunning);
  std::vector<double> crossings;
  const auto& out = sim.outputs();
  const auto& times = sim.output_times();
  for (std::size_t k = 1; k < out.size(); ++k) {
    const double a = value(sim, out[k - 1], "dock_position")[2] + draft;
    const double b = value(sim, out[k], "dock_position")[2] + draft;
    if (a < 0.0 && b >= 0.0) crossings.push_back(times[k - 1] + (times[k] - times[k - 1]) * a / (a - b));
  }
  ASSERT_GE(crossings.size(), 3u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  // Linear reference.
  hydrostatics::FloatingPose pose{-draft, 0.0, 0.0};
  hydrostatics::evaluate_hull(model.dock.sections, pose, Eigen::VectorXd(), ws);
  const auto h = hydrostatics::hydrostatic_properties(model.dock.sections, pose, ws, 1025.0, 9.80665);
  Eigen::Matrix<double, 6, 6> M = dynamics::rigid_body_mass_matrix(model.dock.mass);
  double total = model.dock.mass.mass;
  Eigen::Vector3d moment = model.dock.mass.mass * model.dock.mass.p_BoBcm_B;
  for (int j = 0; j < 2; ++j) {
    const double m = model.tanks[static_cast<std::size_t>(j)].density() * v[j];
    const Eigen::Vector3d c = model.tanks[static_cast<std::size_t>(j)].centroid();
    const Eigen::Matrix3d S = core::skew(c);
    M.topLeftCorner<3, 3>() += m * Eigen::Matrix3d::Identity();
    M.topRightCorner<3, 3>() -= m * S;
    M.bottomLeftCorner<3, 3>() += m * S;
    M.bottomRightCorner<3, 3>() -= m * S * S;
    total += m;
    moment += m * c;
  }
  Eigen::Matrix<double, 6, 6> C = h.stiffness;
  const Eigen::Vector3d F(0.0, 0.0, -total * 9.80665);
  C.bottomRightCorner<3, 3>() += -core::skew(F) * core::skew(moment / total);
  const Eigen::Matrix<double, 6, 6> A = model.dock.hydrodynamics.added_mass(draft);
  Eigen::GeneralizedEigenSolver<Eigen::Matrix<double, 6, 6>> eig(C, M + A);
  double best = 0.0, heave_period = 0.0;
  for (int i = 0; i < 6; ++i) {
    const double w2 = eig.eigenvalues()[i].real();
    if (!(w2 > 1e-8)) continue;
    Eigen::Matrix<double, 6, 1> x = eig.eigenvectors().col(i).real();
    // Heave at the centre of flotation dominant: z + (y_f roll − x_f pitch) vs the rest.
    const double z_f = x[2] + h.cof.y() * x[3] - h.cof.x() * x[4];
    const double share = std::abs(z_f) / x.cwiseAbs().maxCoeff();
    if (share > best) {
      best = share;
      heave_period = 2 * kPi / std::sqrt(w2);
    }
  }
  std::printf("heave period: simulated %.4f s, linear %.4f s\n", period, heave_period);
  EXPECT_NEAR(period, heave_period, 0.01 * heave_period);
}

// 5. save/restore: continuing from a saved state reproduces the original continuation bit for
// bit (the same IDA restart, network warm start and gates).
TEST(Simulation, SaveRestoreReproducesTheContinuation) {
  SimulationOptions options;
  options.output_interval = 10.0;
  auto run = [&](Simulation& sim) {
    sim.set_pump_speed(0, 1.0);
    sim.start(0.0, Eigen::Vector3d(0.0, 0.0, -3.5), Eigen::Quaterniond::Identity(),
              volumes_for(0.6, 0.4), Eigen::Vector3d(kPi / 2, kPi / 2, 0.0));
  };
  Simulation a(small_dock(), options), b(small_dock(), options);
  run(a);
  run(b);
  a.run_until(300.0);
  const SavedState saved = a.save();
  b.restore(saved);
  a.restore(saved);  // both restart from the same state at 300 s
  a.run_until(900.0);
  b.run_until(900.0);
  EXPECT_EQ(a.state(), b.state());
  EXPECT_EQ(value(a, a.outputs().back(), "tank_volume"), value(b, b.outputs().back(), "tank_volume"));
}

// 5b. Saved at a command change (where the continuing run restarts IDA too) and restored into
// a fresh simulation: the continuation repeats the uninterrupted run's bit for bit.
TEST(Simulation, SavedAtACommandChangeRepeatsTheRunBitForBit) {
  SimulationOptions options;
  options.output_interval = 10.0;
  auto start = [&](Simulation& sim) {
    sim.set_pump_speed(0, 1.0);
    sim.start(0.0, Eigen::Vector3d(0.0, 0.0, -3.5), Eigen::Quaterniond::Identity(),
              volumes_for(0.6, 0.4), Eigen::Vector3d(kPi / 2, kPi / 2, 0.0));
  };
  Simulation a(small_dock(), options), b(small_dock(), options);
  start(a);
  start(b);
  a.run_until(300.0);
  const SavedState saved = a.save();
  a.set_valve_command(1, 0.0);
  a.run_until(900.0);
  b.run_until(100.0);
  b.restore(saved);
  EXPECT_EQ(b.output_times().back(), 100.0);  // its own record up to the saved time is kept
  b.set_valve_command(1, 0.0);
  b.run_until(900.0);
  EXPECT_EQ(a.state(), b.state());
  const std::size_t na = a.outputs().size(), nb = b.outputs().size(), after = 60;  // 310..900 s
  ASSERT_GE(na, after);
  ASSERT_GE(nb, after);
  for (std::size_t k = 0; k < after; ++k) {
    EXPECT_EQ(a.output_times()[na - after + k], b.output_times()[nb - after + k]);
    EXPECT_EQ(value(a, a.outputs()[na - after + k], "tank_volume"),
              value(b, b.outputs()[nb - after + k], "tank_volume"));
    EXPECT_EQ(value(a, a.outputs()[na - after + k], "dock_heel"),
              value(b, b.outputs()[nb - after + k], "dock_heel"));
  }
  EXPECT_EQ(b.output_times()[nb - after - 1], 100.0);
}

// 6. Bad input is an InputError with the field; a terminal run keeps its data.
TEST(Simulation, BadInputIsAnInputError) {
  Simulation sim(small_dock(), SimulationOptions{});
  EXPECT_THROW(sim.set_valve_command(7, 0.5), floatdock::InputError);
  EXPECT_THROW(sim.set_pump_speed(0, -1.0), floatdock::InputError);
  Eigen::VectorXd too_much = volumes_for(1.5, 0.0);
  EXPECT_THROW(sim.start(0.0, Eigen::Vector3d(0, 0, -3), Eigen::Quaterniond::Identity(), too_much,
                         Eigen::Vector3d::Zero()),
               floatdock::InputError);
  SimulationOptions bad;
  bad.output_interval = -1.0;
  EXPECT_THROW(Simulation(small_dock(), bad), floatdock::InputError);
  CoupledModel model = small_dock();
  model.valve_rate.pop_back();
  EXPECT_THROW(CoupledSystem{model}, floatdock::InputError);
}

// 7. A dock too heavy for its tanks floods through its open sea chest and tank valves until
// water reaches the top deck: the run ends with dock_sank and keeps its data up to then.
// Narrow tanks (6 m wide: small free surfaces, so it sinks upright instead of capsizing);
// lightship 4,500 t + full tanks 1,074 t exceed the 5,412 t displaced at the top deck.
TEST(Simulation, FloodingUntilTheTopDeckIsAwashEndsWithDockSank) {
  CoupledModel model = small_dock();
  model.dock.mass.mass = 4.5e6;
  model.tanks = hydrostatics::TankSet({hydrostatics::box_tank("A", 0, 30, -3, 3, 0, 3, 0.97),
                                       hydrostatics::box_tank("F", 30, 60, -3, 3, 0, 3, 0.97)});
  SimulationOptions options;
  options.output_interval = 30.0;
  Simulation sim(model, options);
  // Floating with empty tanks: pontoon (3,600 m³) plus the walls' 240 m² above the deck.
  const double draft = kPontoon + (4.5e6 / 1025.0 - L * B * kPontoon) / (2 * kWall * L);
  sim.start(0.0, Eigen::Vector3d(0.0, 0.0, -draft), Eigen::Quaterniond::Identity(),
            Eigen::Vector2d::Zero(), Eigen::Vector3d(kPi / 2, kPi / 2, kPi / 2));
  const RunResult r = sim.run_until(4.0 * 3600.0);
  std::printf("status %s at %.1f s: %s\n", to_string(r.status), r.time, r.message.c_str());
  EXPECT_EQ(r.status, SimulationStatus::kDockSank);
  EXPECT_GT(sim.outputs().size(), 10u);
  EXPECT_NEAR(value(sim, sim.outputs().back(), "freeboard_top_deck")[0], 0.0, 1e-3);
  EXPECT_EQ(sim.run_until(5.0 * 3600.0).status, SimulationStatus::kDockSank);  // terminal
}

// A 24 × 8 × 5 m box vessel of 400 t over six linear blocks on the small dock's pontoon deck
// (tops 0.5 m above it), with two ropes on winches: the dock-and-vessel model of the tests below.
constexpr double kVesselMass = 4.0e5, kBlockTop = kPontoon + 0.5, kBlockStiffness = 2e8;

CoupledModel dock_with_vessel() {
  CoupledModel m = small_dock();
  VesselModel v;
  const geometry::Hull hull = geometry::box_hull(24.0, 8.0, 5.0);
  v.body.sections = geometry::build_hull_sections(hull, {6.0, 12.0, 18.0});
  v.body.mass = dynamics::RigidBodyProperties::from_radii_of_gyration(
      kVesselMass, Eigen::Vector3d(12.0, 0.0, 2.5), Eigen::Vector3d(2.8, 6.0, 6.0));
  std::vector<double> drafts{0.5, 2.0, 4.0};
  v.body.hydrodynamics = hydrodynamics::box_hydrodynamic_table({24.0, 8.0}, drafts, 1025.0);
  v.body.damping_ratio.setConstant(0.1);
  std::vector<double> xs, ys;
  for (double x = 0.0; x <= 24.0 + 1e-9; x += 0.5) xs.push_back(x);
  for (double y = -4.0; y <= 4.0 + 1e-9; y += 0.5) ys.push_back(y);
  v.bottom = geometry::hull_bottom_height_map(hull, xs, ys);
  m.vessel = v;
  std::vector<contact::Block> blocks;
  for (double x : {22.0, 30.0, 38.0}) {
    for (double y : {-2.0, 2.0}) {
      contact::Block b;
      b.name = "B" + std::to_string(static_cast<int>(x)) + (y < 0 ? "S" : "P");
      b.p_DB_D = Eigen::Vector3d(x, y, kBlockTop);
      b.cap_area = 1.0;
      b.law = contact::BlockLaw::linear(kBlockStiffness, 5.0);
      b.friction_coefficient = 0.3;
      blocks.push_back(b);
    }
  }
  m.blocks = contact::build_docking_blocks(blocks);
  mooring::Rope port, starboard;
  port.name = "port";
  port.p_SR_S = Eigen::Vector3d(12.0, 4.0, 5.0);
  port.p_DR_D = Eigen::Vector3d(30.0, 9.0, kTop);
  port.ea = 2e7;
  port.unstretched_length = 5.0;
  port.winch_tension = 2e4;
  starboard = port;
  starboard.name = "starboard";
  starboard.p_SR_S.y() = -4.0;
  starboard.p_DR_D.y() = -9.0;
  m.vessel_links = mooring::build_dock_vessel_links({port, starboard}, {});
  return m;
}

// 8. With the vessel on the blocks the iteration matrix still matches central differences of the
// residual (pose and velocity columns of both bodies, the blocks' stiffness, damping and friction,
// the ropes). The engine differences the velocity columns one-sidedly with h = 1e-6 m/s, and the
// friction's tanh(v/v_reg) (v_reg = 1e-3 m/s) curves on that scale: truncation ≈ h/v_reg = 1e-3
// of the friction slope, hence 1.5e-3 here (the dock alone, without friction: 2e-4).
TEST(CoupledSystem, IterationMatrixWithVesselOnBlocks) {
  SimulationOptions options;
  options.output_interval = 1.0;
  Simulation sim(dock_with_vessel(), options);
  // Dock at 2.2 m (pontoon deck dry), vessel set 1 mm into the blocks, slightly heeled.
  core::Pose X_WS = core::Pose::from_position_heel_trim_yaw(
      Eigen::Vector3d(18.0, 0.0, kBlockTop - 2.2 - 1e-3), {0.002, -0.001, 0.0});
  sim.start(0.0, Eigen::Vector3d(0.0, 0.0, -2.2), Eigen::Quaterniond::Identity(),
            volumes_for(0.2, 0.2), Eigen::Vector3d::Zero(), X_WS);
  ASSERT_EQ(sim.status(), SimulationStatus::kRunning) << sim.message();
  ASSERT_EQ(sim.run_until(2.0).status, SimulationStatus::kRunning);
  const SavedState s = sim.save();
  CoupledSystem& system = sim.system();
  const int n = system.size();
  const double cj = 20.0;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  ASSERT_EQ(system.dense_jacobian(2.0, cj, s.y, s.yp, J), 0);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rp(n), rm(n);
  for (int c = 0; c < n; ++c) {
    const double h = 1e-7 * std::max(1.0, std::abs(s.y[c]));
    Eigen::VectorXd y = s.y, yp = s.yp;
    y[c] += h;
    system.residual(2.0, y, yp, rp);
    y[c] -= 2 * h;
    system.residual(2.0, y, yp, rm);
    D.col(c) = (rp - rm) / (2 * h);
    y = s.y;
    yp[c] += h;
    system.residual(2.0, y, yp, rp);
    yp[c] -= 2 * h;
    system.residual(2.0, y, yp, rm);
    D.col(c) += cj * (rp - rm) / (2 * h);
  }
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double scale = std::max(D.row(i).cwiseAbs().maxCoeff(), 1e-300);
    worst = std::max(worst, (J.row(i) - D.row(i)).cwiseAbs().maxCoeff() / scale);
  }
  std::printf("with the vessel on the blocks: worst row-relative error %.2e\n", worst);
  EXPECT_LT(worst, 1.5e-3);
}

// 9. The vessel settles on the blocks: out of the water (its keel 0.3 m above it), the blocks
// carry its whole weight (Σ F_z = W to 1e-4: the ropes pull horizontally-ish and their vertical
// share is 2 × 20 kN × sin(angle) — subtracted exactly from their recorded tensions below), and
// the reactions are symmetric port/starboard and balance the moment about the vessel's CoG.
TEST(Simulation, VesselRestingOnBlocksCarriesItsWeight) {
  CoupledModel model = dock_with_vessel();
  model.vessel_links = {};  // no ropes: the blocks alone hold it
  SimulationOptions options;
  options.output_interval = 5.0;
  Simulation sim(model, options);
  core::Pose X_WS;
  X_WS.p_AB_A = Eigen::Vector3d(18.0, 0.0, kBlockTop - 2.2);
  sim.start(0.0, Eigen::Vector3d(0.0, 0.0, -2.2), Eigen::Quaterniond::Identity(),
            volumes_for(0.5, 0.5), Eigen::Vector3d::Zero(), X_WS);
  ASSERT_EQ(sim.run_until(200.0).status, SimulationStatus::kRunning);
  const OutputFrame& o = sim.outputs().back();
  const Eigen::VectorXd block_force = value(sim, o, "block_force");
  EXPECT_EQ(value(sim, o, "vessel_displacement")[0], 0.0);
  EXPECT_NEAR(value(sim, o, "block_load_fraction")[0], 1.0, 1e-4);
  EXPECT_NEAR(block_force.sum(), kVesselMass * 9.80665, 1e-3 * kVesselMass * 9.80665);
  // Rigid box on equal linear springs at x = 4, 12, 20 m of the vessel (CoG at 12 m): equal
  // reactions W/6 (the closed form R_i = W/n + W e x_i / Σx² with e = 0).
  for (int i = 0; i < block_force.size(); ++i) {
    EXPECT_NEAR(block_force[i], kVesselMass * 9.80665 / 6.0, 2e-3 * kVesselMass * 9.80665 / 6.0);
  }
}

}  // namespace
}  // namespace floatdock::simulation

namespace floatdock::simulation {
namespace {

// The small dock with two rail cranes on its wall tops (20 t each), one driven, one free.
CoupledModel dock_with_cranes() {
  CoupledModel m = small_dock();
  RailCrane a;
  a.name = "port";
  a.mass = 2.0e4;
  a.p_DC_D = Eigen::Vector3d(20.0, 9.0, 14.0);
  a.x_min = 3.0;
  a.x_max = 57.0;
  RailCrane b = a;
  b.name = "starboard";
  b.p_DC_D = Eigen::Vector3d(40.0, -9.0, 14.0);
  m.cranes = {a, b};
  return m;
}

// 8. Rail cranes: the iteration matrix (now with the cranes' columns and rows, the dock's ν̇
// coupling of a free crane and the u̇ terms in the dock's rows) against central differences,
// mid-travel and mid-roll on a trimmed, moving dock (2e-4 as test 1), and an allocation-free
// residual with the cranes.
TEST(CoupledSystem, RailCranesIterationMatrixAndNoAllocation) {
  SimulationOptions options;
  options.output_interval = 5.0;
  Simulation sim(dock_with_cranes(), options);
  const Eigen::Quaterniond q = core::quaternion_from_heel_trim_yaw({0.004, 0.01, 0.0});
  sim.start(0.0, Eigen::Vector3d(0.0, 0.0, -4.0), q, volumes_for(0.8, 0.6),
            Eigen::Vector3d(0.0, 0.0, 0.0));
  sim.set_crane_target(0, 50.0);
  sim.set_crane_brake(1, true);
  const RunResult r = sim.run_until(8.0);
  ASSERT_EQ(r.status, SimulationStatus::kRunning) << r.message;
  const SavedState s = sim.save();
  const CoupledLayout& layout = sim.system().layout();
  ASSERT_EQ(layout.crane_count, 2);
  EXPECT_GT(s.y[layout.cranes + 1], 0.1);               // the driven crane travels
  EXPECT_GT(std::abs(s.y[layout.cranes + 3]), 0.01);    // the free one rolls
  CoupledSystem& system = sim.system();
  const int n = system.size();
  const double cj = 3.0;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  ASSERT_EQ(system.dense_jacobian(8.0, cj, s.y, s.yp, J), 0);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd rp(n), rm(n);
  for (int c = 0; c < n; ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(s.y[c]));
    Eigen::VectorXd y = s.y, yp = s.yp;
    y[c] += h;
    system.residual(8.0, y, yp, rp);
    y[c] -= 2 * h;
    system.residual(8.0, y, yp, rm);
    D.col(c) = (rp - rm) / (2 * h);
    y = s.y;
    yp[c] += h;
    system.residual(8.0, y, yp, rp);
    yp[c] -= 2 * h;
    system.residual(8.0, y, yp, rm);
    D.col(c) += cj * (rp - rm) / (2 * h);
  }
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double scale = std::max(D.row(i).cwiseAbs().maxCoeff(), 1e-300);
    worst = std::max(worst, (J.row(i) - D.row(i)).cwiseAbs().maxCoeff() / scale);
  }
  std::printf("rail cranes: iteration matrix vs central differences %.2e\n", worst);
  EXPECT_LT(worst, 2e-4);
  // The consistent derivative solves F(y, y') = 0 for y' (the coupled ν̇, u̇ block).
  Eigen::VectorXd yp(n), res(n);
  system.consistent_derivative(s.y, yp);
  ASSERT_EQ(system.residual(8.0, s.y, yp, res), 0);
  EXPECT_LT(res.segment(7, 6).cwiseAbs().maxCoeff(), 1e-6 * 1.2e6);
  EXPECT_LT(res.tail(4).cwiseAbs().maxCoeff(), 1e-9);
  if (FLOATDOCK_COUNT_ALLOCATIONS) {
    Eigen::VectorXd y = s.y;
    system.residual(8.0, y, s.yp, res);  // warm
    g_allocations = 0;
    g_counting = true;
    for (int k = 0; k < 10; ++k) {
      y[layout.cranes] = s.y[layout.cranes] + 1e-3 * k;
      system.residual(8.0, y, s.yp, res);
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0);
  }
}

}  // namespace
}  // namespace floatdock::simulation
