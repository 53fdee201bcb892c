// IdaIntegrator against DAEs with closed-form solutions: accuracy and tolerance
// proportionality (dense and KLU), and the analytic Jacobians against finite differences. The
// problems and the accuracy bounds are in ida_test_problems.hpp.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ida_test_problems.hpp"

namespace floatdock::simulation {
namespace {

using namespace ida_test;

double run_linear(double rtol, double atol, bool provide_jacobian) {
  LinearIndex1System system;
  system.provide_jacobian_ = provide_jacobian;
  IdaIntegrator integrator(system, make_options(rtol, atol));
  integrator.initialize(0.0, LinearIndex1System::exact(0.0),
                        LinearIndex1System::exact_derivative(0.0), vec2(1.0, 0.0));
  return max_error_over(integrator, uniform_times(0.1, 100), LinearIndex1System::exact);
}

// 1. Analytic index-1 DAEs: accuracy against the closed form, and convergence.
TEST(IdaIntegratorTest, LinearIndex1MatchesClosedFormAndConverges) {
  // Reference: problem A above (closed form x = 1 - cos t). Outputs every 0.1 s to t = 10;
  // max |y| = 1 + sqrt(2) + 1 < 3.5, so tol_scale = 3.5 rtol + atol.
  const double tol_scale = 3.5 * kRtol + kAtol;
  const double error = run_linear(kRtol, kAtol, true);
  const double error_dq = run_linear(kRtol, kAtol, false);  // IDA's difference-quotient J
  const double error_tight = run_linear(kRtol / 100, kAtol / 100, true);
  report("linear_max_error", error);
  report("linear_max_error_dq_jacobian", error_dq);
  report("linear_max_error_tol_over_100", error_tight);
  report("linear_tol_scale", tol_scale);
  EXPECT_LT(error, kGlobalErrorFactor * tol_scale);
  EXPECT_LT(error_dq, kGlobalErrorFactor * tol_scale);
  EXPECT_LT(error_tight, kGlobalErrorFactor * tol_scale / 100);
  EXPECT_LT(error_tight, error / 10) << "no tolerance proportionality";
}

double run_nonlinear(double rtol, double atol, LinearSolverKind solver, int blocks,
                     VectorXd* final_state = nullptr) {
  NonlinearIndex1System system(blocks);
  IdaIntegrator integrator(system, make_options(rtol, atol, solver));
  integrator.initialize(0.0, system.exact(0.0), system.exact_derivative(0.0), system.mask());
  const double error =
      max_error_over(integrator, uniform_times(0.1, 50), [&](double t) { return system.exact(t); });
  if (final_state) *final_state = integrator.y();
  return error;
}

TEST(IdaIntegratorTest, NonlinearIndex1MatchesClosedFormAndConverges) {
  // Reference: problem B above (x = 1/(1 + t), z = x^2), outputs every 0.1 s to t = 5;
  // max |y| = 1, so tol_scale = rtol + atol.
  const double tol_scale = kRtol + kAtol;
  const double error = run_nonlinear(kRtol, kAtol, LinearSolverKind::kDense, 1);
  const double error_tight = run_nonlinear(kRtol / 100, kAtol / 100, LinearSolverKind::kDense, 1);
  report("nonlinear_max_error", error);
  report("nonlinear_max_error_tol_over_100", error_tight);
  EXPECT_LT(error, kGlobalErrorFactor * tol_scale);
  EXPECT_LT(error_tight, kGlobalErrorFactor * tol_scale / 100);
  EXPECT_LT(error_tight, error / 10) << "no tolerance proportionality";
}

// Returns the per-component max errors (x1, x2) of problem C over t = 0.1, 0.2, ..., 1.
VectorXd run_ascher_petzold(double rtol, double atol, LinearSolverKind solver) {
  AscherPetzoldSystem system;
  IdaOptions options = make_options(rtol, atol, solver);
  // x2 is an index-2 variable (see problem C): leave it out of the error test. Without this,
  // IDA's error test on x2 fails at every step once rtol <= 1e-6 and the step size collapses
  // (seen here: 14591 steps and 6329 error-test failures at rtol 1e-6, too_much_work at 1e-8).
  options.suppress_algebraic_error_test = true;
  IdaIntegrator integrator(system, options);
  integrator.initialize(0.0, AscherPetzoldSystem::exact(0.0),
                        AscherPetzoldSystem::exact_derivative(0.0), vec2(1.0, 0.0));
  VectorXd errors;
  max_error_over(integrator, uniform_times(0.1, 10), AscherPetzoldSystem::exact, &errors);
  return errors;
}

// Bound for x2 of problem C. x2 is not in the error test; it follows from the first equation,
// x2 = (x1' - a(t) x1 - 2 e^t) / (alpha - 1), so its error is the BDF error in x1' divided by
// alpha - 1 = 9. The BDF derivative error is the state error divided by the step size
// (Brenan, Campbell & Petzold 1996, sec. 3.2: the index-2 variable loses one order of h), and
// IDA takes steps h >= 0.02 on [0, 1] here, so x2 may carry 1 / (9 * 0.02) ~ 5.6 times the
// state bound: 20 * 5.6 ~ 100 tol_scale.
constexpr double kIndex2ErrorFactor = 100.0;

TEST(IdaIntegratorTest, AscherPetzoldExampleMatchesClosedForm) {
  // Reference: Ascher & Petzold 1998 example 10.2 (problem C), outputs every 0.1 to t = 1 as in
  // idaAnalytic_mels.c. max |y| = e (x1 and |x2(1)|), so tol_scale = e rtol + atol.
  const double tol_scale = std::exp(1.0) * kRtol + kAtol;
  const VectorXd error = run_ascher_petzold(kRtol, kAtol, LinearSolverKind::kDense);
  const VectorXd error_tight =
      run_ascher_petzold(kRtol / 100, kAtol / 100, LinearSolverKind::kDense);
  report("ascher_petzold_x1_max_error", error[0]);
  report("ascher_petzold_x2_max_error", error[1]);
  report("ascher_petzold_x1_max_error_tol_over_100", error_tight[0]);
  report("ascher_petzold_x2_max_error_tol_over_100", error_tight[1]);
  report("ascher_petzold_tol_scale", tol_scale);
  EXPECT_LT(error[0], kGlobalErrorFactor * tol_scale);
  EXPECT_LT(error_tight[0], kGlobalErrorFactor * tol_scale / 100);
  EXPECT_LT(error[1], kIndex2ErrorFactor * tol_scale);
  EXPECT_LT(error_tight[1], kIndex2ErrorFactor * tol_scale / 100);
  EXPECT_LT(error_tight[0], error[0] / 10) << "no tolerance proportionality in x1";
  EXPECT_LT(error_tight[1], error[1] / 10) << "no tolerance proportionality in x2";
}

// 2. The sparse (KLU) path.
TEST(IdaIntegratorTest, KluAgreesWithDenseAndClosedForm) {
  // Reference: problem B with 50 blocks (n = 100, nnz = 200; a_k from 0.5 to 2, max |y| = 4).
  // Dense LU and KLU solve the same Newton systems; they differ only by rounding in the
  // factorisation, so the two runs agree far inside the tolerance: we require 0.1 tol_scale
  // (a wrong sparse pattern or value order would perturb Newton and show at tolerance level or
  // above; a stale pattern after IDA's SUNMatZero would make KLU fail outright).
  const int blocks = 50;
  const double tol_scale = 4.0 * kRtol + kAtol;
  VectorXd dense_final;
  VectorXd klu_final;
  const double dense_error =
      run_nonlinear(kRtol, kAtol, LinearSolverKind::kDense, blocks, &dense_final);
  const double klu_error = run_nonlinear(kRtol, kAtol, LinearSolverKind::kKlu, blocks, &klu_final);
  const double difference = (dense_final - klu_final).cwiseAbs().maxCoeff();
  report("klu_nonlinear_max_error", klu_error);
  report("dense_nonlinear_max_error_50_blocks", dense_error);
  report("klu_minus_dense_at_t5", difference);
  EXPECT_LT(klu_error, kGlobalErrorFactor * tol_scale);
  EXPECT_LT(dense_error, kGlobalErrorFactor * tol_scale);
  EXPECT_LT(difference, 0.1 * tol_scale);

  // Problem C through KLU (a pattern with a structural zero on the diagonal).
  const double ap_tol_scale = std::exp(1.0) * kRtol + kAtol;
  const VectorXd ap_klu = run_ascher_petzold(kRtol, kAtol, LinearSolverKind::kKlu);
  const VectorXd ap_dense = run_ascher_petzold(kRtol, kAtol, LinearSolverKind::kDense);
  report("klu_ascher_petzold_x1_max_error", ap_klu[0]);
  report("klu_ascher_petzold_x2_max_error", ap_klu[1]);
  EXPECT_LT(ap_klu[0], kGlobalErrorFactor * ap_tol_scale);
  EXPECT_LT(ap_klu[1], kIndex2ErrorFactor * ap_tol_scale);
  EXPECT_NEAR(ap_klu[0], ap_dense[0], 0.1 * ap_tol_scale);
  EXPECT_NEAR(ap_klu[1], ap_dense[1], 0.1 * ap_tol_scale);
}

// 3. Analytic Jacobians against central finite differences of the residual.
// Column j of J = dF/dy + cj dF/dy' is d/de F(t, y + e e_j, y' + cj e e_j) at e = 0, taken by
// central differences with step h_j = 1e-5 max(1, |y_j|): truncation O(h^2 F''') ~ 1e-10 and
// rounding O(eps |F| / h) ~ 1e-11 for these O(1)..O(10) residuals, so 1e-7 (1 + |J_ij|) is a
// safe bound; entries outside the CSC pattern must vanish to the same bound.
void expect_jacobian_matches_finite_differences(const std::string& label,
                                                SparseJacobianSystem& system, double t, double cj,
                                                const VectorXd& y, const VectorXd& yp) {
  const int n = system.size();
  MatrixXd analytic = MatrixXd::Zero(n, n);
  ASSERT_EQ(system.dense_jacobian(t, cj, y, yp, analytic), 0);
  std::vector<int> starts;
  std::vector<int> rows;
  system.jacobian_pattern(starts, rows);
  MatrixXd in_pattern = MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    for (int k = starts[j]; k < starts[j + 1]; ++k) in_pattern(rows[k], j) = 1.0;
  }
  VectorXd r_plus(n);
  VectorXd r_minus(n);
  double max_difference = 0.0;
  for (int j = 0; j < n; ++j) {
    const double h = 1e-5 * std::max(1.0, std::abs(y[j]));
    VectorXd y_plus = y;
    VectorXd y_minus = y;
    VectorXd yp_plus = yp;
    VectorXd yp_minus = yp;
    y_plus[j] += h;
    y_minus[j] -= h;
    yp_plus[j] += cj * h;
    yp_minus[j] -= cj * h;
    ASSERT_EQ(system.residual(t, y_plus, yp_plus, r_plus), 0);
    ASSERT_EQ(system.residual(t, y_minus, yp_minus, r_minus), 0);
    const VectorXd column = (r_plus - r_minus) / (2.0 * h);
    for (int i = 0; i < n; ++i) {
      const double difference = std::abs(column[i] - analytic(i, j));
      max_difference = std::max(max_difference, difference);
      EXPECT_LE(difference, 1e-7 * (1.0 + std::abs(analytic(i, j))))
          << "J(" << i << "," << j << ")";
      if (in_pattern(i, j) == 0.0) {
        EXPECT_LE(std::abs(column[i]), 1e-7)
            << "nonzero outside the pattern at (" << i << "," << j << ")";
      }
    }
  }
  report("jacobian_fd_max_difference_" + label, max_difference);
}

TEST(IdaIntegratorTest, AnalyticJacobiansMatchFiniteDifferences) {
  // Off-solution points (the Jacobian must be right everywhere, not only on the solution).
  LinearIndex1System linear;
  expect_jacobian_matches_finite_differences("linear", linear, 0.7, 37.0, vec2(0.3, -1.2),
                                             vec2(2.0, 0.5));
  NonlinearIndex1System nonlinear(3);
  VectorXd y(6);
  y << 0.9, 0.7, 1.3, -0.4, 0.6, 2.0;
  VectorXd yp(6);
  yp << -0.5, 0.1, 0.2, 0.3, -1.0, 0.0;
  expect_jacobian_matches_finite_differences("nonlinear_3_blocks", nonlinear, 1.1, 12.5, y, yp);
  AscherPetzoldSystem ascher_petzold;
  expect_jacobian_matches_finite_differences("ascher_petzold", ascher_petzold, 0.4, 250.0,
                                             vec2(1.5, -0.8), vec2(1.0, 3.0));
}

}  // namespace
}  // namespace floatdock::simulation
