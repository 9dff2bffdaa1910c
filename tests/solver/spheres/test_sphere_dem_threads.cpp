// The sphere DEM's step loop: the same bits for one thread and two (pair
// forces gathered in a fixed order), and no allocation after its warm-up
// (allocation_counter.hpp), with rebuilds and sorts in the loop.
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "solver/config/derived.hpp"
#include "solver/spheres/sphere_dem.hpp"
#include "tests/solver/allocation_counter.hpp"
#include "tests/solver/spheres/sphere_beds.hpp"

using namespace bubblebed;

namespace {

// The experiment's slab, 0.09 m x 0.1 m x 8 mm, 3000 spheres falling and
// colliding from a loose lattice, with rolling resistance on so that every
// term is used.
Case falling_case() {
  Case c;
  c.domain_height = 0.1;
  c.rolling_friction = 0.05;
  return c;
}

// Positions and spins by id after `steps` steps on `threads` threads.
std::vector<double> state_after(int threads, int steps) {
  omp_set_num_threads(threads);
  const Case c = falling_case();
  Spheres s = test::random_cloud(c, 3000, 7);
  SphereDem dem(sphere_dem_parameters(c), s.size());
  const double dt = derive(c).dem_substep;
  for (int k = 0; k < steps; ++k) dem.step(s, dt);
  std::vector<double> by_id(6 * s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double values[6] = {s.x[i], s.y[i], s.z[i], s.wx[i], s.wy[i], s.wz[i]};
    for (int q = 0; q < 6; ++q) by_id[6 * s.id[i] + q] = values[q];
  }
  omp_set_num_threads(omp_get_num_procs());
  return by_id;
}

}  // namespace

TEST(SphereDem, TheSameBitsForOneThreadAndTwo) {
  if (omp_get_num_procs() < 2) GTEST_SKIP() << "one core";
  const std::vector<double> one = state_after(1, 1000), two = state_after(2, 1000);
  ASSERT_EQ(one.size(), two.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < one.size(); ++k) differ += one[k] != two[k];
  EXPECT_EQ(differ, 0u);
}

TEST(SphereDem, TheStepLoopDoesNotAllocate) {
  for (int threads : {1, 2}) {
    if (threads > omp_get_num_procs()) continue;
    omp_set_num_threads(threads);
    const Case c = falling_case();
    Spheres s = test::random_cloud(c, 3000, 3);
    SphereDem dem(sphere_dem_parameters(c), s.size());
    const double dt = derive(c).dem_substep;
    for (int k = 0; k < 1500; ++k) dem.step(s, dt);  // the buffers grow to their peak
    const std::size_t builds = dem.neighbours().builds();
    const long before = test::allocations();
    for (int k = 0; k < 1500; ++k) dem.step(s, dt);
    EXPECT_EQ(test::allocations() - before, 0) << threads << " thread(s)";
    EXPECT_GT(dem.neighbours().builds(), builds + 5) << "the loop did rebuild and sort";
  }
  omp_set_num_threads(omp_get_num_procs());
}
