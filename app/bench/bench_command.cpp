#include "app/bench/bench_command.hpp"

#include <CLI/CLI.hpp>

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <vector>

#include "app/bench/bench_pair.hpp"
#include "app/bench/lammps_inputs.hpp"
#include "app/case/case_options.hpp"
#include "app/command/positive_option.hpp"
#include "app/run/pack_command.hpp"
#include "solver/dem/dem.hpp"
#include "solver/spheres/sphere_dem.hpp"
#include "solver/util/stopwatch.hpp"

namespace bubblebed {

namespace fs = std::filesystem;

namespace {

// ns per particle-step of `repeats` timed runs of `steps` steps after 200
// steps of warm-up, sorted.
template <class Engine, class Bed>
std::vector<double> timed_steps(Engine& dem, Bed& bed, double dt, long steps, int repeats) {
  for (int s = 0; s < 200; ++s) dem.step(bed, dt);
  std::vector<double> ns;
  for (int r = 0; r < repeats; ++r) {
    const Stopwatch clock;
    for (long s = 0; s < steps; ++s) dem.step(bed, dt);
    ns.push_back(1e9 * clock.seconds() / (double(steps) * bed.size()));
  }
  std::sort(ns.begin(), ns.end());
  return ns;
}

void say_timing(int threads, const std::vector<double>& ns, std::size_t n, double pairs,
                std::size_t builds, const std::string& contacts, std::ostream& out) {
  char line[320];
  std::snprintf(line, sizeof line,
                "  %d thread%s: %.1f ns per particle-step (median; min %.1f, max %.1f), "
                "%.3f ms per step; %s%.2f listed pairs per particle, %zu list builds\n",
                threads, threads > 1 ? "s" : " ", ns[ns.size() / 2], ns.front(), ns.back(),
                1e-6 * ns[ns.size() / 2] * n, contacts.c_str(), pairs, builds);
  out << line << std::flush;
}

void say_bench(const Case& c, long steps, int repeats, double dt, std::ostream& out) {
  out << "bench dem: settled bed of " << c.particle_count << " " << c.particles << ", "
      << repeats << " x " << steps << " steps of " << dt << " s per thread count (Release build: "
#ifdef NDEBUG
      << "yes"
#else
      << "NO, figures not representative"
#endif
      << ")\n";
}

// The thread counts timed: the case's `threads`, or 1 and 2.
std::vector<int> thread_counts(const Case& c) {
  return c.threads > 0 ? std::vector<int>{c.threads} : std::vector<int>{1, 2};
}

ExitCode bench_spheres(const Case& c, const ModuleParameters& m, long steps, int repeats,
                       const std::string& lammps_dir, std::ostream& out, std::ostream& err) {
  for (int threads : thread_counts(c)) {
    if (threads > omp_get_num_procs()) continue;
    omp_set_num_threads(threads);
    Spheres s;
    SphereDem dem(m.spheres, c.particle_count);
    load_or_pack(c, m, s, dem, out, err);
    if (!lammps_dir.empty() && threads == thread_counts(c).front()) {
      write_lammps_inputs(c, m, s, steps, lammps_dir);
      out << "bench dem: wrote " << lammps_dir << "/bed.data and in.bed: cd " << lammps_dir
          << " && lmp -in in.bed runs the same " << steps << " steps in LAMMPS\n";
    }
    const std::size_t builds0 = dem.neighbours().builds();
    const std::vector<double> ns = timed_steps(dem, s, m.derived.dem_substep, steps, repeats);
    say_timing(threads, ns, s.size(), double(dem.neighbours().pair_count()) / s.size(),
               dem.neighbours().builds() - builds0, "", out);
  }
  return ExitCode::ok;
}

}  // namespace

ExitCode bench_dem(const Case& c, long steps, int repeats, std::ostream& out, std::ostream& err,
                   const std::string& lammps_dir) {
  const ModuleParameters m = module_parameters(c);
  const double dt = m.derived.dem_substep;
  say_bench(c, steps, repeats, dt, out);
  if (m.particles == ParticleKind::spheres)
    return bench_spheres(c, m, steps, repeats, lammps_dir, out, err);
  if (!lammps_dir.empty()) throw BadInput("--lammps: the LAMMPS inputs are of spheres (particles = \"spheres\")");
  for (int threads : thread_counts(c)) {
    if (threads > omp_get_num_procs()) {
      out << "  " << threads << " threads: skipped (" << omp_get_num_procs() << " cores)\n";
      continue;
    }
    omp_set_num_threads(threads);
    Particles p;
    Dem dem(m.dem, c.particle_count);
    load_or_pack(c, m, p, dem, out, err);
    const std::size_t builds0 = dem.neighbours().builds();
    const std::vector<double> ns = timed_steps(dem, p, dt, steps, repeats);
    std::vector<int> per;
    dem.contacts_per_particle(p, per);
    char contacts[64];
    std::snprintf(contacts, sizeof contacts, "%.2f contacts per particle, ",
                  std::accumulate(per.begin(), per.end(), 0.0) / p.size());
    say_timing(threads, ns, p.size(), double(dem.neighbours().pair_count()) / p.size(),
               dem.neighbours().builds() - builds0, contacts, out);
  }
  return ExitCode::ok;
}

CLI::App* BenchCommand::add_to(CLI::App& app, Case& c) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks that print figures: dem, pair");
  bench->require_subcommand(1);
  bench->fallthrough();
  CLI::App* dem = add_case_command(*bench, "dem", "ns per particle-step of the settled bed", c);
  dem->add_option("--steps", steps_, "DEM steps per timed run (of each thread count: --threads, or 1 and 2)")
      ->capture_default_str()
      ->check(kPositive);
  dem->add_option("--repeats", repeats_, "timed runs per thread count")
      ->capture_default_str()
      ->check(kPositive);
  dem->add_option("--lammps", lammps_dir_,
                  "the sphere mode: also write the settled spheres and the same contact law, "
                  "walls and step as LAMMPS input (bed.data, in.bed) into this directory");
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
  return bench_dem(c, steps_, repeats_, out, err, lammps_dir_);
}

}  // namespace bubblebed
