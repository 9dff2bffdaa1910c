// The sphere mode's CFD-DEM loop: a restart from a checkpoint continues the
// run bit for bit, one thread and two give the same bits, a checkpoint of
// spheres is refused where discs are expected, and the coupled scheme's
// exchange with the spheres obeys Newton's third law.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <string>
#include <vector>

#include "solver/run/checkpoint.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/run/simulation.hpp"
#include "tests/solver/coupling/exchange_balance.hpp"
#include "tests/solver/spheres/sphere_beds.hpp"

using namespace bubblebed;

namespace {

// 600 spheres flying apart from a loose lattice in a slab 3 cm wide, 8 mm
// deep, with the paper's inlet: contacts, walls, plates and gas all at work.
Case small_slab() {
  Case c;
  c.domain_width = 0.03;
  c.domain_height = 0.1;
  c.particle_count = 600;
  c.grid_nx = 6;
  c.grid_ny = 20;
  c.frame_view_height = c.domain_height;
  c.validate();
  return c;
}

Spheres start_of(const Case& c) { return test::random_cloud(c, c.particle_count, 11); }

void expect_same_spheres(const Spheres& a, const Spheres& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.id, b.id);
  const auto da = a.double_arrays(), db = b.double_arrays();
  for (std::size_t k = 0; k < da.size(); ++k) EXPECT_EQ(*da[k], *db[k]) << "array " << k;
}

}  // namespace

TEST(SphereSimulation, RestartEqualsUninterruptedRun) {
  const Case c = small_slab();
  const ModuleParameters m = module_parameters(c);
  Simulation whole(m, start_of(c));
  for (int k = 0; k < 200; ++k) whole.step();
  whole.save("sphere_restart.bbck");
  for (int k = 0; k < 200; ++k) whole.step();

  Simulation resumed(m, start_of(c));
  resumed.load("sphere_restart.bbck");
  EXPECT_EQ(resumed.steps(), 200);
  for (int k = 0; k < 200; ++k) resumed.step();
  expect_same_spheres(*whole.spheres(), *resumed.spheres());
  const CellField &pa = whole.gas().p(), &pb = resumed.gas().p();
  EXPECT_EQ(std::vector<double>(pa.data(), pa.data() + pa.size()),
            std::vector<double>(pb.data(), pb.data() + pb.size()));
  EXPECT_EQ(whole.particles().local_porosity, resumed.particles().local_porosity);
  EXPECT_GT(whole.max_overlap(), 0.0);  // the spheres touched
}

TEST(SphereSimulation, OneAndTwoThreadsGiveTheSameBits) {
  if (omp_get_num_procs() < 2) GTEST_SKIP() << "one core";
  const Case c = small_slab();
  const ModuleParameters m = module_parameters(c);
  std::vector<Spheres> after;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Simulation s(m, start_of(c));
    for (int k = 0; k < 300; ++k) s.step();
    after.push_back(*s.spheres());
  }
  omp_set_num_threads(omp_get_num_procs());
  expect_same_spheres(after[0], after[1]);
}

// The coupled scheme: the gas takes from each cell what the spheres in it
// take from the gas (the drag of eqs 7-8 and -V grad p), so the exchange
// sums to zero to round-off, step by step.
TEST(SphereSimulation, TheCoupledSchemesExchangeBalancesToRoundOff) {
  Case c = small_slab();
  c.coupling = "coupled";
  Simulation sim(module_parameters(c), start_of(c));
  test::expect_exchange_balanced(sim, 40);
}

TEST(SphereSimulation, ACheckpointOfSpheresIsNotReadAsDiscs) {
  const Case c = small_slab();
  const ModuleParameters m = module_parameters(c);
  Simulation s(m, start_of(c));
  s.step();
  s.save("spheres.bbck");
  Particles p;
  Dem dem(m.dem, 0);
  try {
    read_checkpoint("spheres.bbck", m.checkpoint, p, dem);
    FAIL() << "read as discs";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("spheres.bbck holds spheres, the case has discs"),
              std::string::npos)
        << e.what();
  }
}
