#include "app/bench/bench_command.hpp"

#include <CLI/CLI.hpp>

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <vector>

#include "app/bench/bench_pair.hpp"
#include "app/case/case_options.hpp"
#include "app/command/positive_option.hpp"
#include "app/run/pack_command.hpp"
#include "solver/dem/dem.hpp"
#include "solver/util/stopwatch.hpp"

namespace bubblebed {

namespace fs = std::filesystem;

ExitCode bench_dem(const Case& c, long steps, int repeats, std::ostream& out, std::ostream& err) {
  const ModuleParameters m = module_parameters(c);
  const double dt = m.derived.dem_substep;
  const int max_threads = omp_get_num_procs();
  out << "bench dem: settled bed of " << c.particle_count << " particles, " << repeats
      << " x " << steps << " steps of " << dt << " s per thread count (Release build: "
#ifdef NDEBUG
      << "yes"
#else
      << "NO, figures not representative"
#endif
      << ")\n";
  for (int threads : {1, 2}) {
    if (threads > max_threads) {
      out << "  " << threads << " threads: skipped (" << max_threads << " cores)\n";
      continue;
    }
    omp_set_num_threads(threads);
    Particles p;
    Dem dem(m.dem, c.particle_count);
    load_or_pack(c, m, p, dem, out, err);
    for (int s = 0; s < 200; ++s) dem.step(p, dt);  // warm-up
    const std::size_t builds0 = dem.neighbours().builds();
    std::vector<double> ns;  // per particle-step, one per repeat
    for (int r = 0; r < repeats; ++r) {
      const Stopwatch clock;
      for (long s = 0; s < steps; ++s) dem.step(p, dt);
      const double wall = clock.seconds();
      ns.push_back(1e9 * wall / (double(steps) * p.size()));
    }
    std::sort(ns.begin(), ns.end());
    std::vector<int> per;
    dem.contacts_per_particle(p, per);
    const double contacts = std::accumulate(per.begin(), per.end(), 0.0) / p.size();
    char line[320];
    std::snprintf(line, sizeof line,
                  "  %d thread%s: %.1f ns per particle-step (median; min %.1f, max %.1f), "
                  "%.3f ms per step; %.2f contacts per particle, %.2f listed pairs per "
                  "particle, %zu list builds\n",
                  threads, threads > 1 ? "s" : " ", ns[ns.size() / 2], ns.front(), ns.back(),
                  1e-6 * ns[ns.size() / 2] * p.size(), contacts,
                  double(dem.neighbours().pair_count()) / p.size(),
                  dem.neighbours().builds() - builds0);
    out << line << std::flush;
  }
  return ExitCode::ok;
}

CLI::App* BenchCommand::add_to(CLI::App& app, Case& c) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks that print figures: dem, pair");
  bench->require_subcommand(1);
  bench->fallthrough();
  CLI::App* dem = add_case_command(*bench, "dem", "ns per particle-step of the settled bed", c);
  dem->add_option("--steps", steps_, "DEM steps per timed run")
      ->capture_default_str()
      ->check(kPositive);
  dem->add_option("--repeats", repeats_, "timed runs per thread count")
      ->capture_default_str()
      ->check(kPositive);
  pair_ = add_case_command(*bench, "pair",
                           "a run alone, then two side by side: the ratio of their wall times", c);
  pair_->add_option("--seconds", seconds_, "simulated time of each run [s]")
      ->capture_default_str()
      ->check(kPositive);
  return bench;
}

ExitCode BenchCommand::run(const Case& c, std::ostream& out, std::ostream& err) {
  if (pair_->parsed())
    return bench_pair(c, seconds_, fs::read_symlink("/proc/self/exe").string(), out, err);
  return bench_dem(c, steps_, repeats_, out, err);
}

}  // namespace bubblebed
