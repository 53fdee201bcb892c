// SparseCholesky's bad input (InputError naming the call and the entry), statuses and options,
// and object lifetime. Each numerical assertion names its reference and justifies its tolerance.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "sparse_cholesky_test_support.hpp"

namespace floatdock::structure {
namespace {

using namespace cholesky_test;

// ---------------------------------------------------------------------------------------------
// Bad input, statuses, options and object lifetime (default options unless stated).

TEST(SparseCholeskyInputTest, RejectsNonSquareAndEmpty) {
  SparseCholesky cholesky;
  expect_input_error([&] { cholesky.analyze(SparseMatrix(3, 4)); },
                     {"SparseCholesky::analyze", "3 x 4", "square"});
  expect_input_error([&] { cholesky.analyze(SparseMatrix(0, 0)); },
                     {"SparseCholesky::analyze", "0 x 0", "non-empty"});
  EXPECT_FALSE(cholesky.analyzed());
  EXPECT_EQ(cholesky.rows(), 0);
  EXPECT_EQ(cholesky.factor_nonzeros(), 0);
}

TEST(SparseCholeskyInputTest, RejectsUpperTriangleOnly) {
  SparseCholesky cholesky;
  const SparseMatrix upper = laplacian_1d(10).triangularView<Eigen::Upper>();
  expect_input_error([&] { cholesky.analyze(upper); },
                     {"SparseCholesky::analyze", "9 entries above the diagonal", "lower"});
  // A diagonal matrix (no entry off the diagonal) is fine.
  SparseMatrix diagonal(3, 3);
  diagonal.setIdentity();
  cholesky.analyze(diagonal);
  EXPECT_EQ(cholesky.factorize(diagonal), FactorStatus::kSuccess);
}

TEST(SparseCholeskyInputTest, RejectsUnsortedRowIndices) {
  SparseMatrix A = laplacian_1d(4);
  A.makeCompressed();
  // Column 1 stores rows 0, 1, 2: swap the last two to make them unsorted.
  int* rows = A.innerIndexPtr() + A.outerIndexPtr()[1];
  std::swap(rows[1], rows[2]);
  SparseCholesky cholesky;
  expect_input_error([&] { cholesky.analyze(A); },
                     {"column 1", "row 1 after row 2", "strictly increasing"});
}

TEST(SparseCholeskyInputTest, CallsOutOfOrder) {
  const Index n = 10;
  const SparseMatrix A = laplacian_1d(n);
  SparseCholesky cholesky;
  VectorXd x(n);
  expect_input_error([&] { cholesky.factorize(A); }, {"SparseCholesky::factorize", "analyze"});
  expect_input_error([&] { cholesky.solve(VectorXd::Ones(n), x); },
                     {"SparseCholesky::solve", "analyze(A) and factorize(A)"});
  cholesky.analyze(A);
  expect_input_error([&] { cholesky.solve(VectorXd::Ones(n), x); },
                     {"SparseCholesky::solve", "call factorize(A)"});
  MatrixXd X(n, 1);
  expect_input_error([&] { cholesky.solve_columns(MatrixXd::Ones(n, 1), X); },
                     {"SparseCholesky::solve_columns", "call factorize(A)"});
  // A new analysis invalidates the factorisation.
  ASSERT_EQ(cholesky.factorize(A), FactorStatus::kSuccess);
  EXPECT_TRUE(cholesky.factorized());
  cholesky.analyze(A);
  EXPECT_FALSE(cholesky.factorized());
}

TEST(SparseCholeskyInputTest, RejectsNonFiniteEntries) {
  const Index n = 10;
  const SparseMatrix A = laplacian_1d(n);
  SparseCholesky cholesky;
  cholesky.analyze(A);
  SparseMatrix nan_entry = A;
  nan_entry.coeffRef(2, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_input_error([&] { cholesky.factorize(nan_entry); },
                     {"SparseCholesky::factorize", "A(2, 1)", "nan", "not finite"});
  SparseMatrix inf_diagonal = A;
  inf_diagonal.coeffRef(3, 3) = std::numeric_limits<double>::infinity();
  expect_input_error([&] { cholesky.factorize(inf_diagonal); }, {"A(3, 3)", "inf"});
  // Also in the (otherwise ignored) upper triangle.
  SparseMatrix nan_upper = A;
  nan_upper.coeffRef(1, 2) = std::numeric_limits<double>::quiet_NaN();
  expect_input_error([&] { cholesky.factorize(nan_upper); }, {"A(1, 2)", "nan"});
  EXPECT_FALSE(cholesky.factorized());

  ASSERT_EQ(cholesky.factorize(A), FactorStatus::kSuccess);
  VectorXd b = VectorXd::Ones(n);
  b[4] = -std::numeric_limits<double>::infinity();
  VectorXd x(n);
  expect_input_error([&] { cholesky.solve(b, x); }, {"SparseCholesky::solve", "b(4)", "-inf"});
  MatrixXd B = MatrixXd::Ones(n, 2);
  B(5, 1) = std::numeric_limits<double>::quiet_NaN();
  MatrixXd X(n, 2);
  expect_input_error([&] { cholesky.solve_columns(B, X); }, {"B(5, 1)", "nan"});
}

TEST(SparseCholeskyInputTest, RejectsSizeMismatches) {
  const Index n = 10;
  const SparseMatrix A = laplacian_1d(n);
  SparseCholesky cholesky;
  cholesky.analyze(A);
  expect_input_error([&] { cholesky.factorize(laplacian_1d(11)); },
                     {"SparseCholesky::factorize", "11 x 11", "10 x 10", "analyze"});
  ASSERT_EQ(cholesky.factorize(A), FactorStatus::kSuccess);
  VectorXd x(n);
  expect_input_error([&] { cholesky.solve(VectorXd::Ones(9), x); },
                     {"SparseCholesky::solve", "b has 9 rows", "expected 10"});
  VectorXd short_x(12);
  expect_input_error([&] { cholesky.solve(VectorXd::Ones(n), short_x); },
                     {"x has 12 rows", "expected 10"});
  MatrixXd X(n, 3);
  expect_input_error([&] { cholesky.solve_columns(MatrixXd::Ones(9, 3), X); },
                     {"SparseCholesky::solve_columns", "B is 9 x 3", "expected 10 rows"});
  expect_input_error([&] { cholesky.solve_columns(MatrixXd::Ones(n, 2), X); },
                     {"X is 10 x 3", "expected 10 x 2"});
}

TEST(SparseCholeskyInputTest, RejectsPatternDifferentFromAnalysed) {
  const Index n = 10;
  const SparseMatrix A = laplacian_1d(n);
  SparseCholesky cholesky;
  cholesky.analyze(A);
  ASSERT_EQ(cholesky.factorize(A), FactorStatus::kSuccess);
  VectorXd x_before(n);
  cholesky.solve(VectorXd::Ones(n), x_before);

  SparseMatrix extra = A;
  extra.coeffRef(5, 2) = -0.1;  // new entry below the diagonal
  extra.coeffRef(2, 5) = -0.1;
  expect_input_error(
      [&] { cholesky.factorize(extra); },
      {"SparseCholesky::factorize", "pattern differs", "column 2", "row 5", "analyze(A) again"});
  SparseMatrix missing = A;
  missing.coeffRef(4, 3) = 0.0;
  missing.prune(0.0);  // removes the stored entry (4, 3)
  expect_input_error([&] { cholesky.factorize(missing); },
                     {"pattern differs", "column 3", "lacks the analysed entry at row 4"});
  // An entry where the analysed pattern has a different row: column 1 stores rows 1, 2; give
  // it rows 1, 3 instead.
  SparseMatrix moved = lower_triangle(A);
  moved.makeCompressed();
  moved.innerIndexPtr()[moved.outerIndexPtr()[1] + 1] = 3;
  expect_input_error([&] { cholesky.factorize(moved); }, {"column 1", "row 3", "has row 2"});
  // A change confined to the ignored upper triangle is not a pattern change.
  SparseMatrix upper_changed = A;
  upper_changed.coeffRef(0, 7) = 5.0;
  EXPECT_EQ(cholesky.factorize(upper_changed), FactorStatus::kSuccess);

  // After a rejected factorize() the previous factorisation stays valid (same solution).
  SparseCholesky kept;
  kept.analyze(A);
  ASSERT_EQ(kept.factorize(A), FactorStatus::kSuccess);
  EXPECT_THROW(kept.factorize(extra), InputError);
  EXPECT_TRUE(kept.factorized());
  VectorXd x_after(n);
  kept.solve(VectorXd::Ones(n), x_after);
  EXPECT_EQ((x_after - x_before).lpNorm<Eigen::Infinity>(), 0.0);
}

// Reference: diag(1, 1e-20) has pivots 1 and 1e-20 exactly (L = diag(1, 1e-10)), so the pivot
// ratio is 1e-20 to rounding, below the default threshold n eps = 4.4e-16: reported singular.
// With the check disabled it is solved exactly (a diagonal solve, rounding 1 ulp).
TEST(SparseCholeskyStatusTest, SingularThresholdOption) {
  SparseMatrix A(2, 2);
  A.insert(0, 0) = 1.0;
  A.insert(1, 1) = 1e-20;
  SparseCholesky by_default;
  by_default.analyze(A);
  EXPECT_EQ(by_default.factorize(A), FactorStatus::kSingular);
  EXPECT_NEAR(by_default.pivot_ratio(), 1e-20, 1e-32);
  EXPECT_NE(by_default.message().find("singular"), std::string::npos);
  EXPECT_FALSE(by_default.factorized());

  SparseCholeskyOptions options;
  options.singular_pivot_ratio = 0.0;
  SparseCholesky unchecked(options);
  unchecked.analyze(A);
  ASSERT_EQ(unchecked.factorize(A), FactorStatus::kSuccess);
  VectorXd x(2);
  unchecked.solve(VectorXd::Constant(2, 3.0), x);
  EXPECT_NEAR(x[0], 3.0, 4.0 * kEpsilon * 3.0);
  EXPECT_NEAR(x[1], 3e20, 4.0 * kEpsilon * 3e20);

  options.singular_pivot_ratio = 0.7;  // above the pivot ratio 2/3 of tridiag(-1, 2, -1), n = 3
  options.ordering = FillOrdering::kNatural;
  SparseCholesky strict(options);
  strict.analyze(laplacian_1d(3));
  EXPECT_EQ(strict.factorize(laplacian_1d(3)), FactorStatus::kSingular);
  // Reference: pivots of tridiag(-1,2,-1) in natural order are (k+1)/k: 2, 3/2, 4/3.
  EXPECT_NEAR(strict.pivot_ratio(), (4.0 / 3.0) / 2.0, 4.0 * kEpsilon);

  options.singular_pivot_ratio = std::numeric_limits<double>::quiet_NaN();
  expect_input_error([&] { SparseCholesky rejected(options); }, {"singular_pivot_ratio", "nan"});
}

TEST(SparseCholeskyStatusTest, StatusAndOptionNames) {
  EXPECT_STREQ(to_string(FactorStatus::kSuccess), "success");
  EXPECT_STREQ(to_string(FactorStatus::kNotPositiveDefinite), "not_positive_definite");
  EXPECT_STREQ(to_string(FactorStatus::kSingular), "singular");
  EXPECT_STREQ(to_string(FactorStatus::kOutOfMemory), "out_of_memory");
  EXPECT_STREQ(to_string(FactorStatus::kLibraryError), "library_error");
  EXPECT_STREQ(to_string(FactorMethod::kAuto), "auto");
  EXPECT_STREQ(to_string(FactorMethod::kSimplicial), "simplicial");
  EXPECT_STREQ(to_string(FactorMethod::kSupernodal), "supernodal");
  EXPECT_STREQ(to_string(FillOrdering::kAmd), "amd");
  EXPECT_STREQ(to_string(FillOrdering::kNatural), "natural");
  EXPECT_STREQ(to_string(FillOrdering::kAutomatic), "automatic");
}

TEST(SparseCholeskyLifetimeTest, MoveKeepsFactorisation) {
  const Index n = 100;
  const SparseMatrix A = laplacian_1d(n);
  SparseCholeskyOptions options;
  options.method = FactorMethod::kSupernodal;
  SparseCholesky original(options);
  original.analyze(A);
  ASSERT_EQ(original.factorize(A), FactorStatus::kSuccess);
  VectorXd expected(n);
  original.solve(VectorXd::Ones(n), expected);

  SparseCholesky moved(std::move(original));
  EXPECT_TRUE(moved.factorized());
  EXPECT_TRUE(moved.is_supernodal());
  VectorXd x(n);
  moved.solve(VectorXd::Ones(n), x);
  EXPECT_EQ((x - expected).lpNorm<Eigen::Infinity>(), 0.0);

  // The moved-from object behaves like a new one with the same options.
  EXPECT_FALSE(original.analyzed());  // NOLINT(bugprone-use-after-move): documented state
  EXPECT_FALSE(original.factorized());
  EXPECT_EQ(original.rows(), 0);
  EXPECT_EQ(original.options().method, FactorMethod::kSupernodal);
  expect_input_error([&] { original.solve(VectorXd::Ones(n), x); }, {"SparseCholesky::solve"});
  original.analyze(A);
  ASSERT_EQ(original.factorize(A), FactorStatus::kSuccess);
  EXPECT_TRUE(original.is_supernodal());

  SparseCholesky assigned;
  assigned = std::move(moved);
  assigned.solve(VectorXd::Ones(n), x);
  EXPECT_EQ((x - expected).lpNorm<Eigen::Infinity>(), 0.0);
  EXPECT_FALSE(moved.analyzed());  // NOLINT(bugprone-use-after-move)
}

}  // namespace
}  // namespace floatdock::structure
