// Every allocation of the test process, counted (allocation_counter_support.cpp):
// the step loops of the DEM and the gas must make none after their warm-up.
#pragma once

#include <atomic>

namespace bubblebed::test {

extern std::atomic<long> g_allocations;

// Allocations so far.
inline long allocations() { return g_allocations.load(); }

}  // namespace bubblebed::test
