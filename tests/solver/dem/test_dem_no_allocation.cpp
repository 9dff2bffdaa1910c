// The DEM step loop does not allocate: after a warm-up (buffers at their
// high-water mark), many steps with rebuilds and sorts make no call to
// malloc, with one thread and with two (counted: allocation_counter.hpp).
#include <gtest/gtest.h>

#include <omp.h>

#include <vector>

#include "solver/dem/dem.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/run/packing.hpp"
#include "tests/solver/allocation_counter.hpp"

using namespace bubblebed;

namespace {

long allocations_in_steps(int threads) {
  omp_set_num_threads(threads);
  Case c;
  c.particle_count = 600;
  c.domain_width = 0.03;
  c.domain_height = 0.1;
  Particles p = insert_random(module_parameters(c).packing);
  Dem dem(module_parameters(c).dem, p.size());
  const double dt = derive(c).dem_substep;
  for (int s = 0; s < 3000; ++s) dem.step(p, dt);  // falling bed: buffers grow to their peak
  const std::size_t builds = dem.neighbours().builds();
  const long before = test::allocations();
  for (int s = 0; s < 3000; ++s) dem.step(p, dt);
  const long made = test::allocations() - before;
  EXPECT_GT(dem.neighbours().builds(), builds + 5) << "the loop did rebuild and sort";
  return made;
}

}  // namespace

// The counter itself: an allocation is seen (else the tests below could not fail).
TEST(NoAllocation, TheCounterSeesAnAllocation) {
  const long before = test::allocations();
  std::vector<double>* volatile v = new std::vector<double>(1000, 1.0);
  const long made = test::allocations() - before;
  delete v;
  EXPECT_GE(made, 2);  // the vector object and its storage
}

TEST(NoAllocation, DemStepLoopOneThread) { EXPECT_EQ(allocations_in_steps(1), 0); }

TEST(NoAllocation, DemStepLoopTwoThreads) {
  if (omp_get_num_procs() < 2) GTEST_SKIP() << "one core";
  EXPECT_EQ(allocations_in_steps(2), 0);
  omp_set_num_threads(omp_get_num_procs());
}
