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

namespace {

// ν_P = H ν_O with P = (L/2, 0, T); a matrix about P moved to the origin: Hᵀ X_P H.
Matrix6d about_origin(const BoxDimensions& box, double draft, const Matrix6d& at_p) {
  Matrix6d h = Matrix6d::Identity();
  h.topRightCorner<3, 3>() = -skew(Eigen::Vector3d(0.5 * box.length, 0.0, draft));
  Matrix6d at_origin = h.transpose() * at_p * h;
  // Remove rounding asymmetry so the table's symmetry check sees an exactly symmetric matrix.
  return 0.5 * (at_origin + at_origin.transpose()).eval();
}

Matrix6d added_mass_about_p(const BoxDimensions& box, double draft, double rho);

}  // namespace

Matrix6d box_added_mass_estimate(const BoxDimensions& box, double draft, double rho) {
  return about_origin(box, draft, added_mass_about_p(box, draft, rho));
}

namespace {

Matrix6d added_mass_about_p(const BoxDimensions& box, double draft, double rho) {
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

  return at_p;
}

// Froude–Krylov heave force and roll moment (about the waterline centre) per unit length and
// unit wave amplitude of a rectangle B × T in deep-water beam waves of wavenumber k.
double heave_exciting_force(double k, double breadth, double draft, double rho, double g) {
  const double u = 0.5 * k * breadth;
  const double sinc = u < 1e-8 ? 1.0 : std::sin(u) / u;
  return rho * g * breadth * std::exp(-k * draft) * std::abs(sinc);
}

double roll_exciting_moment(double k, double breadth, double draft, double rho, double g) {
  const double u = 0.5 * k * breadth;
  if (k * breadth < 1e-6) {
    return rho * g * k *
           std::abs(breadth * breadth * breadth / 12.0 - 0.5 * breadth * draft * draft);
  }
  const double e = std::exp(-k * draft);
  // e^{−kT}(1 + kT) − 1 without cancellation: expm1(−kT)(1 + kT) + kT.
  const double sides = std::expm1(-k * draft) * (1.0 + k * draft) + k * draft;
  const double bottom = e * (std::sin(u) - u * std::cos(u));
  return 2.0 * rho * g * std::abs(bottom + std::sin(u) * sides) / (k * k);
}

}  // namespace

Eigen::Vector3d box_natural_frequencies(const BoxDimensions& box, double draft, double rho,
                                        double g) {
  require_positive("g (m/s²)", g);
  const Matrix6d a = added_mass_about_p(box, draft, rho);
  const double length = box.length, breadth = box.breadth;
  const double volume = length * breadth * draft;
  const double mass = rho * volume;
  const double kb = 0.5 * draft;
  const double c33 = rho * g * length * breadth;
  const double c44 = rho * g * volume * (kb + breadth * breadth / (12.0 * draft) - draft);
  const double c55 = rho * g * volume * (kb + length * length / (12.0 * draft) - draft);
  const double m44 = mass * std::pow(0.35 * breadth, 2);
  const double m55 = mass * std::pow(0.25 * length, 2);
  auto omega = [](double c, double m) { return c > 0.0 ? std::sqrt(c / m) : 0.0; };
  return {omega(c33, mass + a(2, 2)), omega(c44, m44 + a(3, 3)), omega(c55, m55 + a(4, 4))};
}

Matrix6d box_radiation_damping_estimate(const BoxDimensions& box, double draft, double rho,
                                        double g, const Eigen::Vector3d& omegas) {
  require_positive("length (m)", box.length);
  require_positive("breadth (m)", box.breadth);
  require_positive("draft (m)", draft);
  require_positive("rho (kg/m³)", rho);
  require_positive("g (m/s²)", g);
  for (int i = 0; i < 3; ++i) {
    require_finite("omegas[" + std::to_string(i) + "] (rad/s)", omegas[i]);
    if (omegas[i] < 0.0) {
      throw InputError("omegas[" + std::to_string(i) + "]: " + format_number(omegas[i]) +
                       " rad/s; expected a frequency >= 0");
    }
  }
  // 2-D Haskind relation, deep water: b = ω |X|² / (ρ g²) per unit length.
  auto heave = [&](double omega) {
    const double x = heave_exciting_force(omega * omega / g, box.breadth, draft, rho, g);
    return omega * x * x / (rho * g * g);
  };
  const double omega_roll = omegas[1];
  const double x4 = roll_exciting_moment(omega_roll * omega_roll / g, box.breadth, draft, rho, g);
  const double length = box.length;
  Matrix6d at_p = Matrix6d::Zero();
  at_p(2, 2) = heave(omegas[0]) * length;
  at_p(3, 3) = omega_roll * x4 * x4 / (rho * g * g) * length;
  at_p(4, 4) = heave(omegas[2]) * length * length * length / 12.0;
  return about_origin(box, draft, at_p);
}

HydrodynamicTable box_hydrodynamic_table(const BoxDimensions& box,
                                         const std::vector<double>& drafts, double rho,
                                         double g) {
  std::vector<Matrix6d> added_mass;
  std::vector<Matrix6d> damping;
  added_mass.reserve(drafts.size());
  damping.reserve(drafts.size());
  for (double draft : drafts) {
    added_mass.push_back(box_added_mass_estimate(box, draft, rho));
    damping.push_back(box_radiation_damping_estimate(
        box, draft, rho, g, box_natural_frequencies(box, draft, rho, g)));
  }
  return HydrodynamicTable(drafts, std::move(added_mass), std::move(damping),
                           "box estimate (added mass: DNV-RP-C205 Table A-1; damping: 2-D "
                           "Haskind/Froude-Krylov; strip theory, at the natural frequencies)");
}

}  // namespace floatdock::hydrodynamics
