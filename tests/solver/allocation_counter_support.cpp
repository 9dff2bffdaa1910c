// The allocation counter of the no-allocation tests (allocation_counter.hpp):
// malloc and friends interposed (glibc), which catches operator new and
// libgomp alike; under AddressSanitizer its allocation hook.
#include <atomic>
#include <cstddef>

#include "tests/solver/allocation_counter.hpp"

namespace bubblebed::test {
std::atomic<long> g_allocations{0};
}  // namespace bubblebed::test

using bubblebed::test::g_allocations;

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer (scripts/sanitize.sh), which owns malloc: it calls
// this hook (a weak symbol of its runtime) on every allocation of the
// process, as the interposition below sees them in a plain build.
extern "C" void __sanitizer_malloc_hook(const volatile void*, std::size_t) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
}
#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

extern "C" void* malloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t m) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, m);
}
extern "C" void* realloc(void* p, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
extern "C" void* memalign(std::size_t a, std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(a, n);
}
#endif

