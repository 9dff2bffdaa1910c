// Split [0, n) into one contiguous block per OpenMP thread and call
// kernel(begin, end) on each: for loops whose iterations are independent
// (so the result does not depend on the thread count). With one thread,
// fewer than `min_items` items, or inside a parallel region (a lane of an
// overlapped step: run/simulation.cpp), no parallel region is entered (libgomp
// allocates on a region's first use by a team, and for every single-thread
// region: a step loop must not allocate). Each thread of a plain `omp
// parallel` region calls the kernel on its share, so the compiler sees the
// kernel as an ordinary function (the outlined body of `omp parallel for`
// re-reads captured pointers after every store and ran some 7% slower in
// the DEM, measured).
#pragma once

#include <omp.h>

#include <limits>

namespace bubblebed {

// Where a loop's items are heavy (some 100 ns each: the gas interpolated
// at a particle, a drag law with its exp and log), a parallel region (a few
// us) pays from some hundred of them, not from the default's thousand.
inline constexpr long kHeavyItems = 128;

// One thread here: the team is one thread, or this is already inside a
// parallel region.
inline bool one_thread_here() { return omp_get_max_threads() == 1 || omp_in_parallel(); }

template <class Kernel>
void parallel_for(long n, Kernel&& kernel, long min_items = 1024) {
  if (n < min_items || one_thread_here()) {
    kernel(0L, n);
    return;
  }
#pragma omp parallel
  {
    const long threads = omp_get_num_threads(), t = omp_get_thread_num();
    kernel(n * t / threads, n * (t + 1) / threads);
  }
}

// parallel_for of a kernel that returns a value >= 0: the largest of the
// values the kernels return (0 for n = 0).
template <class Kernel>
double parallel_max(long n, Kernel&& kernel, long min_items = 1024) {
  if (n < min_items || one_thread_here()) return kernel(0L, n);
  double result = 0.0;
#pragma omp parallel reduction(max : result)
  {
    const long threads = omp_get_num_threads(), t = omp_get_thread_num();
    result = kernel(n * t / threads, n * (t + 1) / threads);
  }
  return result;
}

// parallel_for of a kernel that returns a value: the smallest of the values
// the kernels return (+inf for n = 0). Exact in any order: the same for any
// thread count.
template <class Kernel>
double parallel_min(long n, Kernel&& kernel, long min_items = 1024) {
  if (n < min_items || one_thread_here()) return kernel(0L, n);
  double result = std::numeric_limits<double>::infinity();
#pragma omp parallel reduction(min : result)
  {
    const long threads = omp_get_num_threads(), t = omp_get_thread_num();
    result = kernel(n * t / threads, n * (t + 1) / threads);
  }
  return result;
}

}  // namespace bubblebed
