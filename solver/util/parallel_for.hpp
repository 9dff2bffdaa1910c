// Split [0, n) into one contiguous block per OpenMP thread and call
// kernel(begin, end) on each: for loops whose iterations are independent
// (so the result does not depend on the thread count). With one thread, or
// fewer than `min_items` items, no parallel region is entered (libgomp
// allocates on a region's first use by a team).
#pragma once

#include <omp.h>

namespace bubblebed {

template <class Kernel>
void parallel_for(long n, Kernel&& kernel, long min_items = 1024) {
  if (n < min_items || omp_get_max_threads() == 1) {
    kernel(0L, n);
    return;
  }
#pragma omp parallel
  {
    const long threads = omp_get_num_threads(), t = omp_get_thread_num();
    kernel(n * t / threads, n * (t + 1) / threads);
  }
}

}  // namespace bubblebed
