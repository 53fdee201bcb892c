#include "floatdock/hydraulics/friction.hpp"

#include <cmath>

namespace floatdock::hydraulics {
namespace {

constexpr double kLn10 = 2.302585092994046;

FrictionFactor swamee_jain(double re, double a) {
  const double c = 5.74 * std::pow(re, -0.9);
  const double arg = a + c;
  const double l = std::log10(arg);
  const double dl_dre = (-0.9 * c / re) / (arg * kLn10);
  return {0.25 / (l * l), -0.5 / (l * l * l) * dl_dre};
}

FrictionFactor colebrook_white(double re, double a) {
  // x = 1/sqrt(f): F(x) = x + 2 log10(a + b x) = 0, b = 2.51/Re; Newton from Swamee–Jain.
  const double b = 2.51 / re;
  double x = 1.0 / std::sqrt(swamee_jain(re, a).f);
  for (int iteration = 0; iteration < 30; ++iteration) {
    const double arg = a + b * x;
    const double value = x + 2.0 * std::log10(arg);
    const double slope = 1.0 + 2.0 * b / (arg * kLn10);
    const double step = value / slope;
    x -= step;
    if (std::abs(step) <= 1e-15 * std::abs(x)) break;
  }
  const double arg = a + b * x;
  const double f_x = 1.0 + 2.0 * b / (arg * kLn10);
  const double f_re = 2.0 * x * (-b / re) / (arg * kLn10);
  const double dx_dre = -f_re / f_x;
  return {1.0 / (x * x), -2.0 / (x * x * x) * dx_dre};
}

}  // namespace

FrictionFactor turbulent_friction_factor(double re, double relative_roughness, FrictionLaw law) {
  const double a = relative_roughness / 3.7;
  return law == FrictionLaw::kSwameeJain ? swamee_jain(re, a) : colebrook_white(re, a);
}

FrictionPsi friction_psi(double re, double relative_roughness, FrictionLaw law) {
  if (re <= kLaminarReynolds) return {64.0 * re, 64.0};
  if (re >= kTurbulentReynolds) {
    const FrictionFactor t = turbulent_friction_factor(re, relative_roughness, law);
    return {t.f * re * re, t.df_dre * re * re + 2.0 * t.f * re};
  }
  // Cubic Hermite between the laminar end (2000) and the turbulent end (4000).
  const FrictionFactor t = turbulent_friction_factor(kTurbulentReynolds, relative_roughness, law);
  const double h = kTurbulentReynolds - kLaminarReynolds;
  const double p0 = 64.0 * kLaminarReynolds, m0 = 64.0;
  const double p1 = t.f * kTurbulentReynolds * kTurbulentReynolds;
  const double m1 = t.df_dre * kTurbulentReynolds * kTurbulentReynolds +
                    2.0 * t.f * kTurbulentReynolds;
  const double s = (re - kLaminarReynolds) / h;
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s,
               d11 = 3 * s2 - 2 * s;
  return {h00 * p0 + h10 * h * m0 + h01 * p1 + h11 * h * m1,
          (d00 * p0 + d01 * p1) / h + d10 * m0 + d11 * m1};
}

double darcy_friction_factor(double re, double relative_roughness, FrictionLaw law) {
  return friction_psi(re, relative_roughness, law).psi / (re * re);
}

}  // namespace floatdock::hydraulics
