// IdaIntegrator's C++ path allocates nothing while IDA steps (ida_test_problems.hpp). This file
// replaces the global operator new for the whole simulation_test executable.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "ida_test_problems.hpp"

// ----------------------------------------------------------------------------------------------
// Allocation counter: replaces the global operator new so that a test can assert that the
// integrator's C++ path (trampolines, Eigen views, result construction on success) allocates
// nothing while IDA steps. SUNDIALS itself uses malloc and is not counted.
namespace {
bool g_count_allocations = false;
long g_allocation_count = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (g_count_allocations) ++g_allocation_count;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (g_count_allocations) ++g_allocation_count;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// GCC 12 warns (-Wmismatched-new-delete) when it inlines a replaced delete into a caller of
// new; the pair is consistent (malloc/free), so the replacements are kept out of line.
__attribute__((noinline)) void operator delete(void* p) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete[](void* p) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete(void* p, std::size_t) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace floatdock::simulation {
namespace {

using namespace ida_test;

// The integrator's own code allocates nothing while stepping (trampolines wrap N_Vector data
// with Eigen::Map; a successful IdaResult holds an empty string and vector). This counts global
// operator new (strings, vectors, exception text). Eigen heap temporaries would go through
// malloc and are not counted; they cannot occur here because a contiguous Map binds to
// Eigen::Ref<const VectorXd> without a copy, and Eigen::Ref<VectorXd> never copies.
TEST(IdaIntegratorTest, SteppingAllocatesNothingOnTheCppSide) {
  for (const LinearSolverKind solver : {LinearSolverKind::kDense, LinearSolverKind::kKlu}) {
    // The counter is live: a new-expression is seen.
    g_allocation_count = 0;
    g_count_allocations = true;
    int* volatile probe = new int(1);
    g_count_allocations = false;
    delete probe;
    ASSERT_EQ(g_allocation_count, 1);

    NonlinearIndex1System system(4);
    IdaIntegrator integrator(system, make_options(kRtol, kAtol, solver));
    integrator.initialize(0.0, system.exact(0.0), system.exact_derivative(0.0), system.mask());
    ASSERT_EQ(integrator.advance(0.1).status, IdaStatus::kSuccess);
    g_allocation_count = 0;
    g_count_allocations = true;
    const IdaResult result = integrator.advance(3.0);
    g_count_allocations = false;
    EXPECT_EQ(result.status, IdaStatus::kSuccess);
    EXPECT_EQ(g_allocation_count, 0) << "solver " << static_cast<int>(solver);
    EXPECT_GT(integrator.statistics().jacobian_evaluations, 0);
  }
}

}  // namespace
}  // namespace floatdock::simulation
