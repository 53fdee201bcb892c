// SparseCholesky::solve allocates nothing after the first solve, for every method and ordering
// (the fixture is instantiated in sparse_cholesky_method_test.cpp). This file interposes malloc
// for the whole structure_test executable (allocation_counter.hpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>
#include <vector>

#include "allocation_counter.hpp"
#include "sparse_cholesky_test_support.hpp"

namespace floatdock::structure {
namespace {

using namespace cholesky_test;

#if FLOATDOCK_COUNT_ALLOCATIONS
// Reference: the requirement itself: after the first solve, solve() makes no heap allocation
// (counted exactly by the malloc/calloc/realloc interposition above), also after a
// refactorisation; the same for solve_columns() with an unchanged number of columns when the
// factor is simplicial. A supernodal multi-column solve calls the BLAS's dgemm, and OpenBLAS
// 0.3.21 (Debian 12) allocates inside dgemm (seen in a backtrace: malloc from libopenblas under
// cholmod_l_super_lsolve); that count is printed, not asserted.
TEST_P(SparseCholeskyMethodTest, SolveAllocatesNothingAfterFirst) {
  const Index m = 60;
  const Index n = m * m;
  const SparseMatrix A = laplacian_2d(m);
  SparseCholesky cholesky = make();
  cholesky.analyze(A);
  ASSERT_EQ(cholesky.factorize(A), FactorStatus::kSuccess);
  std::vector<VectorXd> loads;
  for (int i = 0; i < 10; ++i) loads.push_back(manufactured(n, 0.1 * i));
  VectorXd x(n);
  MatrixXd B(n, 6);
  B << loads[0], loads[1], loads[2], loads[3], loads[4], loads[5];
  MatrixXd X(n, 6);
  cholesky.solve(loads[0], x);  // first solve: allocates CHOLMOD's buffers
  cholesky.solve_columns(B, X);

  g_allocations = 0;
  g_counting = true;
  for (const VectorXd& load : loads) cholesky.solve(load, x);
  cholesky.solve(x, x);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);

  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 5; ++i) cholesky.solve_columns(B, X);
  cholesky.solve_columns(B.leftCols(3), X.leftCols(3));  // fewer columns: buffers still fit
  g_counting = false;
  if (cholesky.is_supernodal()) {
    std::printf("[ measured ] %s: 6 supernodal solve_columns() calls: %ld allocations (BLAS)\n",
                GetParam().name, g_allocations.load());
  } else {
    EXPECT_EQ(g_allocations.load(), 0);
  }

  ASSERT_EQ(cholesky.factorize(shifted(A, 1.0)), FactorStatus::kSuccess);
  g_allocations = 0;
  g_counting = true;
  for (const VectorXd& load : loads) cholesky.solve(load, x);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}
#endif

}  // namespace
}  // namespace floatdock::structure
