// The whole CFD-DEM step does not allocate (the time loop's rule): after a
// warm-up, steps of the decoupled scheme on the half bed make no call to
// malloc, in both step orders, with one thread and with two (counted:
// tests/solver/allocation_counter.hpp). The steps cross a spatial sort.
#include <gtest/gtest.h>

#include <omp.h>

#include "solver/run/module_parameters.hpp"
#include "solver/run/simulation.hpp"
#include "tests/solver/allocation_counter.hpp"
#include "tests/solver/run/test_bed_support.hpp"

using namespace bubblebed;

namespace {

long allocations_in_steps(const char* order, int threads) {
  omp_set_num_threads(threads);
  Case c = bed_test::half_bed_case();
  c.step_order = order;
  Simulation sim(module_parameters(c), bed_test::packed(c));
  for (int k = 0; k < 60; ++k) sim.step();  // buffers at their high-water mark
  const long before = test::allocations();
  for (int k = 0; k < 150; ++k) sim.step();  // DEM steps 180-630: the sort at 500
  const long made = test::allocations() - before;
  omp_set_num_threads(omp_get_num_procs());
  return made;
}

}  // namespace

TEST(NoAllocation, SequentialStepsOneAndTwoThreads) {
  EXPECT_EQ(allocations_in_steps("sequential", 1), 0);
  if (omp_get_num_procs() > 1) {
    EXPECT_EQ(allocations_in_steps("sequential", 2), 0);
  }
}

TEST(NoAllocation, OverlappedStepsOneAndTwoThreads) {
  EXPECT_EQ(allocations_in_steps("overlapped", 1), 0);
  if (omp_get_num_procs() > 1) {
    EXPECT_EQ(allocations_in_steps("overlapped", 2), 0);
  }
}
