// The elastic catenary (floatdock/mooring/catenary.hpp): geometry in cancellation-free forms,
// closed forms for the degenerate profiles, safeguarded 2×2 Newton for the rest.
#include "floatdock/mooring/catenary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "floatdock/core/errors.hpp"

namespace floatdock::mooring {
namespace {

// asinh(u)/u, accurate at u → 0 (Taylor series to u⁶; the next term is below 1e-19 there).
double asinhc(double u) {
  if (std::abs(u) < 1e-3) {
    const double u2 = u * u;
    return 1.0 + u2 * (-1.0 / 6.0 + u2 * (3.0 / 40.0 - u2 * (5.0 / 112.0)));
  }
  return std::asinh(u) / u;
}

// asinhc(a) − 1/√(1+a²) without cancellation at small a: a²/3 − 3a⁴/10 + 15a⁶/56 + O(a⁸).
double asinhc_minus_inverse_root(double a, double root) {
  if (std::abs(a) < 1e-3) {
    const double a2 = a * a;
    return a2 * (1.0 / 3.0 + a2 * (-3.0 / 10.0 + a2 * (15.0 / 56.0)));
  }
  return asinhc(a) - 1.0 / root;
}

double inverse_ea(const CatenaryLine& line) {
  return std::isinf(line.ea) ? 0.0 : 1.0 / line.ea;
}

// Straight elastic line of tension T ≥ 0 along the chord (x, z): H, V and ∂(H,V)/∂(x,z).
void straight_line(double x, double z, double tension, double dtension_dchord,
                   CatenarySolution& s) {
  const double d = std::hypot(x, z);
  const double ex = d > 0.0 ? x / d : 0.0, ez = d > 0.0 ? z / d : 1.0;
  s.fairlead_h = tension * ex;
  s.fairlead_v = tension * ez;
  const double transverse = d > 0.0 ? tension / d : 0.0;
  s.stiffness << dtension_dchord * ex * ex + transverse * (1.0 - ex * ex),
      (dtension_dchord - transverse) * ex * ez, (dtension_dchord - transverse) * ex * ez,
      dtension_dchord * ez * ez + transverse * (1.0 - ez * ez);
}

// Stretched-hanging length of a line of weight w > 0 hanging from height z (the root of
// (w/2EA) L² + L − z = 0, in the form without cancellation).
double hanging_length(double z, double w, double inv_ea) {
  return 2.0 * z / (1.0 + std::sqrt(1.0 + 2.0 * z * w * inv_ea));
}

struct VerticalLine {
  bool taut = false;
  double anchor_v = 0.0, fairlead_v = 0.0, lateral_stiffness = 0.0;
};

// The line straight up from the anchor (x = 0): tension V_A + w s, s from the anchor, and
// z = L + (V_A L + wL²/2)/EA. Taut when the smallest tension is ≥ 0 (and EA finite).
VerticalLine vertical_line(const CatenaryLine& line, double z) {
  VerticalLine v;
  const double L = line.length, w = line.weight, ie = inverse_ea(line);
  if (ie == 0.0) return v;
  v.anchor_v = (z - L - 0.5 * w * L * L * ie) / (L * ie);
  v.fairlead_v = v.anchor_v + w * L;
  v.taut = std::min(v.anchor_v, v.fairlead_v) >= 0.0;
  if (!v.taut) return v;
  // ∂x/∂H at H → 0: ∫ ds/T(s) + L/EA = (L/V_A) log1p(u)/u + L/EA, u = wL/V_A.
  double compliance = L * ie;
  if (v.anchor_v > 0.0) {
    const double u = w * L / v.anchor_v;
    const double log_ratio = std::abs(u) < 1e-8 ? 1.0 - 0.5 * u : std::log1p(u) / u;
    compliance += L / v.anchor_v * log_ratio;
  } else {
    compliance = std::numeric_limits<double>::infinity();
  }
  v.lateral_stiffness = 1.0 / compliance;
  return v;
}

void finish_from_tensions(const CatenaryLine& line, const CatenaryGeometry& g, double H,
                          double V, CatenarySolution& s) {
  const double w = line.weight, L = line.length;
  s.fairlead_h = H;
  s.fairlead_v = V;
  s.profile = g.profile;
  if (g.profile == CatenaryProfile::kSuspended) {
    s.anchor_h = H;
    s.anchor_v = V - w * L;
    s.seabed_length = 0.0;
  } else {
    const double grounded = L - V / w;
    s.seabed_length = grounded;
    s.anchor_h = std::max(H - line.seabed_friction * w * grounded, 0.0);
    s.anchor_v = 0.0;
  }
  const Eigen::Matrix2d& J = g.jacobian;
  const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
  s.stiffness << J(1, 1) / det, -J(0, 1) / det, -J(1, 0) / det, J(0, 0) / det;
}

}  // namespace

void check_catenary_line(const CatenaryLine& line, const char* what) {
  const std::string name(what);
  require_positive(name + ": length (m)", line.length);
  if (!(line.ea > 0.0)) {
    throw InputError(name + ": ea (N): " + format_number(line.ea) +
                     " must be > 0 (axial stiffness EA; +inf for an inextensible line)");
  }
  require_finite(name + ": weight (N/m)", line.weight);
  require_finite(name + ": seabed_friction", line.seabed_friction);
  if (line.seabed_friction < 0.0) {
    throw InputError(name + ": seabed_friction: " + format_number(line.seabed_friction) +
                     " must be >= 0");
  }
}

const char* to_string(CatenaryStatus status) {
  switch (status) {
    case CatenaryStatus::kConverged: return "converged";
    case CatenaryStatus::kTooShort: return "too_short";
    case CatenaryStatus::kMaxIterations: return "max_iterations";
    case CatenaryStatus::kNoSolution: return "no_solution";
  }
  return "unknown";
}

const char* to_string(CatenaryProfile profile) {
  switch (profile) {
    case CatenaryProfile::kSuspended: return "suspended";
    case CatenaryProfile::kTouchdown: return "touchdown";
    case CatenaryProfile::kTouchdownAnchorSlack: return "touchdown_anchor_slack";
    case CatenaryProfile::kHangingSlack: return "hanging_slack";
    case CatenaryProfile::kVertical: return "vertical";
    case CatenaryProfile::kOnSeabed: return "on_seabed";
    case CatenaryProfile::kStraight: return "straight";
    case CatenaryProfile::kNone: return "none";
  }
  return "unknown";
}

const char* describe(CatenaryStatus status) {
  switch (status) {
    case CatenaryStatus::kConverged: return "converged";
    case CatenaryStatus::kTooShort:
      return "line too short to reach: the chord exceeds the length times (1 + max_strain) "
             "(any chord >= the length for an inextensible line); tensions are those of a "
             "straight elastic line, for continuity only";
    case CatenaryStatus::kMaxIterations:
      return "Newton did not converge from the warm start nor from any cold-start guess";
    case CatenaryStatus::kNoSolution:
      return "no solution: spans not finite, fairlead below the seabed (span_z < 0) or "
             "span_x < 0, or a buoyant line longer than its vertical span above the anchor";
  }
  return "unknown";
}

double CatenarySolution::fairlead_tension() const { return std::hypot(fairlead_h, fairlead_v); }
double CatenarySolution::anchor_tension() const { return std::hypot(anchor_h, anchor_v); }
double CatenarySolution::anchor_uplift_angle() const {
  return (anchor_h == 0.0 && anchor_v == 0.0) ? 0.0 : std::atan2(anchor_v, anchor_h);
}

CatenaryGeometry catenary_geometry(const CatenaryLine& line, double H, double V) {
  CatenaryGeometry g;
  const double w = line.weight, L = line.length, ie = inverse_ea(line);
  const double a = V / H, sa = std::sqrt(1.0 + a * a);
  if (w > 0.0 && V < w * L) {
    // Partly on the seabed (Jonkman 2007 eqs. 2-36, 2-37), suspended length Ls = V/w.
    const double Ls = V / w, grounded = L - Ls;
    g.span_x = grounded + Ls * asinhc(a) + H * L * ie;
    g.span_z = Ls * a / (sa + 1.0) + 0.5 * V * Ls * ie;
    const double cross = -(Ls / H) * a / ((sa + 1.0) * sa);
    double jxh = (Ls / H) * asinhc_minus_inverse_root(a, sa) + L * ie;
    double jxv = cross;
    g.profile = CatenaryProfile::kTouchdown;
    const double cb = line.seabed_friction;
    if (cb > 0.0) {
      const double x0 = grounded - H / (cb * w);
      g.span_x += 0.5 * cb * w * ie * (-grounded * grounded + x0 * std::max(x0, 0.0));
      if (x0 > 0.0) {
        jxh -= x0 * ie;
        jxv += H / w * ie;
        g.profile = CatenaryProfile::kTouchdownAnchorSlack;
      } else {
        jxv += cb * grounded * ie;
      }
    }
    g.jacobian << jxh, jxv, cross, Ls / (H * sa) + Ls * ie;
    return g;
  }
  // Fully suspended (Jonkman 2007 eqs. 2-22, 2-23); a − b = wL/H exactly.
  const double b = (V - w * L) / H, sb = std::sqrt(1.0 + b * b);
  const double a_minus_b = w * L / H;
  // r = (a√(1+b²) − b√(1+a²))/(a − b): a ratio without cancellation in either sign case.
  const double r = (a * b > 0.0) ? (a + b) / (a * sb + b * sa) : (a * sb - b * sa) / a_minus_b;
  const double delta = r * a_minus_b;  // asinh a − asinh b = asinh(delta)
  const double roots = sa * sb;
  g.span_x = L * r * asinhc(delta) + H * L * ie;
  g.span_z = L * (a + b) / (sa + sb) + (V * L - 0.5 * w * L * L) * ie;
  const double cross = -(L / H) * (a + b) / ((sa + sb) * roots);
  g.jacobian << (L * r / H) * (asinhc(delta) - 1.0 / roots) + L * ie, cross, cross,
      (L / H) * r / roots + L * ie;
  g.profile = CatenaryProfile::kSuspended;
  return g;
}

CatenarySolution solve_catenary(const CatenaryLine& line, double x, double z,
                                const CatenaryOptions& options,
                                const CatenarySolution* previous) {
  CatenarySolution s;
  const double L = line.length, w = line.weight, ie = inverse_ea(line);
  const double cb = line.seabed_friction;
  if (!std::isfinite(x) || !std::isfinite(z) || x < 0.0 || z < -1e-12 * L) {
    s.status = CatenaryStatus::kNoSolution;
    return s;
  }
  z = std::max(z, 0.0);
  const double d = std::hypot(x, z);

  // Too short to reach: report a straight elastic line for continuity.
  if (d > L * (1.0 + options.max_strain) || (ie == 0.0 && d >= L && !(w == 0.0 && d == L))) {
    s.status = CatenaryStatus::kTooShort;
    if (ie > 0.0) straight_line(x, z, (d / L - 1.0) / ie, 1.0 / (L * ie), s);
    s.anchor_h = s.fairlead_h;
    s.anchor_v = s.fairlead_v;
    return s;
  }
  s.status = CatenaryStatus::kConverged;

  // Weightless: a straight elastic spring, slack below the length.
  if (w == 0.0) {
    s.profile = CatenaryProfile::kStraight;
    if (d > L) straight_line(x, z, (d / L - 1.0) / ie, 1.0 / (L * ie), s);
    s.anchor_h = s.fairlead_h;
    s.anchor_v = s.fairlead_v;
    return s;
  }

  if (w > 0.0 && z == 0.0) {
    // The whole line on the seabed (MoorPy ProfileType 0).
    s.profile = CatenaryProfile::kOnSeabed;
    s.seabed_length = L;
    double H = 0.0, HA = 0.0, kxx = 0.0;
    if (x > L) {
      const double ea = 1.0 / ie;
      if (cb == 0.0) {
        H = (x / L - 1.0) * ea;
        HA = H;
        kxx = ea / L;
      } else if (0.5 * L + ea / (cb * w) * (1.0 - x / L) <= 0.0) {
        H = (x / L - 1.0) * ea + 0.5 * cb * w * L;  // friction all along, anchor loaded
        HA = std::max(0.0, H - cb * w * L);
        kxx = ea / L;
      } else {
        H = std::sqrt(2.0 * ea * cb * w * (x - L));  // friction takes all before the anchor
        kxx = ea * cb * w / H;
      }
    }
    s.fairlead_h = H;
    s.anchor_h = HA;
    s.stiffness << kxx, 0.0, 0.0, w;
    return s;
  }

  if (w > 0.0) {
    // Slack: hangs vertically from the fairlead, the rest lies on the seabed.
    const double hanging = hanging_length(z, w, ie);
    if (L - hanging >= x) {
      s.profile = CatenaryProfile::kHangingSlack;
      s.fairlead_v = w * hanging;
      s.seabed_length = L - hanging;
      s.stiffness << 0.0, 0.0, 0.0, w / std::sqrt(1.0 + 2.0 * z * w * ie);
      return s;
    }
  }

  const VerticalLine vertical = vertical_line(line, z);
  if (x == 0.0) {
    if (!vertical.taut) {  // a buoyant line longer than the span (w > 0 was slack above)
      s.status = CatenaryStatus::kNoSolution;
      return s;
    }
    s.profile = CatenaryProfile::kVertical;
    s.fairlead_v = vertical.fairlead_v;
    s.anchor_v = vertical.anchor_v;
    s.stiffness << vertical.lateral_stiffness, 0.0, 0.0, 1.0 / (L * ie);
    return s;
  }

  // Newton from (H, V); true when converged (s filled).
  const double tolerance = options.tolerance * L;
  auto newton = [&](double H, double V) {
    CatenaryGeometry g = catenary_geometry(line, H, V);
    double rx = x - g.span_x, rz = z - g.span_z;
    double norm = std::hypot(rx, rz);
    for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
      if (!std::isfinite(norm)) return false;
      if (std::max(std::abs(rx), std::abs(rz)) <= tolerance) {
        finish_from_tensions(line, g, H, V, s);
        s.residual = std::max(std::abs(rx), std::abs(rz));
        return s.stiffness.allFinite();
      }
      if (iteration == options.max_iterations) return false;
      ++s.iterations;
      const Eigen::Matrix2d& J = g.jacobian;
      const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
      if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return false;
      const double dH = (J(1, 1) * rx - J(0, 1) * rz) / det;
      const double dV = (-J(1, 0) * rx + J(0, 0) * rz) / det;
      // Backtracking on |residual|; H (and V for w > 0) stay above 1/10 of their value.
      double step = 1.0;
      bool accepted = false;
      for (int k = 0; k < 12; ++k, step *= 0.5) {
        const double H_trial = std::max(H + step * dH, 0.1 * H);
        double V_trial = V + step * dV;
        if (w > 0.0) V_trial = std::max(V_trial, 0.1 * V);
        const CatenaryGeometry trial = catenary_geometry(line, H_trial, V_trial);
        const double rx_t = x - trial.span_x, rz_t = z - trial.span_z;
        const double norm_t = std::hypot(rx_t, rz_t);
        if (norm_t < norm * (1.0 - 1e-4 * step)) {
          accepted = true;
          H = H_trial;
          V = V_trial;
          g = trial;
          rx = rx_t;
          rz = rz_t;
          norm = norm_t;
          break;
        }
      }
      if (!accepted) return false;
    }
    return false;
  };

  if (previous != nullptr && previous->converged() && previous->fairlead_h > 0.0 &&
      std::isfinite(previous->fairlead_h) && std::isfinite(previous->fairlead_v) &&
      (w < 0.0 || previous->fairlead_v > 0.0)) {
    if (newton(previous->fairlead_h, previous->fairlead_v)) return s;
  }

  // Cold-start guesses, best first.
  double guesses[3][2];
  int count = 0;
  const double tiny_h = 1e-9 * std::abs(w) * L;
  if (vertical.taut && x < 1e-3 * z) {
    guesses[count][0] = std::max(vertical.lateral_stiffness * x, tiny_h);
    guesses[count++][1] = vertical.fairlead_v;
  }
  // Peyrot & Goulois 1979.
  const double lambda =
      d >= L ? 0.2 : std::max(std::sqrt(3.0 * ((L * L - z * z) / (x * x) - 1.0)), 1e-6);
  const double h_peyrot = std::max(std::abs(w) * x / (2.0 * lambda), tiny_h);
  const double v_peyrot = h_peyrot * (z / x) * (lambda / std::tanh(lambda)) + 0.5 * w * L;
  // Straight elastic line plus half the weight.
  const double t_straight = ie > 0.0 ? std::max(d / L - 1.0, 0.0) / ie : 0.0;
  const double h_straight = std::max(t_straight * x / d, std::abs(w) * x / 0.4);
  const double v_straight = h_straight * z / x + 0.5 * w * L;
  if (d > L) {
    guesses[count][0] = h_straight;
    guesses[count++][1] = v_straight;
  }
  guesses[count][0] = h_peyrot;
  guesses[count++][1] = v_peyrot;
  if (d <= L && count < 3) {
    guesses[count][0] = h_straight;
    guesses[count++][1] = v_straight;
  }
  for (int i = 0; i < count; ++i) {
    double V0 = guesses[i][1];
    if (w > 0.0 && !(V0 > 0.0)) V0 = 0.5 * w * std::min(L, z + x);
    if (newton(guesses[i][0], V0)) return s;
  }
  const int iterations = s.iterations;
  s = CatenarySolution();
  s.status = CatenaryStatus::kMaxIterations;
  s.iterations = iterations;
  return s;
}

}  // namespace floatdock::mooring
