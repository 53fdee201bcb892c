// Sets of ballast tanks (floatdock/hydrostatics/tank.hpp): FD150's 32 tanks evaluated without
// allocating, their totals and names, the free-surface correction, the Jacobian from the stored
// sums against finite differences, sounding tables and the inside-the-hull check. This file
// interposes malloc for the whole hydrostatics_test executable (allocation_counter.hpp).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "tank_test_support.hpp"

using namespace tank_test;

namespace {

// Empty, full and partial tanks mixed (one in eight empty, one in eight full).
Eigen::VectorXd fd150_test_volumes(const fh::TankSet& set) {
  Eigen::VectorXd volumes(static_cast<Eigen::Index>(set.size()));
  for (Eigen::Index i = 0; i < volumes.size(); ++i) {
    const double capacity = set[static_cast<std::size_t>(i)].capacity();
    volumes[i] = i % 8 == 0 ? 0.0 : i % 8 == 1 ? capacity : capacity * (i % 8) / 8.5;
  }
  return volumes;
}

}  // namespace

// 7. TankSet evaluation of the 32 FD150 tanks allocates nothing: every heap allocation of the
// process (malloc, calloc, realloc; operator new and Eigen both end there) is counted around the
// call. By construction: vertex buffers and states are sized in TankSetWorkspace, the level
// solve is a template taking a lambda (no std::function), fixed-size Eigen types live on the
// stack, and error strings are built only on the throwing path.
TEST(TankSet, EvaluateAllocatesNothing) {
  const fh::TankSet set = fd150_tanks();
  ASSERT_EQ(set.size(), 32u);
  fh::TankSetWorkspace workspace(set);
  const Eigen::VectorXd volumes = fd150_test_volumes(set);
  const fh::FloatingPose pose{-3.0, radians_from_degrees(2.0), radians_from_degrees(0.5)};
  fh::evaluate_tanks(set, pose, volumes, workspace);  // warm-up
#if FLOATDOCK_COUNT_ALLOCATIONS
  g_allocations = 0;
  g_counting = true;
  { std::vector<double> probe(10); }  // the counter is live
  g_counting = false;
  ASSERT_GE(g_allocations.load(), 1);
  g_allocations = 0;
  g_counting = true;
  for (int repeat = 0; repeat < 10; ++repeat) {
    fh::evaluate_tanks(set, pose, volumes, workspace);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
#else
  GTEST_SKIP() << "allocation counting needs glibc";
#endif
}

// The hull half of a residual evaluation: the slabs of FD150 (stations at the tank bulkheads and
// every 2.5 m), clipped at a heeled, trimmed and deflected pose, allocate nothing either.
TEST(HullSlabs, EvaluateAllocatesNothing) {
  std::vector<double> stations;
  for (double x = 2.5; x < 150.0; x += 2.5) stations.push_back(x);
  for (int k = 1; k < 8; ++k) stations.push_back(18.75 * k);
  const auto sections =
      fg::build_hull_sections(fg::u_dock_hull(150.0, 40.0, 4.5, 4.0, 16.0), stations);
  fh::HullWorkspace workspace(sections);
  const fh::FloatingPose pose{-8.0, radians_from_degrees(1.5), radians_from_degrees(0.3)};
  const Eigen::VectorXd offsets =
      Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(sections.stations.size()), 0.0, 0.05);
  fh::evaluate_hull(sections, pose, offsets, workspace);  // warm-up
#if FLOATDOCK_COUNT_ALLOCATIONS
  g_allocations = 0;
  g_counting = true;
  for (int repeat = 0; repeat < 10; ++repeat) {
    fh::evaluate_hull(sections, pose, offsets, workspace);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
#else
  GTEST_SKIP() << "allocation counting needs glibc";
#endif
}

TEST(TankSet, EvaluateTotalsAreTheStatesSums) {
  const fh::TankSet set = fd150_tanks();
  fh::TankSetWorkspace workspace(set);
  const Eigen::VectorXd volumes = fd150_test_volumes(set);
  const fh::FloatingPose pose{-3.0, radians_from_degrees(2.0), radians_from_degrees(0.5)};
  fh::evaluate_tanks(set, pose, volumes, workspace);
  // The totals are the states' sums.
  double mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < set.size(); ++i) {
    const fh::TankState& s = workspace.states[i];
    EXPECT_NEAR(s.volume, volumes[static_cast<Eigen::Index>(i)], 0.0);
    mass += s.mass;
    moment += s.mass * s.centroid_E;
  }
  EXPECT_NEAR(workspace.total_mass, mass, 1e-12 * mass);
  EXPECT_LT((workspace.total_mass_moment_E - moment).norm(), 1e-12 * moment.norm());
}

TEST(TankSet, NamesAndSizes) {
  const fh::TankSet set = fd150_tanks();
  EXPECT_EQ(set.index_of("WS4"), 31u);
  EXPECT_EQ(set[set.index_of("P5C")].name(), "P5C");
  EXPECT_THROW(set.index_of("P9P"), InputError);
  // Capacities from docs/reference_dock.md: 8 × 0.97 × 18.75 × 4.5 × (13 + 14 + 13) + 8 × 0.95 × 37.5
  // × 4 × 6 m³.
  const double expected = 8 * 0.97 * 18.75 * 4.5 * 40 + 8 * 0.95 * 37.5 * 4 * 6;
  EXPECT_NEAR(set.total_capacity(), expected, 1e-12 * expected);
  std::vector<fh::Tank> twice = {p2p(), p2p()};
  EXPECT_THROW(fh::TankSet{twice}, InputError);
  fh::TankSetWorkspace workspace(set);
  EXPECT_THROW(fh::evaluate_tanks(set, {}, Eigen::VectorXd::Zero(31), workspace), InputError);
  Eigen::VectorXd too_much = Eigen::VectorXd::Zero(32);
  too_much[5] = 1e6;
  try {
    fh::evaluate_tanks(set, {}, too_much, workspace);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tank 'P2S'"), std::string::npos) << e.what();
  }
}

// 8. Free-surface correction of N identical upright box tanks (Biran & López-Pulido 2014, the
// free-surface effect): GG_fs = N ρ_t (l b³/12)/(ρ∇) transversely and N ρ_t (b l³/12)/(ρ∇)
// longitudinally, for μ = 1. With μ < 1 the correction is μ times that (the documented definition:
// the water's integrals are μ × the geometry's). Empty and full tanks add nothing. Exact: 1e-12.
TEST(FreeSurfaceCorrection, IdenticalUprightBoxes) {
  const double l = 12.0, b = 8.0, rho_tank = 1000.0, rho = 1025.0, displaced = 30000.0;
  const int N = 5;
  for (const double mu : {1.0, 0.97}) {
    std::vector<fh::TankState> states;
    for (int k = 0; k < N; ++k) {
      const fh::Tank tank = fh::box_tank("T" + std::to_string(k), 10.0 * k, 10.0 * k + l, -b / 2,
                                         b / 2, 0, 3, mu, rho_tank);
      states.push_back(evaluate(tank, {-1.0, 0, 0}, (0.2 + 0.1 * k) * tank.capacity()));
    }
    const fh::Tank other = fh::box_tank("X", 0, 5, 0, 5, 0, 5, mu, rho_tank);
    states.push_back(evaluate(other, {}, 0.0));
    states.push_back(evaluate(other, {}, other.capacity()));
    const fh::FreeSurfaceCorrection gg = fh::free_surface_correction(states, rho, displaced);
    const double gg_t = mu * N * rho_tank * (l * b * b * b / 12) / (rho * displaced);
    const double gg_l = mu * N * rho_tank * (b * l * l * l / 12) / (rho * displaced);
    EXPECT_NEAR(gg.transverse, gg_t, 1e-12 * gg_t);
    EXPECT_NEAR(gg.longitudinal, gg_l, 1e-12 * gg_l);
    if (mu == 1.0) report("GG_fs,T of 5 upright 12 × 8 m tanks, ∇ = 30000 m³ (m)", gg.transverse);
  }
  EXPECT_THROW(fh::free_surface_correction({}, 0.0, 1.0), InputError);
  EXPECT_THROW(fh::free_surface_correction({}, 1025.0, -1.0), InputError);
  EXPECT_EQ(fh::free_surface_correction({}, 1025.0, 1.0).transverse, 0.0);
}

// 9. The stored sums give the tank's contribution to the equilibrium Jacobian:
// clipped_region_derivative(water, level − z_origin, fixed_volume = true) composed with the map
// from (z_origin, heel, trim) to the body's (δt, ω) (as in equilibrium.cpp) matches central
// differences of the water's (V, ∫x dV, ∫y dV) in E at fixed V_w. Step 1e-6 (m, rad): the
// truncation error h²|∂³Q| ~ 1e-12 × V L, round-off ~ 1e-16 V L/h ~ 1e-10 V L; checked to 1e-7
// of the largest entry.
TEST(Tank, JacobianFromTheStoredSumsMatchesFiniteDifferences) {
  const fh::TankSet set = fd150_tanks();
  double worst = 0.0;
  for (const fh::Tank* tank : {&set[set.index_of("P8P")], &set[set.index_of("WS1")]}) {
    for (const auto& [fill, pose] : {std::pair{0.45, fh::FloatingPose{-3.0, 0.1, 0.03}},
                                     std::pair{0.05, fh::FloatingPose{-1.0, -0.25, 0.02}},
                                     std::pair{0.93, fh::FloatingPose{-6.0, 0.3, -0.05}}}) {
      const double V = fill * tank->capacity();
      const fh::TankState s = evaluate(*tank, pose, V);
      ASSERT_EQ(s.fill, fh::TankFill::kPartial);
      const Eigen::Matrix<double, 3, 6> D =
          fh::clipped_region_derivative(s.water, s.level - pose.z_origin, true);
      Eigen::Matrix<double, 6, 3> T = Eigen::Matrix<double, 6, 3>::Zero();
      T(2, 0) = 1.0;                  // z_origin: translation along E z
      T(3, 1) = std::cos(pose.trim);  // heel: rotation about R_y(trim) e_x
      T(5, 1) = -std::sin(pose.trim);
      T(4, 2) = 1.0;  // trim: rotation about e_y
      const Eigen::Matrix3d J = D * T;
      auto sums = [&](const fh::FloatingPose& p) {
        const fh::TankState t = evaluate(*tank, p, V);
        return Eigen::Vector3d(t.water.volume, t.water.first_moment.x(), t.water.first_moment.y());
      };
      const double h = 1e-6;
      Eigen::Matrix3d fd;
      for (int j = 0; j < 3; ++j) {
        fh::FloatingPose plus = pose, minus = pose;
        double* p_plus = j == 0 ? &plus.z_origin : j == 1 ? &plus.heel : &plus.trim;
        double* p_minus = j == 0 ? &minus.z_origin : j == 1 ? &minus.heel : &minus.trim;
        *p_plus += h;
        *p_minus -= h;
        fd.col(j) = (sums(plus) - sums(minus)) / (2 * h);
      }
      const double scale = J.cwiseAbs().maxCoeff();
      EXPECT_LT((J - fd).cwiseAbs().maxCoeff(), 1e-7 * scale)
          << tank->name() << " fill " << fill << "\nJ\n"
          << J << "\nfd\n"
          << fd;
      worst = std::max(worst, (J - fd).cwiseAbs().maxCoeff() / scale);
    }
  }
  report("tank Jacobian vs central differences: worst |J − FD| / max|J|", worst);
}

// 10. Sounding tables. Box: V(z) = μ l b (z − z0), linear, so rows and interpolated lookups are
// exact (1e-12). Hopper: rows are exact against V(z) = μ L ∫w (1e-12); between rows on the
// sloping part V is quadratic and linear interpolation overestimates by exactly
// (Δz)²/8 · V''(z) = (Δz)²/8 · μ L · 4/3 at each interval's midpoint (chord of a parabola).
TEST(SoundingTable, BoxAndHopperAgainstClosedForms) {
  const fh::Tank box = p2p();
  const fh::SoundingTable t = fh::sounding_table(box, 10);
  ASSERT_EQ(t.level.size(), 10u);
  EXPECT_EQ(t.tank, "P2P");
  EXPECT_EQ(t.level.front(), kZ0);
  EXPECT_EQ(t.level.back(), kZ1);
  for (std::size_t k = 0; k < t.level.size(); ++k) {
    const double depth = t.level[k] - kZ0;
    EXPECT_NEAR(t.volume[k], kMu * kLen * kBreadth * depth, 1e-12 * box.capacity());
    EXPECT_NEAR(t.vcg[k], kZ0 + depth / 2, 1e-12 * kHeight);
    EXPECT_NEAR(t.lcg[k], 0.5 * (kX0 + kX1), 1e-12 * kX1);
    EXPECT_NEAR(t.tcg[k], 0.5 * (kY0 + kY1), 1e-12 * kY1);
    const bool interior = k > 0 && k + 1 < t.level.size();
    EXPECT_NEAR(t.i_t[k], interior ? kLen * std::pow(kBreadth, 3) / 12 : 0.0,
                1e-12 * kLen * std::pow(kBreadth, 3));
  }
  EXPECT_NEAR(fh::volume_at_level(t, 1.234), kMu * kLen * kBreadth * 1.234, 1e-12 * box.capacity());
  EXPECT_NEAR(fh::level_at_volume(t, 0.37 * box.capacity()), kZ0 + 0.37 * kHeight, 1e-12 * kHeight);
  EXPECT_EQ(fh::level_at_volume(t, 0.0), kZ0);
  EXPECT_EQ(fh::level_at_volume(t, box.capacity()), kZ1);
  EXPECT_THROW(fh::volume_at_level(t, kZ1 + 0.1), InputError);
  EXPECT_THROW(fh::level_at_volume(t, 1.01 * box.capacity()), InputError);
  EXPECT_THROW(fh::sounding_table(box, 1), InputError);
  EXPECT_THROW(fh::sounding_table(box, std::vector<double>{1.0, 1.0}), InputError);

  const double mu = 0.95, L = kHopperX1 - kHopperX0;
  const fh::Tank hopper = hopper_tank(mu);
  const fh::SoundingTable h = fh::sounding_table(hopper, 21);  // Δz = 0.25 m
  for (std::size_t k = 0; k < h.level.size(); ++k) {
    EXPECT_NEAR(h.volume[k], mu * hopper_geometric_volume(h.level[k]), 1e-12 * hopper.capacity());
  }
  const double dz = 0.25;
  for (double mid = dz / 2; mid < 3.0; mid += dz) {
    const double bias = dz * dz / 8 * mu * L * 4.0 / 3.0;
    EXPECT_NEAR(fh::volume_at_level(h, mid) - mu * hopper_geometric_volume(mid), bias,
                1e-12 * hopper.capacity());
  }
  // Level grids beyond the tank: 0 below, the capacity above; the inverse of 0 is the bottom.
  const fh::SoundingTable wide = fh::sounding_table(hopper, std::vector<double>{-1, 0, 2.5, 5, 6});
  EXPECT_EQ(wide.volume[0], 0.0);
  EXPECT_EQ(wide.volume[4], hopper.capacity());
  EXPECT_EQ(fh::level_at_volume(wide, 0.0), 0.0);
}

// 11. The inside-the-hull check on the FD150 U-section: the 32 reference tanks pass (their faces
// lie on the hull's), a tank spanning the open well between the wing walls, one in the well
// and one through the bottom do not.
TEST(TankInsideHull, Fd150TanksPassMisplacedTanksFail) {
  const fg::Hull hull = fd150_hull();
  EXPECT_NEAR(hull.volume(), 150 * (40 * 4.5 + 2 * 4 * 11.5), 1e-9 * hull.volume());
  EXPECT_NO_THROW(fh::check_tanks_inside_hull(fd150_tanks(), hull));
  auto message_of = [&](const fh::Tank& tank) -> std::string {
    try {
      fh::check_tank_inside_hull(tank, hull);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no InputError)";
  };
  const std::string spanning = message_of(fh::box_tank("WX", 0, 37.5, -20, 20, 4.5, 10.5, 0.95));
  EXPECT_NE(spanning.find("tank 'WX': outside the hull 'FD150 test hull'"), std::string::npos)
      << spanning;
  const std::string well = message_of(fh::box_tank("IN", 50, 60, -5, 5, 6, 8, 1.0));
  EXPECT_NE(well.find("tank 'IN': outside the hull"), std::string::npos) << well;
  const std::string below = message_of(fh::box_tank("LOW", 50, 60, -5, 5, -0.5, 3, 1.0));
  EXPECT_NE(below.find("tank 'LOW': outside the hull"), std::string::npos) << below;
  EXPECT_NE(below.find("bounds"), std::string::npos) << below;
}
