#pragma once
/// @file monotone_root.hpp
/// Root of a monotone increasing scalar function on a bracket: Newton steps where they stay
/// inside the bracket, bisection otherwise (a safeguarded Newton, Press et al. 2007, §9.4
/// "rtsafe"). Used for the draught from a volume and for tank levels from a water volume.

#include <cmath>

namespace floatdock::hydrostatics {

struct MonotoneRootResult {
  double x = 0.0;
  int iterations = 0;
  bool converged = false;
};

/// Solves f(x) = 0 for f increasing on [lo, hi] with f(lo) ≤ 0 ≤ f(hi). `eval(x, f, df)` sets
/// f and its derivative. Stops when the bracket is narrower than x_tolerance or |f| ≤
/// f_tolerance.
template <typename Eval>
MonotoneRootResult solve_monotone_root(Eval&& eval, double lo, double hi, double x_tolerance,
                                       double f_tolerance, int max_iterations = 200) {
  MonotoneRootResult r;
  double x = 0.5 * (lo + hi);
  for (r.iterations = 1; r.iterations <= max_iterations; ++r.iterations) {
    double f = 0.0, df = 0.0;
    eval(x, f, df);
    if (std::abs(f) <= f_tolerance) {
      r.x = x;
      r.converged = true;
      return r;
    }
    (f < 0.0 ? lo : hi) = x;
    if (hi - lo <= x_tolerance) {
      r.x = 0.5 * (lo + hi);
      r.converged = true;
      return r;
    }
    const double newton = df > 0.0 ? x - f / df : NAN;
    // Take Newton's step only when it lands inside the bracket (NaN fails both tests).
    x = (newton > lo && newton < hi) ? newton : 0.5 * (lo + hi);
  }
  r.x = x;
  return r;
}

}  // namespace floatdock::hydrostatics
