#include "app/run_command.hpp"

#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "solver/config/case_fields.hpp"
#include "solver/run/checkpoint.hpp"
#include "solver/run/diagnostics.hpp"
#include "app/pack_command.hpp"
#include "app/progress.hpp"
#include "app/run_snapshot.hpp"
#include "solver/run/simulation.hpp"

namespace bubblebed {
namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_signal(int) { g_interrupted = 1; }

void add(StepTimes& a, const StepTimes& b) {
  a.dem += b.dem;
  a.local_porosity += b.local_porosity;
  a.grid_porosity += b.grid_porosity;
  a.gas += b.gas;
}
StepTimes scaled(const StepTimes& a, double f) {
  return {a.dem * f, a.local_porosity * f, a.grid_porosity * f, a.gas * f};
}

void log_grid(const Case& c, std::ostream& out) {
  const double dx = c.domain_width / c.grid_nx, dy = c.domain_height / c.grid_ny;
  char line[256];
  std::snprintf(line, sizeof line,
                "gas grid %d x %d, cells %.3g x %.3g mm = %.2f x %.2f d_p; depth %.3g mm; "
                "coupling %s; kernel l = %.3g mm, lambda %.3g\n",
                c.grid_nx, c.grid_ny, 1e3 * dx, 1e3 * dy, dx / c.particle_diameter,
                dy / c.particle_diameter, 1e3 * c.domain_depth * c.particle_diameter,
                c.coupling.c_str(), 1e3 * c.kernel_length * c.particle_diameter, c.kernel_lambda);
  out << line;
  // MODEL.md section 7: cells of about 3 d_p or larger
  if (std::min(dx, dy) < 2.5 * c.particle_diameter)
    out << "warning: gas cells smaller than 2.5 d_p: the grid porosity and beta become noisy "
           "(MODEL.md section 7 asks for about 3 d_p)\n";
}

// Particles to start from: the run's checkpoint (restart) or the packing.
Particles initial_particles(const Case& c, const ModuleParameters& m, bool restart,
                            const std::string& checkpoint, std::ostream& out, std::ostream& err) {
  Particles p;
  Dem dem(m.dem, static_cast<std::size_t>(c.particle_count));
  if (restart)
    read_checkpoint(checkpoint, c, p, dem);
  else
    load_or_pack(c, m, p, dem, out, err);
  return p;
}

void print_progress(const Simulation& sim, const Case& c, long first, long end,
                    const Progress& progress, std::ostream& err) {
  const double rate = (sim.steps() - first) / progress.elapsed();
  char line[200];
  std::snprintf(line, sizeof line,
                "run: t = %.3f / %.3f s  %.0f steps/s  %.1f s wall per simulated s  ETA %.0f s",
                sim.time(), c.end_time, rate, 1.0 / (rate * c.cfd_dt), (end - sim.steps()) / rate);
  err << line << std::endl;
}

// What the output thread did, and what the solver waited for it.
void report_output(const render::OutputStats& s, double wall, std::ostream& out) {
  char line[400];
  if (s.series_written > 0) {
    std::snprintf(line, sizeof line, "output: %ld series instants (particles.pvd, fields.pvd), %.1f ms each\n",
                  s.series_written, s.series_ms / s.series_written);
    out << line;
  }
  if (s.frames_written > 0) {
    const double n = static_cast<double>(s.frames_written);
    std::snprintf(line, sizeof line,
                  "output: %ld frames, %.1f ms each (render %.1f, read-back %.1f, PNG %.1f) on the "
                  "output thread\n",
                  s.frames_written, s.frame_ms.total_ms() / n, s.frame_ms.render_ms / n,
                  s.frame_ms.readback_ms / n, s.frame_ms.encode_ms / n);
    out << line;
  }
  std::snprintf(line, sizeof line, "output: the solver waited %.2f s for the output thread (%.1f%% of %.1f s)\n",
                1e-3 * s.solver_wait_ms, 0.1 * s.solver_wait_ms / wall, wall);
  out << line;
  for (const auto& m : s.movies) out << "output: wrote " << m << "\n";
  for (const auto& n : s.notes) out << "output: " << n << "\n";
}

void write_summary(const Case& c, double wall, const StepTimes& total, long steps,
                   std::ostream& out) {
  const double sim = steps * c.cfd_dt;
  char line[512];
  std::snprintf(line, sizeof line,
                "run: %.3f s simulated in %.1f s wall: %.1f s wall per simulated second "
                "(DEM %.1f, local porosity %.1f, grid porosity+drag %.1f, gas %.1f, other %.1f)\n",
                sim, wall, wall / sim, total.dem / sim, total.local_porosity / sim,
                total.grid_porosity / sim, total.gas / sim,
                (wall - total.dem - total.local_porosity - total.grid_porosity - total.gas) / sim);
  out << line;
  std::ofstream f(fs::path(c.run_dir) / "summary.txt", std::ios::app);
  f << line;
}

}  // namespace

int run_command(const Case& c, RunStart start, std::ostream& out, std::ostream& err) {
  const fs::path dir(c.run_dir);
  const std::string diagnostics = (dir / "diagnostics.csv").string();
  const std::string checkpoint = (dir / "checkpoint.bbck").string();
  const bool restart = start == RunStart::Restart;
  if (restart && !fs::exists(checkpoint)) {
    err << "error: --restart: no checkpoint " << checkpoint << " to continue from\n";
    return 2;
  }
  if (start == RunStart::Fresh && fs::exists(diagnostics)) {
    err << "error: run_dir = " << c.run_dir << " holds a run already (diagnostics.csv): "
        << "continue it with --restart, replace it with --overwrite, or set --run_dir\n";
    return 2;
  }
  if (start == RunStart::Overwrite)
    for (const char* old : {"particles", "fields", "frames"}) fs::remove_all(dir / old);
  fs::create_directories(dir);
  { std::ofstream(dir / "case.toml") << to_toml(c); }
  const ModuleParameters m = module_parameters(c);
  log_derived(c, m.derived, out);
  log_grid(c, out);

  Simulation sim(c, m, initial_particles(c, m, restart, checkpoint, out, err));
  if (restart) {
    sim.load(checkpoint);
    out << "run: continuing from " << checkpoint << " at t = " << sim.time() << " s\n";
  }
  DiagnosticsFile diag(diagnostics, restart, sim.time());
  if (!restart) diag.write(measure(sim, {}));
  const OutputPlan plan = output_plan(c);
  const render::OutputOptions options = output_options(c);
  std::unique_ptr<render::RunOutput> output;
  if (plan.series_every > 0 || plan.frame_every > 0)
    output = std::make_unique<render::RunOutput>(c.run_dir, options, c.domain_width,
                                                 c.domain_height, restart, sim.time());
  // the output instants: series and frames, handed to the output thread
  const auto observe = [&] {
    const long k = sim.steps();
    const bool series = plan.series_at(k), frame = plan.frame_at(k);
    if (output && (series || frame))
      output->submit(take_snapshot(sim, c, options, series, frame, frame ? k / plan.frame_every : 0));
  };
  if (!restart) observe();

  const long end = std::lround(c.end_time / c.cfd_dt);
  const long sample = steps_per_interval(c.diagnostics_interval, c.cfd_dt);
  const long every_checkpoint = steps_per_interval(c.checkpoint_interval, c.cfd_dt);
  g_interrupted = 0;
  auto* old_int = std::signal(SIGINT, on_signal);
  auto* old_term = std::signal(SIGTERM, on_signal);
  Progress progress(err);
  StepTimes since_sample, total;
  const long first = sim.steps();
  long in_sample = 0;
  int code = 0;
  try {
    while (sim.steps() < end && !g_interrupted) {
      sim.step();
      add(since_sample, sim.step_times());
      ++in_sample;
      if (sim.steps() % sample == 0) {
        add(total, since_sample);
        diag.write(measure(sim, scaled(since_sample, 1e3 / in_sample)));
        since_sample = {};
        in_sample = 0;
      }
      observe();
      if (sim.steps() % every_checkpoint == 0 || sim.steps() == end) sim.save(checkpoint);
      if (progress.due()) print_progress(sim, c, first, end, progress, err);
    }
    if (g_interrupted) {
      sim.save(checkpoint);
      err << "run: interrupted at t = " << sim.time() << " s; state saved to " << checkpoint
          << " (continue with --restart)\n";
      code = 130;
    }
  } catch (const StabilityError& e) {
    err << "error: run stopped: " << e.what() << "; the last checkpoint " << checkpoint
        << (fs::exists(checkpoint) ? " is kept" : " was not written yet") << "\n";
    code = 3;
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  const double wall = progress.elapsed();
  if (output) report_output(output->finish(), wall, out);
  if (code != 0) return code;
  add(total, since_sample);
  if (sim.steps() > first)
    write_summary(c, wall, total, sim.steps() - first, out);
  else
    out << "run: already at t = " << sim.time() << " s >= end_time = " << c.end_time << " s\n";
  out << "run: wrote " << diagnostics << ", " << checkpoint << "\n";
  return 0;
}

}  // namespace bubblebed
