// Equilibrium and GZ of a box barge against the wall-sided closed forms (exact for a box while
// the deck edge stays dry and the bilge wet). The closed forms reduce to one scalar equation for
// the angle, solved here by bisection to 1e-15: an independent reference.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "floatdock/core/errors.hpp"
#include "floatdock/core/rotation.hpp"
#include "floatdock/geometry/hull_builders.hpp"
#include "floatdock/hydrostatics/equilibrium.hpp"

namespace fg = floatdock::geometry;
namespace fh = floatdock::hydrostatics;
using floatdock::core::radians_from_degrees;

namespace {
constexpr double kL = 100.0, kB = 20.0, kD = 10.0, kRho = 1025.0;

double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((f(lo) < 0) == (f(mid) < 0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

fg::HullSections box_sections() { return fg::build_hull_sections(fg::box_hull(kL, kB, kD), {}); }
}  // namespace

TEST(Equilibrium, BoxWithTrimmingMomentMatchesWallSidedForm) {
  const double T = 4.0, m = kRho * kL * kB * T;
  const Eigen::Vector3d cog(kL / 2 + 3.0, 0.0, 6.0);
  const auto result = fh::solve_equilibrium(box_sections(), {m, cog}, {});
  ASSERT_EQ(result.status, fh::EquilibriumStatus::kConverged) << result.message;
  // x_B − x_G + tan θ (z_B − z_G) = 0 with x_B = L/2 + L² tan θ/(12T),
  // z_B = T/2 + L² tan² θ/(24T) (B and G on one vertical).
  const double theta = bisect(
      [&](double th) {
        const double t = std::tan(th);
        return kL / 2 + kL * kL * t / (12 * T) - cog.x() +
               t * (T / 2 + kL * kL * t * t / (24 * T) - cog.z());
      },
      -0.5, 0.5);
  EXPECT_NEAR(result.pose.trim, theta, 1e-10);
  EXPECT_NEAR(result.pose.heel, 0.0, 1e-12);
  EXPECT_NEAR(result.hydrostatics.draft_mid, T, 1e-9);
  EXPECT_NEAR(result.hydrostatics.volume, kL * kB * T, 1e-9 * kL * kB * T);
}

TEST(Equilibrium, BoxWithHeelingMomentMatchesWallSidedForm) {
  const double T = 4.0, m = kRho * kL * kB * T;
  const Eigen::Vector3d cog(kL / 2, 0.5, 6.0);  // 0.5 m to port
  const auto result = fh::solve_equilibrium(box_sections(), {m, cog}, {});
  ASSERT_EQ(result.status, fh::EquilibriumStatus::kConverged) << result.message;
  // (y_B − y_G) cos φ − (z_B − z_G) sin φ = 0, y_B = −B² tan φ/(12T).
  const double phi = bisect(
      [&](double ph) {
        const double t = std::tan(ph);
        return -kB * kB * t / (12 * T) - cog.y() - t * (T / 2 + kB * kB * t * t / (24 * T) - cog.z());
      },
      -0.5, 0.5);
  ASSERT_LT(phi, 0.0);  // weight to port: port side down
  EXPECT_NEAR(result.pose.heel, phi, 1e-10);
  EXPECT_NEAR(result.pose.trim, 0.0, 1e-12);
}

TEST(Equilibrium, MetacentricHeightsOfAnUprightBox) {
  // GM_T = KB + BM_T − KG = T/2 + B²/(12T) − KG; GM_L likewise with L.
  const double T = 3.0, KG = 5.0, m = kRho * kL * kB * T;
  const auto result = fh::solve_equilibrium(box_sections(), {m, {kL / 2, 0, KG}}, {});
  ASSERT_EQ(result.status, fh::EquilibriumStatus::kConverged);
  EXPECT_NEAR(result.gm_t, T / 2 + kB * kB / (12 * T) - KG, 1e-9);
  EXPECT_NEAR(result.gm_l, T / 2 + kL * kL / (12 * T) - KG, 1e-7);
}

TEST(Equilibrium, TooHeavyHullSinks) {
  const double m = 1.01 * kRho * kL * kB * kD;
  const auto result = fh::solve_equilibrium(box_sections(), {m, {kL / 2, 0, 5}}, {});
  EXPECT_EQ(result.status, fh::EquilibriumStatus::kSinks);
  EXPECT_NE(result.message.find("submerged"), std::string::npos);
}

TEST(GzCurve, WallSidedFormulaForABox) {
  // GZ = sin φ (GM + ½ BM tan² φ) while wall-sided: here tan φ ≤ min(T, D − T)/(B/2) = 0.4.
  const double T = 4.0, KG = 6.0, m = kRho * kL * kB * T;
  const double BM = kB * kB / (12 * T), GM = T / 2 + BM - KG;
  std::vector<double> heels;
  for (double deg = 0; deg <= 20.0; deg += 2.5) heels.push_back(radians_from_degrees(deg));
  for (bool free_trim : {true, false}) {
    const auto curve = fh::gz_curve(box_sections(), {m, {kL / 2, 0, KG}}, heels, free_trim, {});
    ASSERT_EQ(curve.size(), heels.size());
    for (const auto& p : curve) {
      ASSERT_TRUE(p.converged);
      const double expected = std::sin(p.heel) * (GM + 0.5 * BM * std::pow(std::tan(p.heel), 2));
      EXPECT_NEAR(p.gz, expected, 1e-9) << "heel " << p.heel;
      EXPECT_NEAR(p.kn, p.gz + KG * std::sin(p.heel), 1e-12);
      EXPECT_NEAR(p.trim, 0.0, 1e-12);
    }
  }
}

TEST(GzCurve, SlackTankInABoxFollowsTheWallSidedFreeSurfaceShift) {
  // A box barge with one slack box tank, both wall-sided over the heels tested. The water's
  // centroid moves in the tank's axes like a box's centre of buoyancy: by −b² tan φ/(12 d)
  // across and b² tan² φ/(24 d) up (d the water depth, b the tank breadth), so in E its y
  // changes by Δy = −(b² tan φ/(12 d)) cos φ − (b² tan² φ/(24 d)) sin φ, and
  // GZ = GZ_solid + (m_w/M) Δy with GZ_solid the wall-sided formula for the total KG with the
  // water frozen at its upright centroid. Exact geometry: 1e-9.
  const double T = 4.0, l = 40.0, b = 10.0, d = 2.0, rho = 1025.0;
  const fh::TankSet tanks({fh::box_tank("C", 30, 70, -5, 5, 0.5, 4.5, 1.0, rho)});
  const double m_w = rho * l * b * d, M = rho * kL * kB * T, m = M - m_w, KG_s = 6.0;
  fh::BallastLoad ballast{&tanks, Eigen::VectorXd::Constant(1, l * b * d)};
  const double KG = (m * KG_s + m_w * (0.5 + d / 2)) / M;
  const double BM = kB * kB / (12 * T), GM = T / 2 + BM - KG;
  std::vector<double> heels;
  for (double deg = 0; deg <= 20.0; deg += 4.0) heels.push_back(radians_from_degrees(deg));
  const auto curve =
      fh::gz_curve(box_sections(), {m, {kL / 2, 0, KG_s}}, heels, true, {}, ballast);
  for (const auto& p : curve) {
    ASSERT_TRUE(p.converged);
    const double t = std::tan(p.heel);
    const double solid = std::sin(p.heel) * (GM + 0.5 * BM * t * t);
    const double shift = -(b * b * t / (12 * d)) * std::cos(p.heel) -
                         (b * b * t * t / (24 * d)) * std::sin(p.heel);
    EXPECT_NEAR(p.gz, solid + m_w / M * shift, 1e-9) << "heel " << p.heel;
  }
  // Upright: GM = GM_solid − ρ_t i_t/(ρ∇) with i_t = l b³/12.
  const auto eq = fh::solve_equilibrium(box_sections(), {m, {kL / 2, 0, KG_s}}, {}, ballast);
  ASSERT_EQ(eq.status, fh::EquilibriumStatus::kConverged);
  EXPECT_NEAR(eq.gm_t_solid, GM, 1e-9);
  EXPECT_NEAR(eq.free_surface.transverse, (l * b * b * b / 12) / (kL * kB * T), 1e-12);
  EXPECT_NEAR(eq.gm_t, GM - (l * b * b * b / 12) / (kL * kB * T), 1e-9);
  EXPECT_NEAR(eq.total.mass, M, 1e-6);
  EXPECT_NEAR(eq.total.cog.z(), KG, 1e-9);
}

TEST(Equilibrium, TankVolumeAboveCapacityIsAnInputError) {
  const fh::TankSet tanks({fh::box_tank("P3", 30, 70, -5, 5, 0.5, 4.5, 1.0)});
  fh::BallastLoad ballast{&tanks, Eigen::VectorXd::Constant(1, 5000.0)};
  EXPECT_THROW(fh::solve_equilibrium(box_sections(), {1e6, {50, 0, 5}}, {}, ballast),
               floatdock::InputError);
  fh::BallastLoad wrong_size{&tanks, Eigen::VectorXd::Zero(2)};
  EXPECT_THROW(fh::solve_equilibrium(box_sections(), {1e6, {50, 0, 5}}, {}, wrong_size),
               floatdock::InputError);
}

TEST(Equilibrium, BalanceJacobianMatchesFiniteDifferences) {
  // The analytic Jacobian of the balance (hull waterplane terms, the load moving with the body,
  // and the re-levelled water of a slack and a full tank) against central differences of the
  // exact residual, at poses with heel and trim, on the U-section across its deck step.
  // h = 1e-6 (m, rad): truncation ~ h² |r'''| ≪ 1e-6 of the largest entry.
  const auto sections = fg::build_hull_sections(fg::u_dock_hull(150, 40, 4.5, 4, 16), {75.0});
  const fh::TankSet tanks({fh::box_tank("C", 30, 70, -5, 5, 0.5, 4.5, 0.97),
                           fh::box_tank("W", 0, 37.5, 16, 20, 4.5, 10.5, 0.95)});
  Eigen::VectorXd volumes(2);
  volumes << 0.4 * tanks[0].capacity(), tanks[1].capacity();
  const fh::BallastLoad ballast{&tanks, volumes};
  const fh::MassProperties load{2.0e7, {76.0, 0.4, 7.0}};
  for (const auto& [z0, heel, trim] :
       {std::tuple{-3.0, 0.03, 0.004}, std::tuple{-4.6, -0.05, 0.01}, std::tuple{-8.0, 0.1, -0.02}}) {
    const fh::FloatingPose pose{z0, heel, trim};
    const auto base = fh::equilibrium_balance(sections, load, pose, {}, ballast);
    const double h = 1e-6;
    const double scale = base.jacobian.cwiseAbs().maxCoeff();
    for (int j = 0; j < 3; ++j) {
      fh::FloatingPose plus = pose, minus = pose;
      double* p_plus = j == 0 ? &plus.z_origin : j == 1 ? &plus.heel : &plus.trim;
      double* p_minus = j == 0 ? &minus.z_origin : j == 1 ? &minus.heel : &minus.trim;
      *p_plus += h;
      *p_minus -= h;
      const Eigen::Vector3d fd =
          (fh::equilibrium_balance(sections, load, plus, {}, ballast).r -
           fh::equilibrium_balance(sections, load, minus, {}, ballast).r) /
          (2 * h);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(base.jacobian(i, j), fd(i), 1e-6 * scale)
            << "z0 " << z0 << " row " << i << " col " << j;
      }
    }
  }
}
