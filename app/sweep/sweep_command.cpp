#include "app/sweep/sweep_command.hpp"

#include <CLI/CLI.hpp>

#include <omp.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "analysis/text_format.hpp"
#include "app/case/case_options.hpp"
#include "app/command/positive_option.hpp"
#include "app/jobs/child_runs.hpp"
#include "app/jobs/run_outcome.hpp"
#include "app/run/pack_command.hpp"
#include "app/run/restart_case.hpp"
#include "app/run/run_command.hpp"
#include "app/run/run_snapshot.hpp"
#include "app/sweep/sweep_points.hpp"
#include "solver/config/case_keys.hpp"
#include "solver/run/checkpoint.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/util/durable_file.hpp"

namespace bubblebed {
namespace fs = std::filesystem;
namespace {

// Points that differ only in keys that keep the packing (the key table's
// Packing::keeps) share one packed bed; every other key makes its own.
bool changes_packing(const std::string& key) {
  const CaseKey* k = find_case_key(key);
  return !k || k->packing != Packing::keeps;
}

struct PlannedRun {
  SweepPoint point;
  Case c;
  fs::path case_file, run_dir;
};

// The base case with the point's values, read as their options (the same
// validators as the command line), then validated.
Case point_case(const Case& base, const SweepPoint& p) {
  Case c = base;
  apply_case_options(c, p.values, "sweep point " + p.name());
  try {
    c.validate();
    output_options(c);  // render's names: output_fields, frame_scenes, frame_colour
  } catch (const BadInput& e) {
    throw SweepError("sweep point " + p.name() + ": " + e.what());
  }
  return c;
}

std::vector<PlannedRun> plan(const Case& base, const SweepOptions& o, const fs::path& dir) {
  std::vector<SweepAxis> axes;
  for (const std::string& s : o.sweeps) axes.push_back(parse_sweep_axis(s));
  std::vector<PlannedRun> runs;
  for (const SweepPoint& p : sweep_points(axes)) {
    std::string pack = "packed";
    for (const auto& [key, value] : p.values)
      if (changes_packing(key)) pack += "__" + SweepPoint{{{key, value}}}.name();
    PlannedRun r{p, point_case(base, p), dir / "cases" / (p.name() + ".toml"),
                 dir / "runs" / p.name()};
    r.c.run_dir = r.run_dir.string();
    r.c.pack_file = (dir / (pack + ".bbck")).string();
    runs.push_back(r);
  }
  return runs;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::vector<std::string> run_argv(const std::string& program, const PlannedRun& r, int threads) {
  return {program, "run", "--resume", "--case", r.case_file.string(), "--threads",
          std::to_string(threads)};
}

void write_job_files(const SweepOptions& o, const fs::path& dir,
                     const std::vector<PlannedRun>& runs, const std::string& program, int threads,
                     SweepEngine engine, std::ostream& out) {
  std::string jobs;
  for (const PlannedRun& r : runs) {
    for (const std::string& a : run_argv(program, r, threads)) jobs += quoted(a) + " ";
    jobs += ">> " + quoted((r.run_dir / "log.txt").string()) + " 2>&1\n";
  }
  write_text((dir / "jobs.txt").string(), jobs);
  if (engine == SweepEngine::Parallel) {
    out << "sweep: wrote " << (dir / "jobs.txt").string() << " (" << runs.size()
        << " runs); run them with\n  parallel -j " << o.jobs << " --joblog "
        << quoted((dir / "parallel.log").string()) << " :::: "
        << quoted((dir / "jobs.txt").string()) << "\n";
    return;
  }
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# bubblebed sweep of " << runs.size() << " runs: sbatch " << (dir / "sweep.sbatch").string()
    << "\n# task ID runs line ID + 1 of jobs.txt (a finished run is skipped, an\n"
    << "# interrupted one resumes from its checkpoint: submit the array again)\n"
    << "#SBATCH --job-name=bubblebed-sweep\n"
    << "#SBATCH --array=0-" << runs.size() - 1 << "%" << o.jobs << "\n"
    << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" << threads << "\n"
    << "#SBATCH --output=\"" << (dir / "slurm-%A_%a.out").string() << "\"\n"
    << "set -euo pipefail\n"
    << "line=\"$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << quoted((dir / "jobs.txt").string())
    << ")\"\n"
    << "[ -n \"$line\" ] || { echo \"no job $SLURM_ARRAY_TASK_ID\" >&2; exit 2; }\n"
    << "exec bash -c \"$line\"\n";
  write_text((dir / "sweep.sbatch").string(), s.str());
  out << "sweep: wrote " << (dir / "sweep.sbatch").string() << " (an array of " << runs.size()
      << " tasks, " << o.jobs << " at a time) and jobs.txt; submit with\n  sbatch "
      << quoted((dir / "sweep.sbatch").string()) << "\n";
}

// SWEEP_DIR/points.csv: the name and the swept values of every point.
void write_points(const fs::path& dir, const std::vector<PlannedRun>& runs) {
  std::string csv = "name";
  for (const auto& [key, value] : runs.front().point.values) csv += "," + key;
  csv += "\n";
  for (const PlannedRun& r : runs) {
    csv += r.point.name();
    for (const auto& [key, value] : r.point.values) csv += "," + value;
    csv += "\n";
  }
  write_text((dir / "points.csv").string(), csv);
}

std::string read_all(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A run that needs no running: finished (its checkpoint at end_time) or
// stopped by a guard; its outcome as recorded, or as inferred.
bool already_ended(const PlannedRun& r, RunOutcome& s) {
  const fs::path cp = r.run_dir / "checkpoint.bbck";
  const bool stopped = fs::exists(r.run_dir / kStoppedFile);
  bool finished = false;
  try {
    finished = !stopped && fs::exists(cp) &&
               read_checkpoint_info(cp.string()).header.time >= r.c.end_time - 0.5 * r.c.cfd_dt;
  } catch (const std::exception&) {
    return false;  // a damaged checkpoint: the run says so
  }
  if (!stopped && !finished) return false;
  if (!read_outcome(r.run_dir / "outcome.csv", s)) s.kind = stopped ? "stopped" : "finished";
  return true;
}

void write_sweep_tables(const fs::path& dir, const std::vector<PlannedRun>& runs,
                        const std::vector<RunOutcome>& outcomes) {
  std::string csv = "name,outcome,time_s,wall_s,detail\n",
              md = "| run | outcome | t [s] | wall [s] | detail |\n| --- | --- | --- | --- | --- |\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RunOutcome& s = outcomes[k];
    std::string detail = s.detail;
    std::replace(detail.begin(), detail.end(), ',', ';');
    csv += runs[k].point.name() + "," + s.kind + "," + format("%g", s.time_s) + "," +
           format("%.1f", s.wall_s) + "," + detail + "\n";
    md += "| " + runs[k].point.name() + " | " + s.kind + " | " +
          (s.time_s >= 0 ? format("%g", s.time_s) : "") + " | " + format("%.0f", s.wall_s) +
          " | " + s.detail + " |\n";
  }
  write_text((dir / "sweep.csv").string(), csv);
  write_text((dir / "sweep.md").string(), md);
}

// The local engine: N at a time (a run that ended before is not started
// again); returns interrupted, defect, output_failed (a run could not write),
// bad_input (a run refused), else ok (runs a guard stopped or that failed
// with a reason included).
ExitCode run_here(const SweepOptions& o, const fs::path& dir, const std::vector<PlannedRun>& runs,
             const std::string& program, int threads, std::ostream& out) {
  std::vector<RunOutcome> outcomes(runs.size());
  std::vector<ChildJob> jobs;
  std::vector<std::size_t> job_run;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (already_ended(runs[k], outcomes[k])) {
      out << "sweep: " << runs[k].point.name() << ": " << outcomes[k].kind
          << (outcomes[k].detail.empty() ? "" : ": " + outcomes[k].detail)
          << " (ended before: not run again)\n";
      continue;
    }
    jobs.push_back({run_argv(program, runs[k], threads), (runs[k].run_dir / "log.txt").string(), true});
    job_run.push_back(k);
  }
  out << "sweep: " << runs.size() << " runs, " << jobs.size() << " to run, " << o.jobs
      << " at a time, " << threads << " thread(s) each, into " << (dir / "runs").string()
      << std::endl;
  std::size_t done = 0;
  int defects = 0, interrupted = 0, refused = 0, unwritten = 0;
  run_children(jobs, o.jobs, o.wall_limit_s, [&](std::size_t j, const ChildResult& res) {
    const PlannedRun& r = runs[job_run[j]];
    RunOutcome& s = outcomes[job_run[j]];
    s = classify_outcome(res.exit_code, res.signal, res.timed_out, read_all(r.run_dir / "log.txt"));
    s.wall_s = res.wall_s;
    if (exit_code_of(res.exit_code) == ExitCode::interrupted) {
      s.kind = "interrupted";
      s.detail = "resumes from its checkpoint next time";
    }
    if (s.kind == "finished") run_extremes(r.run_dir / "diagnostics.csv", s);
    write_outcome(r.run_dir / "outcome.csv", s);
    defects += is_defect(s);
    interrupted += s.kind == "interrupted";
    refused += s.kind == "refused";
    unwritten += s.kind == "output_failed";
    out << "sweep: " << ++done << "/" << jobs.size() << " " << r.point.name() << ": " << s.kind
        << (s.kind == "finished" || s.detail.empty() ? "" : ": " + s.detail) << " ("
        << format("%.0f", res.wall_s) << " s wall)" << std::endl;
  });
  write_sweep_tables(dir, runs, outcomes);
  out << "sweep: wrote " << (dir / "sweep.md").string() << " and sweep.csv\n";
  if (interrupted > 0) return ExitCode::interrupted;
  if (defects > 0) return ExitCode::defect;
  if (unwritten > 0) return ExitCode::output_failed;
  return refused > 0 ? ExitCode::bad_input : ExitCode::ok;
}

// The case a run or a packed bed of this directory was made with ("" if none).
std::string case_in_place(const fs::path& run_dir, const fs::path& pack) {
  if (pack.empty()) return read_all(run_dir / "case.toml");
  try {
    return fs::exists(pack) ? read_checkpoint_info(pack.string()).case_toml : "";
  } catch (const std::exception&) {
    return "";  // damaged, or version 3 without its case: load_or_pack says so
  }
}

// Refuses a sweep directory that holds runs or packed beds made with
// another case than the points' (the base case changed since), naming the
// keys.
void refuse_another_case_in_place(const std::vector<PlannedRun>& runs) {
  std::string found;
  std::set<std::string> packs_seen;
  const auto say = [&](const std::string& what, const std::vector<RestartDifference>& diffs) {
    for (const RestartDifference& d : diffs)
      if (!d.takes_effect)
        found += "\n  " + what + ": " + d.key + " = " + d.given_value + " now, " + d.run_value +
                 " in it";
  };
  for (const PlannedRun& r : runs) {
    const std::string run_case = case_in_place(r.run_dir, {});
    if (!run_case.empty()) say(r.point.name(), restart_differences(run_case, r.c));
    const std::string pack_case = case_in_place({}, r.c.pack_file);
    if (packs_seen.insert(r.c.pack_file).second && !pack_case.empty())
      for (const Packing kind : {Packing::changes, Packing::numerics})
        say(fs::path(r.c.pack_file).filename().string(), packing_differences(pack_case, r.c, kind));
  }
  if (!found.empty())
    throw BadInput("the sweep directory holds runs or packed beds of another case (the base case "
                   "changed since): choose another --sweep_dir, or remove them" + found);
}

}  // namespace

ExitCode sweep_command(const Case& c, const SweepOptions& o, std::ostream& out,
                       std::ostream& err) {
  const fs::path dir = fs::absolute(o.sweep_dir);
  if (o.sweeps.empty())
    throw BadInput("sweep: no axis: give --sweep KEY=VALUES (repeat it for more axes), or the "
                   "case file's [sweep] table: sweep = [\"KEY=VALUES\", ...]");
  const SweepEngine engine = from_name(kSweepEngines, "--engine", o.engine);
  const std::vector<PlannedRun> runs = plan(c, o, dir);
  // here: the cores split between the runs; a cluster's task: one thread
  // unless --threads says otherwise
  const int threads = c.threads > 0                ? c.threads
                      : engine == SweepEngine::Slurm ? 1
                                                     : std::max(1, omp_get_num_procs() / o.jobs);
  refuse_another_case_in_place(runs);
  std::set<std::string> packed;
  fs::create_directories(dir / "cases");
  for (const PlannedRun& r : runs) {
    fs::create_directories(r.run_dir);
    write_text(r.case_file.string(), case_file_text(r.c));
    if (!packed.insert(r.c.pack_file).second) continue;  // the packed bed, made once, shared
    const ModuleParameters m = module_parameters(r.c);
    Particles p;
    Dem dem(m.dem, static_cast<std::size_t>(r.c.particle_count));
    load_or_pack(r.c, m, p, dem, out, err);
  }
  write_points(dir, runs);
  const std::string program =
      o.program.empty() ? fs::read_symlink("/proc/self/exe").string() : o.program;
  if (engine != SweepEngine::Local) {
    write_job_files(o, dir, runs, program, threads, engine, out);
    return ExitCode::ok;
  }
  return run_here(o, dir, runs, program, threads, out);
}

CLI::App* SweepCommand::add_to(CLI::App& app, Case& c) {
  SweepOptions& o = options_;
  CLI::App* s = add_case_command(
      app, "sweep",
      "Runs of the case over lists and ranges of its keys. --sweep KEY=VALUES, repeated, or the "
      "[sweep] table of the case file; one run directory per point under --sweep_dir; re-running "
      "skips finished runs and resumes interrupted ones; here N at a time, or as a GNU parallel "
      "job list or a Slurm array job",
      c);
  s->add_option("--sweep_dir", o.sweep_dir, "output directory [path]")->capture_default_str();
  s->add_option("--sweep", o.sweeps,
                "KEY=VALUES, an axis: a list (kernel_lambda=0.8,1.12,1.5) or a range "
                "FIRST:LAST:STEP (inlet_velocity=0.5:1.5:0.1); repeat for more axes, the points "
                "are every combination; or the case file's [sweep] table (sweep = [...])");
  s->add_option("--jobs", o.jobs, "runs at a time (threads split between them) [-]")
      ->capture_default_str()
      ->check(kPositive);
  s->add_option("--engine", o.engine, "where the runs go: " + names_of(kSweepEngines))
      ->capture_default_str();
  s->add_option("--wall_limit", o.wall_limit_s,
                "local engine: wall time per run past which it is killed (a hang) [s]")
      ->capture_default_str()
      ->check(kPositive);
  return s;
}

ExitCode SweepCommand::run(const Case& c, std::ostream& out, std::ostream& err) {
  return sweep_command(c, options_, out, err);
}

}  // namespace bubblebed
