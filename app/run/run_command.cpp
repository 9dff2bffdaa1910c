#include "app/run/run_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "app/case/case_options.hpp"
#include "app/run/live_view.hpp"
#include "app/run/pack_command.hpp"
#include "app/run/render_command.hpp"
#include "app/run/resident_memory.hpp"
#include "app/run/restart_case.hpp"
#include "app/run/run_lock.hpp"
#include "app/run/run_observers.hpp"
#include "report/live_page.hpp"
#include "solver/config/startup_report.hpp"
#include "solver/run/bubble_recorder.hpp"
#include "solver/run/checkpoint.hpp"
#include "solver/run/diagnostics.hpp"
#include "solver/run/periodic_checkpoint.hpp"
#include "solver/run/run_advice.hpp"
#include "solver/run/run_driver.hpp"
#include "solver/run/simulation.hpp"
#include "solver/run/stop_request.hpp"
#include "solver/run/thread_governor.hpp"
#include "solver/util/durable_file.hpp"

namespace bubblebed {
namespace {

namespace fs = std::filesystem;

struct RunFiles {
  fs::path dir;
  std::string diagnostics, checkpoint;
  explicit RunFiles(const Case& c)
      : dir(c.run_dir),
        diagnostics((dir / "diagnostics.csv").string()),
        checkpoint((dir / "checkpoint.bbck").string()) {}
};

// The bed to start from, discs or spheres (the other empty).
struct StartBed {
  Particles discs;
  Spheres spheres;
};

// The bed to start from: the run's checkpoint (restart) or the packing.
StartBed initial_bed(const Case& c, const ModuleParameters& m, bool restart,
                     const std::string& checkpoint, std::ostream& out, std::ostream& err) {
  StartBed b;
  const auto n = static_cast<std::size_t>(c.particle_count);
  if (m.particles == ParticleKind::spheres) {
    SphereDem dem(m.spheres, n);
    Particles plane;
    if (restart)
      read_checkpoint(checkpoint, m.checkpoint, b.spheres, dem, nullptr, plane);
    else
      load_or_pack(c, m, b.spheres, dem, out, err);
    return b;
  }
  Dem dem(m.dem, n);
  if (restart)
    read_checkpoint(checkpoint, m.checkpoint, b.discs, dem);
  else
    load_or_pack(c, m, b.discs, dem, out, err);
  return b;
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
ExitCode report_end(const Case& c, const RunResult& r, const Simulation& sim,
                    const std::string& checkpoint, std::ostream& err) {
  if (r.end == RunEnd::interrupted) {
    err << "run: interrupted at t = " << sim.time() << " s; state saved to " << checkpoint
        << " (continue with --restart)\n";
    return ExitCode::interrupted;
  }
  if (r.end == RunEnd::output_failed) {
    err << "error: run stopped at t = " << sim.time() << " s: " << r.guard << "; "
        << what_is_kept(c, checkpoint, "free space, then continue with --restart") << "\n";
    return ExitCode::output_failed;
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
    return ExitCode::failed;
  }
  return ExitCode::ok;
}

// --restart: the case given against the one the checkpoint was written
// with (app/run/restart_case.hpp). Throws BadInput when it may not continue.
void check_restart_case(const Case& c, const std::string& checkpoint, bool accept_changes,
                        std::ostream& out) {
  std::string run_case;
  try {
    run_case = read_checkpoint_info(checkpoint).case_toml;
  } catch (const CheckpointError& e) {
    throw BadInput(std::string("--restart: ") + e.what());
  }
  if (run_case.empty()) {
    out << "run: --restart: " << checkpoint
        << " (version 3) holds no case: the case given is used unchecked\n";
    return;
  }
  const std::vector<RestartDifference> diffs = restart_differences(run_case, c);
  const bool refused =
      !accept_changes && std::any_of(diffs.begin(), diffs.end(), [](const RestartDifference& d) {
        return !d.takes_effect;
      });
  if (refused) {
    std::ostringstream m;
    m << "--restart: the case given differs from the one the run was made with (held in "
      << checkpoint << "):";
    for (const RestartDifference& d : diffs)
      if (!d.takes_effect)
        m << "\n  " << d.key << " = " << d.given_value << " given, " << d.run_value << " in the run";
    m << "\nOnly " << restart_changeable_keys()
      << " may change on a restart. Continue with the run's case (bubblebed run "
      << (fs::path(c.run_dir) / "case.toml").string()
      << " --restart, if not edited since), change it on purpose (--accept_changes), or start "
         "a new run (--overwrite, or another --run_dir)";
    throw BadInput(m.str());
  }
  for (const RestartDifference& d : diffs)
    out << "run: --restart: " << d.key << " = " << d.given_value << " takes effect (the run had "
        << d.run_value << ")\n";
}

// What a run and its analysis made, removed before a run replaces it
// (--overwrite): a report must not show the movies or plots of the old run.
void remove_old_outputs(const fs::path& dir) {
  if (!fs::is_directory(dir)) return;
  for (const char* old : {"particles", "particles.pvd", "fields", "fields.pvd", "frames",
                          "open_in_paraview.py", "bubbles.csv", "report.html", "summary.txt",
                          kStoppedFile, kLivePageFile, render::kLiveStateFile})
    fs::remove_all(dir / old);
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string(), ext = e.path().extension().string();
    if (ext == ".png" || ext == ".mp4" || ext == ".gif" || ext == ".ogv" ||
        name.rfind("analysis", 0) == 0)
      fs::remove(e.path());
  }
}

bool is_restart(RunStart s) { return s == RunStart::Restart || s == RunStart::RestartWithChanges; }

// How the run starts, from what run_dir holds (a checkpoint, a stopped
// run, a run already there); throws BadInput when it may not, returns a
// code when there is nothing to run (a stopped run given --resume).
std::optional<ExitCode> settle_start(const Case& c, const RunFiles& f, RunStart& start,
                                     std::ostream& out, std::ostream& err) {
  if (start == RunStart::Resume) {
    if (std::ifstream stopped{f.dir / kStoppedFile}) {
      err << "run: --resume: " << c.run_dir << " was stopped by a guard (not run again):\n"
          << stopped.rdbuf();
      return ExitCode::failed;
    }
    start = fs::exists(f.checkpoint) ? RunStart::Restart : RunStart::Overwrite;
    if (start == RunStart::Overwrite && fs::exists(f.diagnostics))
      out << "run: --resume: no checkpoint in " << c.run_dir
          << " to continue from: starting afresh (its diagnostics, series and frames replaced)\n";
  }
  const bool restart = is_restart(start);
  if (restart && !fs::exists(f.checkpoint))
    throw BadInput("--restart: no checkpoint " + f.checkpoint + " to continue from");
  if (restart) check_restart_case(c, f.checkpoint, start == RunStart::RestartWithChanges, out);
  if (start == RunStart::Fresh && fs::exists(f.diagnostics))
    throw BadInput("run_dir = " + c.run_dir +
                   " holds a run already (diagnostics.csv): continue it with --restart, replace "
                   "it with --overwrite, or set --run_dir");
  return std::nullopt;
}

// The start-up report: the derived quantities, the grid, the advice.
void report_start(const Case& c, const ModuleParameters& m, std::ostream& out) {
  report_derived(c, m.derived, out);
  report_grid(c, out);
  report_advice(advise(m), out);
}

// The run directory before the loop: the old run's outputs removed
// (--overwrite), the case, the ParaView script, the live page (--live; a
// restart without it removes the page of the run's earlier part, which
// would show a run that has ended).
void prepare_run_dir(const Case& c, const RunFiles& f, RunStart start, bool live) {
  if (start == RunStart::Overwrite) remove_old_outputs(f.dir);
  fs::create_directories(f.dir);
  write_file_durably((f.dir / "case.toml").string(), case_file_text(c), "case");
  if (c.output_interval > 0.0) render::write_paraview_script(c.run_dir, paraview_scene(c));
  if (live) {
    write_live_page(c.run_dir);
  } else {
    fs::remove(f.dir / kLivePageFile);
    fs::remove(f.dir / render::kLiveStateFile);
  }
}

// Where the results are and the command to type next.
void say_next_steps(const RunFiles& f, const std::vector<std::string>& movies, std::ostream& out) {
  const std::string dir = f.dir.string();
  std::vector<std::pair<std::string, std::string>> rows{
      {"bubblebed analyze " + dir, "figures, plots, report.html"}};
  if (fs::exists(f.dir / render::kParaViewScriptFile))
    rows.push_back({"paraview --script=" + (f.dir / render::kParaViewScriptFile).string(),
                    "the series in ParaView"});
  for (const std::string& m : movies) rows.push_back({m, "a movie"});
  rows.push_back({"bubblebed run --restart --run_dir " + dir + " --end_time T",
                  "run it on to a later end_time T"});
  std::size_t width = 0;
  for (const auto& r : rows) width = std::max(width, r.first.size());
  out << "Next:\n";
  for (const auto& [command, what] : rows)
    out << "  " << command << std::string(width + 2 - command.size(), ' ') << what << "\n";
}

// The time loop with its observers, to end_time or a stop.
ExitCode run_loop(const Case& c, const RunFiles& f, const ModuleParameters& m, bool restart,
                  bool live, StartBed start, std::ostream& out, std::ostream& err) {
  std::optional<Simulation> made;
  if (m.particles == ParticleKind::spheres)
    made.emplace(m, std::move(start.spheres));
  else
    made.emplace(m, std::move(start.discs));
  Simulation& sim = *made;
  if (restart) {
    sim.load(f.checkpoint);
    out << "run: continuing from " << f.checkpoint << " at t = " << sim.time() << " s\n";
  }
  const long end = std::lround(c.end_time / c.cfd_dt);
  DiagnosticsRecorder diag(f.diagnostics, sim, m.measures,
                           steps_per_interval(c.diagnostics_interval, c.cfd_dt), restart);
  std::optional<BubbleRecorder> bubbles;
  if (c.bubble_interval > 0.0)
    bubbles.emplace((f.dir / "bubbles.csv").string(), sim, c.bubble_porosity,
                    steps_per_interval(c.bubble_interval, c.cfd_dt), restart);
  OutputObserver output(c, sim, restart, live);
  if (live)
    out << "run: watch it live: open file://" << fs::absolute(f.dir / kLivePageFile).string()
        << " in a browser\n";
  if (!restart) output.after_step(sim);  // the state at t = 0
  fs::remove(f.dir / kStoppedFile);      // the run goes on: no longer stopped
  PeriodicCheckpoint checkpoints(f.checkpoint,
                                 steps_per_interval(c.checkpoint_interval, c.cfd_dt), end);
  ProgressObserver progress(c, end, err);
  const SignalStop stop;
  const double resident_start_mib = resident_mib();
  // the threads the other processes leave cores free for (threads = 0)
  ThreadGovernor governor(governed_threads(c.threads));
  // the census before the checkpoint of the same step: a checkpoint never
  // precedes rows of its own time
  std::vector<RunObserver*> observers{&diag, &output};
  if (bubbles) observers.push_back(&*bubbles);
  observers.insert(observers.end(), {&checkpoints, &progress, &governor});
  const RunResult r = run_until(sim, end, observers, &stop);
  progress.end();
  if (governor.changes() > 0)
    out << "run: other processes used the cores; the solver's threads followed the free ones "
        << governor.changes() << " times, ending at " << governor.threads() << "\n";
  const ExitCode code = report_end(c, r, sim, f.checkpoint, err);
  std::vector<std::string> movies;
  try {
    if (const auto stats = output.finish()) {
      report_output(*stats, r.wall_s, out);
      movies = stats->movies;
    }
    output.end_live(live_ending(r, sim.time()));
  } catch (const FileWriteError& e) {
    if (code != ExitCode::ok) return code;  // said already
    err << "error: " << e.what() << "; the run's checkpoint " << f.checkpoint << " is complete\n";
    return ExitCode::output_failed;
  }
  if (code != ExitCode::ok) return code;
  if (r.steps > 0)
    write_summary(c, r, resident_start_mib, out);
  else
    out << "run: already at t = " << sim.time() << " s >= end_time = " << c.end_time << " s\n";
  out << "run: wrote " << f.diagnostics << ", " << f.checkpoint << "\n";
  say_next_steps(f, movies, out);
  return ExitCode::ok;
}

}  // namespace

ExitCode run_command(const Case& c, RunStart start, std::ostream& out, std::ostream& err,
                     bool live) {
  const RunFiles f(c);
  if (const std::string problem = missing_movie_tool(c); !problem.empty()) throw BadInput(problem);
  if (live)
    if (const std::string why = live_refusal(c); !why.empty()) throw BadInput(why);
  const bool new_dir = !fs::exists(f.dir);
  const RunLock lock(c.run_dir);
  if (!lock.held())
    throw BadInput("run_dir = " + c.run_dir + " is " + lock.why_not() +
                   ": wait for that run to end, or choose another --run_dir");
  bool restart = false;
  std::optional<ModuleParameters> m;
  StartBed bed;
  try {  // refused or failed before the run: a run_dir made for it is removed, lock and all
    if (const auto done = settle_start(c, f, start, out, err)) return *done;  // --resume: settled
    restart = is_restart(start);
    if (!restart && fs::exists(c.pack_file)) refuse_another_packing(c);
    m.emplace(module_parameters(c));
    report_start(c, *m, out);
    bed = initial_bed(c, *m, restart, f.checkpoint, out, err);  // packs if need be
    prepare_run_dir(c, f, start, live);
  } catch (...) {
    if (new_dir) fs::remove_all(f.dir);
    throw;
  }
  return run_loop(c, f, *m, restart, live, std::move(bed), out, err);
}

CLI::App* RunCommand::add_to(CLI::App& app, Case& c) {
  CLI::App* run = add_case_command(
      app, "run",
      "Fluidize the packed bed to end_time. Packs it first if pack_file is absent; writes into "
      "run_dir the files listed below",
      c);
  run->footer(
      "What a run writes into run_dir (docs/outputs.md has every column):\n"
      "  case.toml              the case as run, every key\n"
      "  diagnostics.csv        pressure, bed height, solids fraction, energy, ... every "
      "diagnostics_interval\n"
      "  bubbles.csv            the bubble census, every bubble_interval\n"
      "  checkpoint.bbck        the state to continue from (--restart), every "
      "checkpoint_interval\n"
      "  summary.txt            wall time per simulated second and where it went, memory\n"
      "  particles.pvd, fields.pvd (and their folders)  the series for ParaView, every "
      "output_interval\n"
      "  open_in_paraview.py    opens the series: paraview --script=open_in_paraview.py\n"
      "  frames/SCENE_N.png     the frames of frame_scenes, every frame_interval\n"
      "  SCENE.mp4, .gif, .ogv  the movies of movie_formats\n"
      "  live.html, live_state.js  the live view (--live), refreshed at every frame\n"
      "  stopped.txt            why a guard stopped the run (only then)\n"
      "  .bubblebed.lock        held while the run runs\n"
      "Then: bubblebed analyze RUN_DIR (analysis.md, plots, report.html).");
  run->add_flag("--restart", restart_,
                "continue the run in run_dir from its checkpoint, with the case it was made with: "
                "only " + restart_changeable_keys() +
                    " may differ (any other difference is refused, naming the keys)");
  run->add_flag("--accept_changes", accept_changes_,
                "with --restart: let any key differ from the run's case; each difference is "
                "listed and takes effect (the run becomes another run from that time on)");
  run->add_flag("--overwrite", overwrite_, "replace a run already in run_dir");
  run->add_flag("--live", live_,
                "write live.html into run_dir: open it in a browser (from disk, no server) to "
                "watch the newest frame beside the bed height and the pressure at probe_height "
                "as the run goes on; it looks for a new frame every 2 s and says when the run "
                "has ended. Needs frames (frame_interval > 0)");
  run->add_flag("--resume", resume_,
                "continue the run in run_dir from its checkpoint if there is one (a run that a "
                "guard stopped is not run again: its message is said, exit 3), else start it "
                "(for sweeps and job lists, which can then be re-run)");
  return run;
}

ExitCode RunCommand::run(const Case& c, std::ostream& out, std::ostream& err) {
  if (restart_ && overwrite_) throw BadInput("--restart and --overwrite exclude each other");
  if (accept_changes_ && !restart_) throw BadInput("--accept_changes goes with --restart");
  if (resume_ && (restart_ || overwrite_))
    throw BadInput("--resume excludes --restart and --overwrite");
  const RunStart start = resume_           ? RunStart::Resume
                         : accept_changes_ ? RunStart::RestartWithChanges
                         : restart_        ? RunStart::Restart
                         : overwrite_      ? RunStart::Overwrite
                                           : RunStart::Fresh;
  return run_command(c, start, out, err, live_);
}

}  // namespace bubblebed
