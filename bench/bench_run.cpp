// The solver alone: the run loop (run/run_driver.hpp) of the default case
// from the settled bed (its pack file, argument 1), no diagnostics and no
// output, for argument 2 simulated seconds (default 0.2), after 0.02 s of
// warm-up; argument 3 the coupling scheme. Prints the wall time per
// simulated second and its split; compare with `bubblebed run`
// (summary.txt) to see what diagnostics and output cost.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "solver/run/checkpoint.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/run/run_driver.hpp"
#include "solver/run/simulation.hpp"

using namespace bubblebed;

namespace {

// SIMPLER outer and CG iterations of the steps.
struct GasIterations : RunObserver {
  long outer = 0, cg = 0;
  void after_step(const Simulation& sim) override {
    outer += sim.gas_report().outer_iterations;
    cg += sim.gas_report().pressure_iterations;
  }
};

}  // namespace

int main(int argc, char** argv) {
  Case c;
  if (argc > 1) c.pack_file = argv[1];
  const double seconds = argc > 2 ? std::atof(argv[2]) : 0.2;
  if (argc > 3) c.coupling = argv[3];
  if (!std::filesystem::exists(c.pack_file)) {
    std::printf("no pack file %s: run `bubblebed pack` first\n", c.pack_file.c_str());
    return 1;
  }
  const ModuleParameters m = module_parameters(c);
  Particles p;
  Dem dem(m.dem, c.particle_count);
  read_checkpoint(c.pack_file, c, p, dem);
  Simulation sim(c, m, p);
  run_until(sim, std::lround(0.02 / c.cfd_dt), {});
  GasIterations gas;
  const long steps = std::lround(seconds / c.cfd_dt);
  const RunResult r = run_until(sim, sim.steps() + steps, {&gas});
  const double sim_s = steps * c.cfd_dt;
  const StepTimes& t = r.time;
  std::printf("solver alone (%s, %.3f s from t = 0.02 s): %.2f s wall per simulated second "
              "(DEM %.2f, local porosity %.2f, grid porosity + drag %.2f, gas %.2f, other %.2f)\n",
              c.coupling.c_str(), sim_s, r.wall_s / sim_s, t.dem / sim_s, t.local_porosity / sim_s,
              t.grid_porosity / sim_s, t.gas / sim_s, (r.wall_s - t.sum()) / sim_s);
  std::printf("gas: %.2f SIMPLER outer iterations and %.2f CG iterations per step\n",
              static_cast<double>(gas.outer) / steps, static_cast<double>(gas.cg) / steps);
  return r.end == RunEnd::finished ? 0 : 3;
}
