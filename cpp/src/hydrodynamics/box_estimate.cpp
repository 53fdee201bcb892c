#include "floatdock/hydrodynamics/box_estimate.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "floatdock/core/errors.hpp"
#include "floatdock/core/rotation.hpp"

namespace floatdock::hydrodynamics {
namespace {

// DNV-RP-C205 (2010) Table A-1, rectangle, translation: C_A vs a/b, written in b/a.
constexpr std::array<double, 8> kTranslationBOverA = {0.0, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0};
constexpr std::array<double, 8> kTranslationCa = {1.00, 1.14, 1.21, 1.36, 1.51, 1.70, 1.98, 2.23};
// Same table, rotation about the centre: β vs a/b (a ≥ b), in b/a.
constexpr std::array<double, 4> kRotationBOverA = {0.0, 0.2, 0.5, 1.0};
constexpr std::array<double, 4> kRotationBeta = {0.125, 0.15, 0.15, 0.234};

template <std::size_t N>
double interpolate(const std::array<double, N>& x, const std::array<double, N>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto upper = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t k = static_cast<std::size_t>(upper - x.begin()) - 1;
  const double weight = (at - x[k]) / (x[k + 1] - x[k]);
  return (1.0 - weight) * y[k] + weight * y[k + 1];
}

using core::skew;

}  // namespace

double rectangle_translation_coefficient(double b_over_a) {
  require_finite("b_over_a", b_over_a);
  if (b_over_a < 0.0) {
    throw InputError("b_over_a: " + format_number(b_over_a) + "; expected a ratio >= 0");
  }
  return interpolate(kTranslationBOverA, kTranslationCa, b_over_a);
}

double rectangle_rotation_coefficient(double b_over_a) {
  require_finite("b_over_a", b_over_a);
  if (b_over_a < 0.0 || b_over_a > 1.0) {
    throw InputError("b_over_a: " + format_number(b_over_a) +
                     "; expected a ratio in [0, 1] (a the longer half-side)");
  }
  return interpolate(kRotationBOverA, kRotationBeta, b_over_a);
}

Matrix6d box_added_mass_estimate(const BoxDimensions& box, double draft, double rho) {
  require_positive("length (m)", box.length);
  require_positive("breadth (m)", box.breadth);
  require_positive("draft (m)", draft);
  require_positive("rho (kg/m³)", rho);
  const double length = box.length;
  const double half_beam = 0.5 * box.breadth;
  const double t = draft;

  // 2-D coefficients per unit length of the floating section (half the double body).
  const double a33 = 0.5 * rectangle_translation_coefficient(t / half_beam) * rho * core::kPi *
                     half_beam * half_beam;
  const double a22 =
      0.5 * rectangle_translation_coefficient(half_beam / t) * rho * core::kPi * t * t;
  const double a11_per_breadth =
      0.5 * rectangle_translation_coefficient(0.5 * length / t) * rho * core::kPi * t * t;
  const double long_side = std::max(half_beam, t);
  const double short_side = std::min(half_beam, t);
  const double a44 = 0.5 * rectangle_rotation_coefficient(short_side / long_side) * rho *
                     core::kPi * std::pow(long_side, 4);

  // Strip integration along x, about P = (L/2, 0, T), diagonal there.
  Matrix6d at_p = Matrix6d::Zero();
  at_p(0, 0) = a11_per_breadth * box.breadth;
  at_p(1, 1) = a22 * length;
  at_p(2, 2) = a33 * length;
  at_p(3, 3) = a44 * length;
  at_p(4, 4) = a33 * length * length * length / 12.0;
  at_p(5, 5) = a22 * length * length * length / 12.0;

  // Shift to the body origin: ν_P = H ν_O, H = [I, −S(r_OP); 0, I]; A_O = Hᵀ A_P H.
  Matrix6d h = Matrix6d::Identity();
  h.topRightCorner<3, 3>() = -skew(Eigen::Vector3d(0.5 * length, 0.0, t));
  Matrix6d at_origin = h.transpose() * at_p * h;
  // Remove rounding asymmetry so the table's symmetry check sees an exactly symmetric matrix.
  at_origin = 0.5 * (at_origin + at_origin.transpose()).eval();
  return at_origin;
}

HydrodynamicTable box_hydrodynamic_table(const BoxDimensions& box,
                                         const std::vector<double>& drafts, double rho) {
  std::vector<Matrix6d> added_mass;
  added_mass.reserve(drafts.size());
  for (double draft : drafts) added_mass.push_back(box_added_mass_estimate(box, draft, rho));
  std::vector<Matrix6d> damping(drafts.size(), Matrix6d::Zero());
  return HydrodynamicTable(drafts, std::move(added_mass), std::move(damping),
                           "box added-mass estimate (DNV-RP-C205 Table A-1, strip theory)");
}

}  // namespace floatdock::hydrodynamics
