// The solver alone: Simulation::step() of the default case from the
// settled bed (its pack file, argument 1), no diagnostics and no output,
// for argument 2 simulated seconds (default 0.2), after 0.02 s of warm-up.
// Prints the wall time per simulated second and its split; compare with
// `bubblebed run` (summary.txt) to see what diagnostics and output cost.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "solver/run/checkpoint.hpp"
#include "solver/run/simulation.hpp"

using namespace bubblebed;

int main(int argc, char** argv) {
  Case c;
  if (argc > 1) c.pack_file = argv[1];
  const double seconds = argc > 2 ? std::atof(argv[2]) : 0.2;
  if (argc > 3) c.coupling = argv[3];
  if (!std::filesystem::exists(c.pack_file)) {
    std::printf("no pack file %s: run `bubblebed pack` first\n", c.pack_file.c_str());
    return 1;
  }
  Particles p;
  Dem dem(module_parameters(c).dem, c.particle_count);
  read_checkpoint(c.pack_file, c, p, dem);
  Simulation sim(c, p);
  while (sim.time() < 0.02) sim.step();
  StepTimes sum;
  long outer = 0, cg = 0;
  const long steps = std::lround(seconds / c.cfd_dt);
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    sim.step();
    const StepTimes& t = sim.step_times();
    sum.dem += t.dem;
    sum.local_porosity += t.local_porosity;
    sum.grid_porosity += t.grid_porosity;
    sum.gas += t.gas;
    outer += sim.gas_report().outer_iterations;
    cg += sim.gas_report().pressure_iterations;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double sim_s = steps * c.cfd_dt;
  std::printf("solver alone (%s, %.3f s from t = 0.02 s): %.2f s wall per simulated second "
              "(DEM %.2f, local porosity %.2f, grid porosity + drag %.2f, gas %.2f, other %.2f)\n",
              c.coupling.c_str(), sim_s, wall / sim_s, sum.dem / sim_s, sum.local_porosity / sim_s,
              sum.grid_porosity / sim_s, sum.gas / sim_s,
              (wall - sum.dem - sum.local_porosity - sum.grid_porosity - sum.gas) / sim_s);
  std::printf("gas: %.2f SIMPLER outer iterations and %.2f CG iterations per step\n",
              static_cast<double>(outer) / steps, static_cast<double>(cg) / steps);
  return 0;
}
