// Equilibrium and GZ of a box barge against the wall-sided closed forms (exact for a box while
// the deck edge stays dry and the bilge wet). The closed forms reduce to one scalar equation for
// the angle, solved here by bisection to 1e-15: an independent reference.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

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
