#pragma once
// Allocation counter for tests (glibc only): an executable that includes this header (in one
// translation unit) interposes malloc/calloc/realloc, so every heap allocation of the process
// (operator new, Eigen's aligned_malloc, CHOLMOD through SuiteSparse_config's malloc_func) is
// counted while `g_counting` is on. FLOATDOCK_COUNT_ALLOCATIONS is 1 where counting works: not
// under AddressSanitizer, whose runtime calls malloc through dlsym before its shadow memory is
// mapped (an instrumented read of g_counting there crashes the test executable at its start).
#include <atomic>
#include <cstddef>

namespace {
std::atomic<bool> g_counting{false};  // (declared everywhere: the tests skip where it does not count)
std::atomic<long> g_allocations{0};
}  // namespace

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define FLOATDOCK_COUNT_ALLOCATIONS 1
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* malloc(std::size_t size) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_realloc(pointer, size);
}
}
#else
#define FLOATDOCK_COUNT_ALLOCATIONS 0
#endif
