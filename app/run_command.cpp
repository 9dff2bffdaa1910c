#include "app/run_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "app/pack_command.hpp"
#include "app/progress.hpp"
#include "app/render_command.hpp"
#include "app/resident_memory.hpp"
#include "app/restart_case.hpp"
#include "app/run_lock.hpp"
#include "app/run_snapshot.hpp"
#include "solver/config/case_fields.hpp"
#include "solver/config/startup_report.hpp"
#include "solver/run/bubble_recorder.hpp"
#include "solver/run/checkpoint.hpp"
#include "solver/run/diagnostics.hpp"
#include "solver/run/periodic_checkpoint.hpp"
#include "solver/run/run_advice.hpp"
#include "solver/run/run_driver.hpp"
#include "solver/run/simulation.hpp"
#include "solver/run/stop_request.hpp"
#include "solver/util/durable_file.hpp"

namespace bubblebed {
namespace {

namespace fs = std::filesystem;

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

// The series and frames of the output instants, handed to the output thread.
class OutputObserver : public RunObserver {
 public:
  OutputObserver(const Case& c, const Simulation& sim, bool restart)
      : case_(c), options_(output_options(c)), plan_(output_plan(c)) {
    if (plan_.series_every > 0 || plan_.frame_every > 0)
      output_ = std::make_unique<render::RunOutput>(c.run_dir, options_, c.domain_width,
                                                    c.domain_height, restart, sim.time());
  }
  void after_step(const Simulation& sim) override {
    const long k = sim.steps();
    const bool series = plan_.series_at(k), frame = plan_.frame_at(k);
    if (output_ && (series || frame))
      output_->submit(
          take_snapshot(sim, case_, options_, series, frame, frame ? k / plan_.frame_every : 0));
  }
  // The totals of the output thread, once it has drained (nullptr: no output).
  std::unique_ptr<render::OutputStats> finish() {
    if (!output_) return nullptr;
    return std::make_unique<render::OutputStats>(output_->finish());
  }

 private:
  const Case& case_;
  render::OutputOptions options_;
  OutputPlan plan_;
  std::unique_ptr<render::RunOutput> output_;
};

// A progress line every 2 s of wall time.
class ProgressObserver : public RunObserver {
 public:
  ProgressObserver(const Case& c, long first, long end, std::ostream& err)
      : case_(c), first_(first), end_(end), progress_(err), err_(err) {}
  void after_step(const Simulation& sim) override {
    if (!progress_.due()) return;
    const double rate = (sim.steps() - first_) / progress_.elapsed();
    char line[200];
    std::snprintf(line, sizeof line,
                  "run: t = %.3f / %.3f s  %.0f steps/s  %.1f s wall per simulated s  ETA %.0f s  "
                  "%.0f MiB",
                  sim.time(), case_.end_time, rate, 1.0 / (rate * case_.cfd_dt),
                  (end_ - sim.steps()) / rate, resident_mib());
    err_ << line << std::endl;
  }

 private:
  const Case& case_;
  long first_, end_;
  Progress progress_;
  std::ostream& err_;
};

// What the output thread did, and what the solver waited for it.
void report_output(const render::OutputStats& s, double wall, std::ostream& out) {
  char line[400];
  if (s.series_written > 0) {
    std::snprintf(line, sizeof line,
                  "output: %ld series instants (particles.pvd, fields.pvd), %.1f ms each\n",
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
  std::snprintf(line, sizeof line,
                "output: the solver waited %.2f s for the output thread (%.1f%% of %.1f s)\n",
                1e-3 * s.solver_wait_ms, 0.1 * s.solver_wait_ms / wall, wall);
  out << line;
  for (const auto& m : s.movies) out << "output: wrote " << m << "\n";
  for (const auto& n : s.notes) out << "output: " << n << "\n";
}

void write_summary(const Case& c, const RunResult& r, double resident_start_mib,
                   std::ostream& out) {
  const double sim = r.steps * c.cfd_dt, wall = r.wall_s;
  const StepTimes& t = r.time;
  char line[512];
  std::snprintf(line, sizeof line,
                "run: %.3f s simulated in %.1f s wall: %.1f s wall per simulated second "
                "(DEM %.1f, local porosity %.1f, grid porosity+drag %.1f, gas %.1f, other %.1f)\n",
                sim, wall, wall / sim, t.dem / sim, t.local_porosity / sim, t.grid_porosity / sim,
                t.gas / sim, (wall - t.sum()) / sim);
  char memory[200];
  std::snprintf(memory, sizeof memory,
                "run: resident memory %.1f MiB at the start of the loop, %.1f MiB at its end "
                "(peak %.1f MiB)\n",
                resident_start_mib, resident_mib(), resident_mib("VmHWM"));
  out << line << memory;
  std::ofstream f(fs::path(c.run_dir) / "summary.txt", std::ios::app);
  f << line << memory;
  f.flush();
  if (!f) throw FileWriteError("cannot write " + (fs::path(c.run_dir) / "summary.txt").string());
}

// What a stopped run keeps: its last checkpoint, or (stopped before the
// first) its diagnostics and series only.
std::string what_is_kept(const Case& c, const std::string& checkpoint, const char* then) {
  std::ostringstream m;
  if (fs::exists(checkpoint))
    m << "the last checkpoint " << checkpoint << " is kept (t = "
      << read_checkpoint_info(checkpoint).header.time << " s; " << then << ")";
  else
    m << "no checkpoint yet (the first is due at t = " << c.checkpoint_interval << " s): "
      << c.run_dir
      << " keeps what it wrote up to the stop (diagnostics.csv, and the series and frames if "
         "any), nothing to continue from (run again with --overwrite)";
  return m.str();
}

// The exit code of a run that ended, with what it says.
int report_end(const Case& c, const RunResult& r, const Simulation& sim,
               const std::string& checkpoint, std::ostream& err) {
  if (r.end == RunEnd::interrupted) {
    err << "run: interrupted at t = " << sim.time() << " s; state saved to " << checkpoint
        << " (continue with --restart)\n";
    return 130;
  }
  if (r.end == RunEnd::output_failed) {
    err << "error: run stopped at t = " << sim.time() << " s: " << r.guard << "; "
        << what_is_kept(c, checkpoint, "free space, then continue with --restart") << "\n";
    return 4;
  }
  if (r.end == RunEnd::stopped) {
    const std::string said =
        "error: run stopped: " + r.guard + "; " +
        what_is_kept(c, checkpoint, "continue with --restart --accept_changes and a remedy") + "\n";
    err << said;
    try {
      write_file_durably((fs::path(c.run_dir) / kStoppedFile).string(), said, "stop record");
    } catch (const FileWriteError& e) {
      err << "run: " << e.what() << " (--resume will run it again)\n";
    }
    return 3;
  }
  return 0;
}

// --restart: the case given against the one the checkpoint was written
// with (app/restart_case.hpp). False (with the error said) if it may not
// continue.
bool restart_case_agrees(const Case& c, const std::string& checkpoint, bool accept_changes,
                         std::ostream& out, std::ostream& err) {
  std::string run_case;
  try {
    run_case = read_checkpoint_info(checkpoint).case_toml;
  } catch (const std::runtime_error& e) {
    err << "error: --restart: " << e.what() << "\n";
    return false;
  }
  if (run_case.empty()) {
    out << "run: --restart: " << checkpoint
        << " (version 3) holds no case: the case given is used unchecked\n";
    return true;
  }
  const std::vector<RestartDifference> diffs = restart_differences(run_case, c);
  const bool refused =
      !accept_changes && std::any_of(diffs.begin(), diffs.end(), [](const RestartDifference& d) {
        return !d.takes_effect;
      });
  if (refused) {
    err << "error: --restart: the case given differs from the one the run was made with (held "
           "in "
        << checkpoint << "):";
    for (const RestartDifference& d : diffs)
      if (!d.takes_effect)
        err << "\n  " << d.key << " = " << d.given_value << " given, " << d.run_value
            << " in the run";
    err << "\nOnly";
    const std::size_t n = std::size(kRestartChangeable);
    for (std::size_t k = 0; k < n; ++k)
      err << (k == 0 ? " " : k + 1 == n ? " and " : ", ") << kRestartChangeable[k];
    err << " may change on a restart. Continue with the run's case (bubblebed run "
        << (fs::path(c.run_dir) / "case.toml").string()
        << " --restart, if not edited since), change it on purpose (--accept_changes), or start "
           "a new run (--overwrite, or another --run_dir)\n";
    return false;
  }
  for (const RestartDifference& d : diffs)
    out << "run: --restart: " << d.key << " = " << d.given_value << " takes effect (the run had "
        << d.run_value << ")\n";
  return true;
}

// What a run and its analysis made, removed before a run replaces it
// (--overwrite): a report must not show the movies or plots of the old run.
void remove_old_outputs(const fs::path& dir) {
  if (!fs::is_directory(dir)) return;
  for (const char* old : {"particles", "fields", "frames", "bubbles.csv", "report.html",
                          "summary.txt", kStoppedFile})
    fs::remove_all(dir / old);
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string(), ext = e.path().extension().string();
    if (ext == ".png" || ext == ".mp4" || ext == ".gif" || ext == ".ogv" ||
        name.rfind("analysis", 0) == 0)
      fs::remove(e.path());
  }
}

}  // namespace

int run_command(const Case& c, RunStart start, std::ostream& out, std::ostream& err) {
  const fs::path dir(c.run_dir);
  const std::string diagnostics = (dir / "diagnostics.csv").string();
  const std::string checkpoint = (dir / "checkpoint.bbck").string();
  if (const std::string problem = missing_movie_tool(c); !problem.empty()) {
    err << "error: " << problem << "\n";
    return 2;
  }
  const RunLock lock(c.run_dir);
  if (!lock.held()) {
    err << "error: run_dir = " << c.run_dir << " is " << lock.why_not()
        << ": wait for that run to end, or choose another --run_dir\n";
    return 2;
  }
  if (start == RunStart::Resume) {
    if (std::ifstream stopped{dir / kStoppedFile}) {
      err << "run: --resume: " << c.run_dir << " was stopped by a guard (not run again):\n"
          << stopped.rdbuf();
      return 3;
    }
    start = fs::exists(checkpoint) ? RunStart::Restart : RunStart::Overwrite;
    if (start == RunStart::Overwrite && fs::exists(diagnostics))
      out << "run: --resume: no checkpoint in " << c.run_dir
          << " to continue from: starting afresh (its diagnostics, series and frames replaced)\n";
  }
  const bool restart = start == RunStart::Restart || start == RunStart::RestartWithChanges;
  if (restart && !fs::exists(checkpoint)) {
    err << "error: --restart: no checkpoint " << checkpoint << " to continue from\n";
    return 2;
  }
  if (restart &&
      !restart_case_agrees(c, checkpoint, start == RunStart::RestartWithChanges, out, err))
    return 2;
  if (start == RunStart::Fresh && fs::exists(diagnostics)) {
    err << "error: run_dir = " << c.run_dir << " holds a run already (diagnostics.csv): "
        << "continue it with --restart, replace it with --overwrite, or set --run_dir\n";
    return 2;
  }
  if (start == RunStart::Overwrite)
    remove_old_outputs(dir);
  fs::create_directories(dir);
  write_file_durably((dir / "case.toml").string(), to_toml(c), "case");
  if (c.output_interval > 0.0) render::write_paraview_script(c.run_dir, paraview_scene(c));
  const ModuleParameters m = module_parameters(c);
  report_derived(c, m.derived, out);
  report_grid(c, out);
  report_advice(advise(c, m.derived), out);

  Simulation sim(c, m, initial_particles(c, m, restart, checkpoint, out, err));
  if (restart) {
    sim.load(checkpoint);
    out << "run: continuing from " << checkpoint << " at t = " << sim.time() << " s\n";
  }
  const long end = std::lround(c.end_time / c.cfd_dt);
  DiagnosticsRecorder diag(diagnostics, sim, steps_per_interval(c.diagnostics_interval, c.cfd_dt),
                           restart);
  std::optional<BubbleRecorder> bubbles;
  if (c.bubble_interval > 0.0)
    bubbles.emplace((dir / "bubbles.csv").string(), sim,
                    steps_per_interval(c.bubble_interval, c.cfd_dt), restart);
  OutputObserver output(c, sim, restart);
  if (!restart) output.after_step(sim);  // the state at t = 0
  fs::remove(dir / kStoppedFile);  // the run goes on: no longer stopped
  PeriodicCheckpoint checkpoints(checkpoint, steps_per_interval(c.checkpoint_interval, c.cfd_dt),
                                 end);
  ProgressObserver progress(c, sim.steps(), end, err);
  const SignalStop stop;
  const double resident_start_mib = resident_mib();
  // the census before the checkpoint of the same step: a checkpoint never
  // precedes rows of its own time
  std::vector<RunObserver*> observers{&diag, &output};
  if (bubbles) observers.push_back(&*bubbles);
  observers.insert(observers.end(), {&checkpoints, &progress});
  const RunResult r = run_until(sim, end, observers, &stop);
  const int code = report_end(c, r, sim, checkpoint, err);
  try {
    if (const auto stats = output.finish()) report_output(*stats, r.wall_s, out);
  } catch (const FileWriteError& e) {
    if (code != 0) return code;  // said already
    err << "error: " << e.what() << "; the run's checkpoint " << checkpoint << " is complete\n";
    return 4;
  }
  if (code != 0) return code;
  if (r.steps > 0)
    write_summary(c, r, resident_start_mib, out);
  else
    out << "run: already at t = " << sim.time() << " s >= end_time = " << c.end_time << " s\n";
  out << "run: wrote " << diagnostics << ", " << checkpoint << "\n";
  return 0;
}

}  // namespace bubblebed
