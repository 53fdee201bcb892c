// Median time per elastic-catenary solve in C++ (floatdock/mooring/catenary.hpp), cold and warm
// start, on FD150's chain swept from slack to nearly taut (400 spans, the sequence a time
// simulation produces) and on a line set evaluation of FD150's four lines. MoorPy's time for
// the same solves is measured by benchmarks/bench_catenary.py in the same run (it calls this).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "floatdock/core/pose.hpp"
#include "floatdock/core/rotation.hpp"
#include "floatdock/mooring/catenary.hpp"
#include "floatdock/mooring/mooring_line_set.hpp"

namespace fm = floatdock::mooring;

namespace {

template <typename F>
double median_ns_per_solve(F&& run, int solves, int repeats) {
  std::vector<double> samples;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    run();
    const auto stop = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / solves);
  }
  std::nth_element(samples.begin(), samples.begin() + repeats / 2, samples.end());
  return samples[repeats / 2];
}

}  // namespace

int main() {
  const double w = 115.0 * 9.80665 * (1.0 - 1025.0 / 7850.0);
  const fm::CatenaryLine chain{260.0, 4.93e8, w, 0.0};
  const int n = 400, repeats = 51;
  std::vector<double> spans(n);
  for (int i = 0; i < n; ++i) spans[i] = 225.0 + (258.0 - 225.0) * i / (n - 1);
  volatile double sink = 0.0;
  int iterations_cold = 0, iterations_warm = 0;

  const double cold = median_ns_per_solve(
      [&] {
        iterations_cold = 0;
        for (double x : spans) {
          const auto s = fm::solve_catenary(chain, x, 33.3);
          sink = sink + s.fairlead_h;
          iterations_cold += s.iterations;
        }
      },
      n, repeats);
  const double warm = median_ns_per_solve(
      [&] {
        iterations_warm = 0;
        fm::CatenarySolution previous = fm::solve_catenary(chain, spans[0], 33.3);
        for (int i = 1; i < n; ++i) {
          previous = fm::solve_catenary(chain, spans[i], 33.3, {}, &previous);
          sink = sink + previous.fairlead_h;
          iterations_warm += previous.iterations;
        }
      },
      n - 1, repeats);

  // FD150's four lines, wrench + 6×6 stiffness, warm-started along a surge sweep.
  std::vector<fm::MooringLine> lines;
  const double corners[4][3] = {{0.0, 20.0, 135.0}, {150.0, 20.0, 45.0},
                                {150.0, -20.0, -45.0}, {0.0, -20.0, -135.0}};
  for (int i = 0; i < 4; ++i) {
    fm::MooringLine l;
    l.name = "line" + std::to_string(i);
    l.p_BF_B = Eigen::Vector3d(corners[i][0], corners[i][1], 14.0);
    const double b = floatdock::core::radians_from_degrees(corners[i][2]);
    l.p_WA_W = Eigen::Vector3d(corners[i][0] + 240.0 * std::cos(b),
                               corners[i][1] + 240.0 * std::sin(b), -22.0);
    l.line = chain;
    lines.push_back(l);
  }
  const auto model = fm::build_mooring_line_set(lines);
  fm::MooringLineSetWorkspace ws(model);
  const double set = median_ns_per_solve(
      [&] {
        for (int i = 0; i < n; ++i) {
          floatdock::core::Pose X;
          X.p_AB_A = Eigen::Vector3d(-10.0 + 20.0 * i / (n - 1), 0.0, -2.7);
          const auto load = fm::evaluate_mooring_line_set(model, ws, X);
          sink = sink + load.F_Bo_W.force.x();
        }
      },
      n, repeats);

  std::printf("bench_catenary: median of %d repetitions\n", repeats);
  std::printf("  FD150 chain, cold start: %8.1f ns per solve (%.1f Newton iterations)\n", cold,
              double(iterations_cold) / n);
  std::printf("  FD150 chain, warm start: %8.1f ns per solve (%.1f Newton iterations)\n", warm,
              double(iterations_warm) / (n - 1));
  std::printf("  FD150 line set (4 lines, wrench + 6x6 stiffness, warm): %8.1f ns per evaluation\n",
              set);
  return sink == 12345.0;
}
