// Tests of the built-in box added-mass estimate (floatdock::hydrodynamics, box_estimate.hpp).
//
// References:
// * DNV-RP-C205 (2010) Table A-1, rectangle: translation C_A(a/b) = 1.00 (∞), 1.14 (10),
//   1.21 (5), 1.36 (2), 1.51 (1), 1.70 (0.5), 1.98 (0.2), 2.23 (0.1); rotation β(a/b) =
//   0.125 (∞), 0.15 (5), 0.15 (2), 0.234 (1). Typed here again from the handbook; the
//   coefficient functions must return them exactly at the tabulated ratios (1e-15).
// * Flat-plate limit: a floating plate of beam B has the high-frequency heave added mass
//   ½ ρ π (B/2)² per length (half the infinite-fluid plate ρ π a², DNV Table A-1 "plate").
// * Strip integration about the body origin: A33 = ∫₀ᴸ a33 dx = a33 L, A35 = −∫₀ᴸ a33 x dx =
//   −a33 L²/2, A55 = ∫₀ᴸ a33 x² dx + A11 T² = a33 L³/3 + A11 T² (heave strips at x, the surge
//   added mass acting at the waterline height T). Closed-form integrals, so rounding only
//   (1e-12 relative).
// * Physical consistency: the estimate is symmetric positive definite (an added-mass matrix
//   is the Hessian of the fluid kinetic energy).
#include "floatdock/hydrodynamics/box_estimate.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>
#include <vector>

#include "floatdock/core/errors.hpp"

namespace floatdock::hydrodynamics {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1025.0;

TEST(RectangleCoefficients, EqualHandbookValuesAtTabulatedRatios) {
  const double a_over_b[] = {10.0, 5.0, 2.0, 1.0, 0.5, 0.2, 0.1};
  const double c_a[] = {1.14, 1.21, 1.36, 1.51, 1.70, 1.98, 2.23};
  for (int k = 0; k < 7; ++k) {
    EXPECT_NEAR(rectangle_translation_coefficient(1.0 / a_over_b[k]), c_a[k], 1e-15);
  }
  EXPECT_EQ(rectangle_translation_coefficient(0.0), 1.0);
  EXPECT_NEAR(rectangle_translation_coefficient(0.75), 0.5 * (1.36 + 1.51), 1e-15);
  EXPECT_EQ(rectangle_translation_coefficient(40.0), 2.23);  // clamped beyond the table
  EXPECT_EQ(rectangle_rotation_coefficient(0.0), 0.125);
  EXPECT_NEAR(rectangle_rotation_coefficient(0.2), 0.15, 1e-15);
  EXPECT_NEAR(rectangle_rotation_coefficient(0.5), 0.15, 1e-15);
  EXPECT_NEAR(rectangle_rotation_coefficient(1.0), 0.234, 1e-15);
  EXPECT_THROW(rectangle_translation_coefficient(-1.0), InputError);
  EXPECT_THROW(rectangle_rotation_coefficient(1.5), InputError);
}

TEST(BoxEstimate, HeaveMatchesHandbookAndStripIntegrals) {
  const BoxDimensions box{150.0, 40.0};
  const double t = 2.7;
  const Matrix6d a = box_added_mass_estimate(box, t, kRho);
  // b/a = 2T/B = 0.135 between the handbook points 0.1 (1.14) and 0.2 (1.21).
  const double c_a = 1.14 + (0.135 - 0.1) / 0.1 * (1.21 - 1.14);
  const double a33 = 0.5 * c_a * kRho * kPi * 20.0 * 20.0;    // per metre
  const double a11 = 0.5 * 2.23 * kRho * kPi * t * t * 40.0;  // L/2T = 27.8: clamped C_A
  EXPECT_NEAR(a(2, 2), a33 * 150.0, 1e-12 * a(2, 2));
  EXPECT_NEAR(a(0, 0), a11, 1e-12 * a(0, 0));
  EXPECT_NEAR(a(2, 4), -a33 * 150.0 * 150.0 / 2.0, 1e-12 * std::abs(a(2, 4)));
  EXPECT_NEAR(a(4, 4), a33 * std::pow(150.0, 3) / 3.0 + a11 * t * t, 1e-12 * a(4, 4));
  // Sway: a = T, b = B/2, b/a = 7.41 between 5 (1.98) and 10 (2.23).
  const double c_a_sway = 1.98 + (20.0 / t - 5.0) / 5.0 * (2.23 - 1.98);
  EXPECT_NEAR(a(1, 1), 0.5 * c_a_sway * kRho * kPi * t * t * 150.0, 1e-12 * a(1, 1));
  // Roll about the waterline centre: b/a = T/(B/2) = 0.135; β between 0.125 and 0.15.
  const double beta = 0.125 + 0.135 / 0.2 * (0.15 - 0.125);
  const double a44_waterline = 0.5 * beta * kRho * kPi * std::pow(20.0, 4) * 150.0;
  // About the keel origin: + A22 T² (sway added mass at the waterline height).
  EXPECT_NEAR(a(3, 3), a44_waterline + a(1, 1) * t * t, 1e-12 * a(3, 3));

  EXPECT_EQ((a - a.transpose()).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(a);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  std::cout << "[ figure ] FD150 box estimate at T = 2.7 m: A33 = " << a(2, 2) / 1e3
            << " t (displacement " << kRho * 150 * 40 * t / 1e3 << " t)\n";
}

TEST(BoxEstimate, FlatPlateLimit) {
  const BoxDimensions box{100.0, 30.0};
  const double t = 1e-4;
  const Matrix6d a = box_added_mass_estimate(box, t, kRho);
  const double plate = 0.5 * kRho * kPi * 15.0 * 15.0 * 100.0;
  // C_A(2T/B = 6.7e-6) = 1 + 1.4 · 6.7e-6 by the linear interpolation: 1e-5 relative.
  EXPECT_NEAR(a(2, 2), plate, 1e-5 * plate);
}

TEST(BoxEstimate, TableAndValidation) {
  const BoxDimensions box{150.0, 40.0};
  const HydrodynamicTable table = box_hydrodynamic_table(box, {1.5, 2.7, 6.0, 13.0}, kRho);
  EXPECT_EQ(table.drafts().size(), 4u);
  const Matrix6d damping = box_radiation_damping_estimate(
      box, 6.0, kRho, 9.80665, box_natural_frequencies(box, 6.0, kRho, 9.80665));
  EXPECT_LT((table.linear_damping(6.0) - damping).cwiseAbs().maxCoeff(),
            1e-12 * damping.maxCoeff());
  EXPECT_GT(damping(2, 2), 0.0);
  const Matrix6d direct = box_added_mass_estimate(box, 6.0, kRho);
  EXPECT_LT((table.added_mass(6.0) - direct).cwiseAbs().maxCoeff(), 1e-12 * direct.maxCoeff());
  EXPECT_THROW(box_added_mass_estimate(box, 0.0, kRho), InputError);
  EXPECT_THROW(box_added_mass_estimate(BoxDimensions{-1.0, 40.0}, 2.0, kRho), InputError);
  EXPECT_THROW(box_added_mass_estimate(box, 2.0, 0.0), InputError);
}

// The radiation-damping estimate in its long-wave limit (k → 0, closed forms of the 2-D
// Haskind relation with the Froude–Krylov force): heave b33 = ω |ρ g B|² / (ρ g²) = ρ ω B² per
// length; roll b44 = ω (ρ g k (B³/12 − B T²/2))² / (ρ g²). At ω = 1e-3 rad/s, kB = 4e-6, so the
// exact expressions differ from the limits by O(kB, kT) ≈ 1e-5 relative.
TEST(BoxEstimate, RadiationDampingLongWaveLimit) {
  const BoxDimensions box{100.0, 30.0};
  const double g = 9.80665, t = 3.0, omega = 1e-3, k = omega * omega / g;
  const Matrix6d b = box_radiation_damping_estimate(box, t, kRho, g, {omega, omega, omega});
  // About P = (L/2, 0, T): heave and roll diagonal; about the origin heave couples with pitch.
  const double b33 = kRho * omega * 30.0 * 30.0 * 100.0;
  EXPECT_NEAR(b(2, 2), b33, 1e-4 * b33);
  EXPECT_NEAR(b(2, 4), -50.0 * b(2, 2), 1e-9 * std::abs(b(2, 4)));
  const double x4 = kRho * g * k * (30.0 * 30.0 * 30.0 / 12.0 - 0.5 * 30.0 * t * t);
  const double b44 = omega * x4 * x4 / (kRho * g * g) * 100.0;
  EXPECT_NEAR(b(3, 3), b44, 1e-4 * b44);
  // Pitch: heave strips at x − L/2: b33 L³/12 about P, + (L/2)² b33 L about the origin.
  EXPECT_NEAR(b(4, 4), b33 * 100.0 * 100.0 / 12.0 + 2500.0 * b33, 1e-4 * b(4, 4));
  EXPECT_EQ(b(0, 0), 0.0);
  EXPECT_EQ(b(1, 1), 0.0);
  EXPECT_THROW(box_radiation_damping_estimate(box, t, kRho, g, {-1.0, 0.0, 0.0}), InputError);
}

// Natural frequencies of the box: heave ω² = ρ g L B / (ρ L B T + A33) with the estimate's A33.
TEST(BoxEstimate, NaturalFrequencies) {
  const BoxDimensions box{150.0, 40.0};
  const double g = 9.80665, t = 2.7;
  const Eigen::Vector3d w = box_natural_frequencies(box, t, kRho, g);
  const double a33 = box_added_mass_estimate(box, t, kRho)(2, 2);
  const double heave = std::sqrt(kRho * g * 6000.0 / (kRho * 6000.0 * t + a33));
  EXPECT_NEAR(w[0], heave, 1e-12 * heave);
  EXPECT_GT(w[1], 0.0);
  EXPECT_GT(w[2], 0.0);
}

}  // namespace
}  // namespace floatdock::hydrodynamics
