// The DEM and gas step loops do not allocate: after a warm-up (buffers at their
// high-water mark), many steps with rebuilds and sorts make no call to
// malloc, with one thread and with two. Counted by interposing malloc and
// friends (glibc), which catches operator new and libgomp alike; under
// AddressSanitizer by its allocation hook.
#include <gtest/gtest.h>

#include <omp.h>

#include <atomic>
#include <cstddef>
#include <vector>

#include <cmath>

#include "solver/run/module_parameters.hpp"
#include "solver/dem/dem.hpp"
#include "solver/gas/gas_solver.hpp"
#include "solver/run/packing.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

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
  const long before = g_allocations.load();
  for (int s = 0; s < 3000; ++s) dem.step(p, dt);
  const long made = g_allocations.load() - before;
  EXPECT_GT(dem.neighbours().builds(), builds + 5) << "the loop did rebuild and sort";
  return made;
}

}  // namespace

// The counter itself: an allocation is seen (else the tests below could not fail).
TEST(NoAllocation, TheCounterSeesAnAllocation) {
  const long before = g_allocations.load();
  std::vector<double>* volatile v = new std::vector<double>(1000, 1.0);
  const long made = g_allocations.load() - before;
  delete v;
  EXPECT_GE(made, 2);  // the vector object and its storage
}

TEST(NoAllocation, DemStepLoopOneThread) { EXPECT_EQ(allocations_in_steps(1), 0); }

TEST(NoAllocation, DemStepLoopTwoThreads) {
  if (omp_get_num_procs() < 2) GTEST_SKIP() << "one core";
  EXPECT_EQ(allocations_in_steps(2), 0);
  omp_set_num_threads(omp_get_num_procs());
}

// The gas step loop does not allocate either (gas_solver.hpp): a bed-like
// moving porosity, default parameters, after 50 warm-up steps; then with a
// forced refactorisation of the pressure preconditioner path (BDF2, van Leer).

namespace {

long allocations_in_gas_steps(bubblebed::GasParameters prm) {
  using namespace bubblebed;
  const Grid g(20, 108, 0.09, 0.5);
  GasSolver gas(g, prm);
  CellField eps(g), eps_old(g);
  XFaceField bx(g, 300.0), up(g);
  YFaceField by(g, 300.0), vp(g);
  auto bump = [&](int n) {
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double x = g.x_centre(i) - 0.045, y = g.y_centre(j) - 0.03 - 2.5e-5 * n;
        eps(i, j) = 1.0 - 0.4 * std::exp(-(x * x + y * y) / 1e-4);
      }
  };
  bump(0);
  for (int n = 1; n <= 50; ++n) {
    eps_old = eps;
    bump(n);
    gas.step({eps, eps_old, bx, by, up, vp, 5e-5});
  }
  const long before = g_allocations.load();
  for (int n = 51; n <= 1050; ++n) {
    eps_old = eps;
    bump(n);
    gas.step({eps, eps_old, bx, by, up, vp, 5e-5});
  }
  return g_allocations.load() - before;
}

}  // namespace

TEST(NoAllocation, GasStepLoop) {
  EXPECT_EQ(allocations_in_gas_steps(bubblebed::GasParameters{}), 0);
  bubblebed::GasParameters prm;
  prm.time_scheme = bubblebed::TimeScheme::BDF2;
  prm.convection = bubblebed::ConvectionScheme::VanLeer;
  EXPECT_EQ(allocations_in_gas_steps(prm), 0);
}
