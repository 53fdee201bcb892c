// Tests of floatdock::structure::SparseCholesky (CHOLMOD adapter) for every method and ordering.
// Each numerical assertion names its independent reference (a closed-form solution, an exact
// eigenvalue formula, a manufactured solution, or Eigen::SimplicialLLT as a peer) and justifies its
// tolerance. Measured figures are printed as "[ measured ]" lines.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sparse_cholesky_test_support.hpp"

namespace floatdock::structure {
namespace {

using namespace cholesky_test;

// Reference: tridiag(-1, 2, -1) x = 1 has the exact solution x_i = i (n + 1 - i) / 2, i = 1..n
// (the discrete Poisson problem with a quadratic, which the 3-point stencil differentiates
// exactly). Tolerance 1e-9 relative (max norm): cond_2 = cot^2(pi / (2(n+1))) ~ 4(n+1)^2/pi^2
// = 4.06e5 for n = 1000, and a backward-stable Cholesky solve has forward error ~ cond * c * eps
// = 9e-11 * c with c a small constant: 1e-9 leaves c ~ 10.
TEST_P(SparseCholeskyMethodTest, Laplacian1DMatchesClosedForm) {
  const Index n = 1000;
  const SparseMatrix A = laplacian_1d(n);
  VectorXd exact(n);
  for (Index k = 0; k < n; ++k) {
    const double i = static_cast<double>(k + 1);
    exact[k] = i * (static_cast<double>(n) + 1.0 - i) / 2.0;
  }
  const double condition = 1.0 / std::pow(std::tan(kPi / (2.0 * (n + 1))), 2);

  SparseCholesky cholesky = make();
  cholesky.analyze(A);
  ASSERT_TRUE(cholesky.analyzed());
  EXPECT_FALSE(cholesky.factorized());
  EXPECT_EQ(cholesky.rows(), n);
  // Reference: a tridiagonal matrix is a path graph, which AMD and the natural order eliminate
  // without fill (every eliminated node has one remaining neighbour): nnz(L) = 2n - 1 exactly.
  EXPECT_EQ(cholesky.factor_nonzeros(), 2 * n - 1);
  if (forced_supernodal()) {
    EXPECT_TRUE(cholesky.is_supernodal());
  }
  if (forced_simplicial()) {
    EXPECT_FALSE(cholesky.is_supernodal());
  }
  ASSERT_EQ(cholesky.factorize(A), FactorStatus::kSuccess) << cholesky.message();
  EXPECT_TRUE(cholesky.factorized());

  VectorXd x(n);
  cholesky.solve(VectorXd::Ones(n), x);
  const double error = relative_max_error(x, exact);
  report(std::string(GetParam().name) + " 1-D Laplacian n=1000 rel. error (cond 4.06e5)", error,
         1e-9);
  EXPECT_LT(error, 1e-9);
  EXPECT_GT(condition, 4.0e5);

  // Reference: the adapter reads only the lower triangle, so the lower-only storage of the same
  // matrix gives CHOLMOD identical input and a bit-identical solution.
  SparseCholesky lower_only = make();
  const SparseMatrix lower = lower_triangle(A);
  lower_only.analyze(lower);
  ASSERT_EQ(lower_only.factorize(lower), FactorStatus::kSuccess);
  VectorXd x_lower(n);
  lower_only.solve(VectorXd::Ones(n), x_lower);
  EXPECT_EQ((x_lower - x).lpNorm<Eigen::Infinity>(), 0.0);
}

// Reference: manufactured solution x_true, b = A x_true, on the 5-point Laplacian of a 60 x 60
// grid (n = 3600) with exactly known eigenvalues (laplacian_2d_extreme_eigenvalues).
// Residual tolerance: the Cholesky solve is backward stable, (A + dA) x = b with
// |dA| <= gamma_{3c+1} |L||L^T| (Higham, Accuracy and Stability, 2nd ed., Thm 10.4), c = entries
// in a column of L <= 3m = 180 for this grid; for this M-matrix |||L||L^T||| ~ ||A||, hence
// ||b - A x||_inf / (||A||_inf ||x||_inf) <= (9m + 1) eps = 1.2e-13.
// Error tolerance: x - x_true = A^{-1} r gives ||x - x_true||_2 / ||x_true||_2 <=
// cond_2 ||r||_2 / ||b||_2 rigorously (r the true residual; the computed one is within
// 6 eps |A||x| of it), with cond_2 = lambda_max / lambda_min = 1.5e3 exactly.
TEST_P(SparseCholeskyMethodTest, Laplacian2DManufacturedSolution) {
  const Index m = 60;
  const Index n = m * m;
  const SparseMatrix A = laplacian_2d(m);
  const auto [lambda_min, lambda_max] = laplacian_2d_extreme_eigenvalues(m);
  const double condition = lambda_max / lambda_min;
  const VectorXd x_true = manufactured(n);
  const VectorXd b = A * x_true;

  SparseCholesky cholesky = make();
  cholesky.analyze(A);
  ASSERT_EQ(cholesky.factorize(A), FactorStatus::kSuccess) << cholesky.message();
  // Reference: L contains tril(A) (no cancellation in a Laplacian) plus fill.
  EXPECT_GE(cholesky.factor_nonzeros(), (n + A.nonZeros()) / 2);
  VectorXd x(n);
  cholesky.solve(b, x);

  const VectorXd residual = b - A * x;
  const double norm_a_inf = 8.0;  // max row sum of |A|
  const double residual_tolerance = (9.0 * m + 1.0) * kEpsilon;
  const double backward =
      residual.lpNorm<Eigen::Infinity>() / (norm_a_inf * x.lpNorm<Eigen::Infinity>());
  report(std::string(GetParam().name) + " 2-D Laplacian 60x60 backward error", backward,
         residual_tolerance);
  EXPECT_LT(backward, residual_tolerance);

  const VectorXd abs_a_abs_x = A.cwiseAbs() * x.cwiseAbs();
  const double error_bound =
      condition * (residual.norm() + 6.0 * kEpsilon * abs_a_abs_x.norm()) / b.norm();
  const double error = (x - x_true).norm() / x_true.norm();
  report(std::string(GetParam().name) + " 2-D Laplacian 60x60 forward error (cond 1.5e3)", error,
         error_bound);
  EXPECT_LE(error, error_bound);
  EXPECT_LE(error, condition * residual_tolerance);
}

// Reference: symbolic analysis once, numeric factorisation of A + s I for several s (same
// pattern), each compared with the peer Eigen::SimplicialLLT of the same matrix and with the
// manufactured solution. Tolerance: both solvers are backward stable with backward error
// <= (9m + 1) eps (see Laplacian2DManufacturedSolution), so each is within cond(A + sI) times
// that of x_true and within twice that of each other; cond(A + sI) = (lambda_max + s) /
// (lambda_min + s) exactly.
TEST_P(SparseCholeskyMethodTest, RefactorWithShiftsMatchesPeer) {
  const Index m = 40;
  const Index n = m * m;
  const SparseMatrix A = laplacian_2d(m);
  const auto [lambda_min, lambda_max] = laplacian_2d_extreme_eigenvalues(m);
  const double backward_tolerance = (9.0 * m + 1.0) * kEpsilon;

  SparseCholesky cholesky = make();
  cholesky.analyze(A);
  const std::int64_t nonzeros = cholesky.factor_nonzeros();
  const bool supernodal = cholesky.is_supernodal();
  double worst_peer = 0.0;
  double worst_true = 0.0;
  double worst_tolerance = 0.0;
  for (const double s : {0.0, 0.25, 1.0, 4.0, 16.0}) {
    const SparseMatrix A_s = shifted(A, s);
    ASSERT_EQ(cholesky.factorize(A_s), FactorStatus::kSuccess) << cholesky.message();
    EXPECT_EQ(cholesky.factor_nonzeros(), nonzeros);
    EXPECT_EQ(cholesky.is_supernodal(), supernodal);
    PeerLlt peer(A_s);
    ASSERT_EQ(peer.info(), Eigen::Success);
    const double condition = (lambda_max + s) / (lambda_min + s);
    const double tolerance = condition * backward_tolerance;
    // Several right-hand sides on one factorisation.
    for (int rhs = 0; rhs < 4; ++rhs) {
      const VectorXd x_true = manufactured(n, 0.7 * rhs);
      const VectorXd b = A_s * x_true;
      VectorXd x(n);
      cholesky.solve(b, x);
      const VectorXd x_peer = peer.solve(b);
      const double to_peer = (x - x_peer).norm() / x_peer.norm();
      const double to_true = (x - x_true).norm() / x_true.norm();
      EXPECT_LE(to_peer, 2.0 * tolerance) << "s = " << s << ", rhs " << rhs;
      EXPECT_LE(to_true, tolerance) << "s = " << s << ", rhs " << rhs;
      worst_peer = std::max(worst_peer, to_peer / (2.0 * tolerance));
      worst_true = std::max(worst_true, to_true / tolerance);
      worst_tolerance = std::max(worst_tolerance, tolerance);
    }
  }
  report(std::string(GetParam().name) + " refactor A+sI: worst |x-x_peer| / tolerance", worst_peer,
         1.0);
  report(std::string(GetParam().name) + " refactor A+sI: worst |x-x_true| / tolerance", worst_true,
         1.0);

  // A failed numeric factorisation (A - 10 I is negative definite) in between leaves the
  // analysis usable: the next factorisation of the same pattern succeeds.
  EXPECT_EQ(cholesky.factorize(shifted(A, -10.0)), FactorStatus::kNotPositiveDefinite);
  const SparseMatrix A_2 = shifted(A, 2.0);
  ASSERT_EQ(cholesky.factorize(A_2), FactorStatus::kSuccess) << cholesky.message();
  const VectorXd x_true = manufactured(n, 1.3);
  VectorXd x(n);
  cholesky.solve(A_2 * x_true, x);
  EXPECT_LE((x - x_true).norm() / x_true.norm(),
            (lambda_max + 2.0) / (lambda_min + 2.0) * backward_tolerance);
}

// Reference: a symmetric indefinite matrix built as an SPD 2-D Laplacian (20 x 20 grid) with
// unknown 137 decoupled and given the diagonal -1. Every principal submatrix of the SPD block is
// SPD, so whatever the ordering, the only non-positive pivot is that of column 137.
TEST_P(SparseCholeskyMethodTest, IndefiniteReportsColumnWithoutCrash) {
  const Index m = 20;
  const Index n = m * m;
  const Index bad = 137;
  const SparseMatrix laplacian = laplacian_2d(m);
  std::vector<Triplet> entries;
  for (Index j = 0; j < n; ++j) {
    for (SparseMatrix::InnerIterator it(laplacian, j); it; ++it) {
      if (it.row() == bad || j == bad) continue;
      entries.emplace_back(it.row(), j, it.value());
    }
  }
  std::vector<Triplet> negative = entries;
  negative.emplace_back(bad, bad, -1.0);
  std::vector<Triplet> positive = entries;
  positive.emplace_back(bad, bad, 1.0);
  SparseMatrix indefinite(n, n);
  indefinite.setFromTriplets(negative.begin(), negative.end());
  SparseMatrix definite(n, n);
  definite.setFromTriplets(positive.begin(), positive.end());

  SparseCholesky cholesky = make();
  cholesky.analyze(indefinite);
  const FactorStatus status = cholesky.factorize(indefinite);
  EXPECT_EQ(status, FactorStatus::kNotPositiveDefinite);
  EXPECT_STREQ(to_string(status), "not_positive_definite");
  EXPECT_FALSE(cholesky.factorized());
  EXPECT_EQ(cholesky.failed_column(), bad);
  EXPECT_GE(cholesky.failed_pivot(), 0);
  EXPECT_LT(cholesky.failed_pivot(), n);
  EXPECT_NE(cholesky.message().find("column 137"), std::string::npos) << cholesky.message();
  if (GetParam().options.ordering == FillOrdering::kNatural) {
    EXPECT_EQ(cholesky.failed_pivot(), bad);
  }
  std::printf("[ measured ] %s indefinite: %s\n", GetParam().name, cholesky.message().c_str());

  VectorXd x(n);
  expect_input_error([&] { cholesky.solve(VectorXd::Ones(n), x); },
                     {"SparseCholesky::solve", "not_positive_definite", "column 137"});
  MatrixXd X(n, 2);
  expect_input_error([&] { cholesky.solve_columns(MatrixXd::Ones(n, 2), X); },
                     {"SparseCholesky::solve_columns", "not_positive_definite"});

  // Same pattern, now SPD: refactorising recovers, and the solution is right. Reference:
  // x_true manufactured; cond <= lambda_max / min(lambda_min, 1) of the 2-D Laplacian.
  ASSERT_EQ(cholesky.factorize(definite), FactorStatus::kSuccess) << cholesky.message();
  EXPECT_EQ(cholesky.failed_column(), -1);
  EXPECT_EQ(cholesky.failed_pivot(), -1);
  const VectorXd x_true = manufactured(n);
  cholesky.solve(definite * x_true, x);
  EXPECT_LE((x - x_true).norm() / x_true.norm(), 1e3 * (9.0 * m + 1.0) * kEpsilon);

  // Reference: A - 5 I for the 1-D Laplacian is negative definite (its eigenvalues lie in
  // (0, 4)); the first pivot eliminated, a diagonal entry 2 - 5 = -3, already fails.
  SparseCholesky negative_definite = make();
  const SparseMatrix minus = shifted(laplacian_1d(50), -5.0);
  negative_definite.analyze(minus);
  EXPECT_EQ(negative_definite.factorize(minus), FactorStatus::kNotPositiveDefinite);
  EXPECT_EQ(negative_definite.failed_pivot(), 0);
  EXPECT_GE(negative_definite.failed_column(), 0);
  EXPECT_LT(negative_definite.failed_column(), 50);
}

// Reference: the free-free chain of unit springs (tridiag(-1, 2, -1) with end diagonals 1) is
// singular (rigid translation); the clamped-free chain (first diagonal 2) with a unit load at
// the free end has the exact solution x_i = i + 1 (every spring carries the load).
// Tolerance 1e-9 relative: cond_2 ~ 4(2n+1)^2 / pi^2 = 1.6e6 for n = 1000, cond * eps = 3.6e-10.
TEST_P(SparseCholeskyMethodTest, SingularFreeChainAndClampedChain) {
  const Index n = 1000;
  SparseMatrix free_chain = laplacian_1d(n);
  free_chain.coeffRef(0, 0) = 1.0;
  free_chain.coeffRef(n - 1, n - 1) = 1.0;
  SparseCholesky cholesky = make();
  cholesky.analyze(free_chain);
  const FactorStatus status = cholesky.factorize(free_chain);
  EXPECT_TRUE(status == FactorStatus::kSingular || status == FactorStatus::kNotPositiveDefinite)
      << to_string(status) << ": " << cholesky.message();
  EXPECT_FALSE(cholesky.factorized());
  std::printf("[ measured ] %s free-free chain: %s: %s\n", GetParam().name, to_string(status),
              cholesky.message().c_str());
  if (GetParam().options.ordering == FillOrdering::kNatural) {
    // In the natural order every pivot is exactly 1 (integer arithmetic) and the last exactly 0.
    EXPECT_EQ(status, FactorStatus::kNotPositiveDefinite);
    EXPECT_EQ(cholesky.failed_column(), n - 1);
  }

  SparseMatrix clamped = free_chain;
  clamped.coeffRef(0, 0) = 2.0;
  ASSERT_EQ(cholesky.factorize(clamped), FactorStatus::kSuccess) << cholesky.message();
  VectorXd load = VectorXd::Zero(n);
  load[n - 1] = 1.0;
  VectorXd x(n);
  cholesky.solve(load, x);
  const VectorXd exact = VectorXd::LinSpaced(n, 1.0, static_cast<double>(n));
  const double error = relative_max_error(x, exact);
  report(std::string(GetParam().name) + " clamped spring chain n=1000 rel. error (cond 1.6e6)",
         error, 1e-9);
  EXPECT_LT(error, 1e-9);
}

// Reference: cubic Hermite beam elements reproduce the Euler-Bernoulli cantilever under a tip
// load exactly at the nodes: w(x) = P x^2 (3L - x) / (6 EI), theta(x) = P x (2L - x) / (2 EI)
// (Przemieniecki 1968; the exact solution is a cubic, inside the element space). Dock-girder
// numbers: L = 200 m, EI = 1e13 N m^2, P = 1e6 N, 400 elements (800 DOFs, banded).
// Tolerance: cond_2(K) is computed independently by a dense eigen-decomposition (Eigen's
// SelfAdjointEigenSolver) and the forward error bound cond * gamma_{3c+1}, c = 4 entries per
// column of L for this band, is used.
TEST_P(SparseCholeskyMethodTest, CantileverBeamMatchesEulerBernoulli) {
  const Index elements = 400;
  const double length = 200.0;
  const double bending_stiffness = 1e13;
  const double load = 1e6;
  const SparseMatrix K = cantilever_stiffness(elements, length, bending_stiffness);
  const Index n = K.rows();
  VectorXd f = VectorXd::Zero(n);
  f[n - 2] = load;
  VectorXd w_exact(elements);
  VectorXd theta_exact(elements);
  for (Index node = 1; node <= elements; ++node) {
    const double x = length * static_cast<double>(node) / static_cast<double>(elements);
    w_exact[node - 1] = load * x * x * (3.0 * length - x) / (6.0 * bending_stiffness);
    theta_exact[node - 1] = load * x * (2.0 * length - x) / (2.0 * bending_stiffness);
  }
  const Eigen::SelfAdjointEigenSolver<MatrixXd> eigen(MatrixXd(K), Eigen::EigenvaluesOnly);
  const double condition = eigen.eigenvalues().maxCoeff() / eigen.eigenvalues().minCoeff();
  const double tolerance = condition * 13.0 * kEpsilon;

  SparseCholesky cholesky = make();
  cholesky.analyze(K);
  ASSERT_EQ(cholesky.factorize(K), FactorStatus::kSuccess) << cholesky.message();
  VectorXd u(n);
  cholesky.solve(f, u);
  Eigen::Map<const VectorXd, 0, Eigen::InnerStride<2>> w(u.data(), elements);
  Eigen::Map<const VectorXd, 0, Eigen::InnerStride<2>> theta(u.data() + 1, elements);
  const double error_w = relative_max_error(w, w_exact);
  const double error_theta = relative_max_error(theta, theta_exact);
  report(std::string(GetParam().name) + " cantilever w rel. error (cond " +
             std::to_string(condition) + ")",
         error_w, tolerance);
  report(std::string(GetParam().name) + " cantilever theta rel. error", error_theta, tolerance);
  EXPECT_LT(error_w, tolerance);
  EXPECT_LT(error_theta, tolerance);
  EXPECT_NEAR(u[n - 2], load * std::pow(length, 3) / (3.0 * bending_stiffness),
              tolerance * u[n - 2]);
}

// Reference: solving k right-hand sides at once must agree with k single solves; both are
// backward-stable solutions, so for each column ||x_multi - x_single||_2 <= (||r_multi|| +
// ||r_single|| + 12 eps || |A||x| ||) / lambda_min rigorously (x1 - x2 = A^{-1}(r1 - r2), plus
// the rounding of the computed residuals), lambda_min exact for the 2-D Laplacian.
TEST_P(SparseCholeskyMethodTest, MultipleRightHandSidesMatchColumnByColumn) {
  const Index m = 30;
  const Index n = m * m;
  const SparseMatrix A = laplacian_2d(m);
  const double lambda_min = laplacian_2d_extreme_eigenvalues(m).first;
  SparseCholesky cholesky = make();
  cholesky.analyze(A);
  ASSERT_EQ(cholesky.factorize(A), FactorStatus::kSuccess);

  const Index k = 7;  // more than the 4 columns CHOLMOD's simplicial solve handles per pass
  MatrixXd B(n, k);
  for (Index j = 0; j < k; ++j) B.col(j) = A * manufactured(n, 0.3 * static_cast<double>(j));
  MatrixXd X(n, k);
  cholesky.solve_columns(B, X);

  // B and X as blocks of larger matrices (outer stride 2n != n).
  MatrixXd big_b = MatrixXd::Zero(2 * n, k + 1);
  big_b.block(n, 1, n, k) = B;
  MatrixXd big_x = MatrixXd::Constant(2 * n, k + 2, -7.0);
  cholesky.solve_columns(big_b.block(n, 1, n, k), big_x.block(3, 2, n, k));
  EXPECT_EQ((big_x.block(3, 2, n, k) - X).lpNorm<Eigen::Infinity>(), 0.0)
      << "same input values, same CHOLMOD calls: identical results expected";
  EXPECT_EQ(big_x(2, 2), -7.0);      // untouched above the block
  EXPECT_EQ(big_x(n + 3, 2), -7.0);  // untouched below the block

  double worst = 0.0;
  for (Index j = 0; j < k; ++j) {
    VectorXd x(n);
    cholesky.solve(B.col(j), x);
    const VectorXd r_multi = B.col(j) - A * X.col(j);
    const VectorXd r_single = B.col(j) - A * x;
    const VectorXd abs_a_abs_x = A.cwiseAbs() * x.cwiseAbs();
    const double bound =
        (r_multi.norm() + r_single.norm() + 12.0 * kEpsilon * abs_a_abs_x.norm()) / lambda_min;
    const double difference = (X.col(j) - x).norm();
    EXPECT_LE(difference, bound) << "column " << j;
    worst = std::max(worst, difference / bound);
  }
  report(std::string(GetParam().name) + " multi-RHS vs single: worst difference / bound", worst,
         1.0);

  // In place (B and X the same matrix) gives the same result.
  MatrixXd in_place = B;
  cholesky.solve_columns(in_place, in_place);
  EXPECT_EQ((in_place - X).lpNorm<Eigen::Infinity>(), 0.0);
  // One column and zero columns.
  MatrixXd one(n, 1);
  cholesky.solve_columns(B.col(0), one);
  EXPECT_LE((one.col(0) - X.col(0)).norm(), 1e-12 * X.col(0).norm());
  MatrixXd none(n, 0);
  cholesky.solve_columns(MatrixXd(n, 0), none);
}

INSTANTIATE_TEST_SUITE_P(
    Configurations, SparseCholeskyMethodTest,
    ::testing::Values(Configuration{"simplicial_amd",
                                    make_options(FactorMethod::kSimplicial, FillOrdering::kAmd)},
                      Configuration{"supernodal_amd",
                                    make_options(FactorMethod::kSupernodal, FillOrdering::kAmd)},
                      Configuration{"auto_amd",
                                    make_options(FactorMethod::kAuto, FillOrdering::kAmd)},
                      Configuration{"simplicial_natural", make_options(FactorMethod::kSimplicial,
                                                                       FillOrdering::kNatural)},
                      Configuration{"supernodal_natural", make_options(FactorMethod::kSupernodal,
                                                                       FillOrdering::kNatural)},
                      Configuration{"auto_automatic",
                                    make_options(FactorMethod::kAuto, FillOrdering::kAutomatic)}),
    [](const ::testing::TestParamInfo<Configuration>& param_info) {
      return param_info.param.name;
    });

}  // namespace
}  // namespace floatdock::structure
