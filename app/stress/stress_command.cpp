#include "app/stress/stress_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "analysis/text_format.hpp"
#include "app/case/case_options.hpp"
#include "app/command/positive_option.hpp"
#include "app/jobs/child_runs.hpp"
#include "app/jobs/run_outcome.hpp"
#include "app/run/pack_command.hpp"
#include "app/stress/stress_outputs.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/util/durable_file.hpp"

namespace bubblebed {
namespace fs = std::filesystem;

ExitCode stress_command(const Case& c, const StressOptions& o, std::ostream& out,
                        std::ostream& err) {
  const std::vector<StressPoint> points = stress_points(c, o);
  if (o.jobs < 1 || !(o.duration_s > 0.0) || !(o.wall_limit_s > 0.0))
    throw BadInput("--jobs must be >= 1, --duration and --wall_limit > 0");
  const fs::path dir(o.stress_dir);
  fs::create_directories(dir / "runs");
  {  // the packed bed, made once and shared
    const ModuleParameters m = module_parameters(c);
    Particles p;
    Dem dem(m.dem, static_cast<std::size_t>(c.particle_count));
    load_or_pack(c, m, p, dem, out, err);
  }
  const std::string program =
      o.program.empty() ? fs::read_symlink("/proc/self/exe").string() : o.program;
  std::vector<ChildJob> jobs;
  std::vector<std::size_t> job_point;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const StressPoint& p = points[k];
    const fs::path run = dir / "runs" / p.name();
    if (fs::exists(run / "outcome.csv")) continue;
    fs::create_directories(run);
    char num[5][32];
    std::snprintf(num[0], 32, "%.17g", p.velocity);
    std::snprintf(num[1], 32, "%.17g", p.lambda);
    std::snprintf(num[2], 32, "%.17g", p.cfd_dt);
    std::snprintf(num[3], 32, "%.17g", p.dem_dt);
    std::snprintf(num[4], 32, "%.17g", o.duration_s);
    jobs.push_back({{program, "run", (run / "case_given.toml").string(), "--run_dir",
                     (run / "run").string(), "--overwrite", "--coupling", p.scheme,
                     "--inlet_velocity", num[0], "--kernel_lambda", num[1], "--cfd_dt", num[2],
                     "--dem_dt", num[3], "--end_time", num[4], "--checkpoint_interval", num[4],
                     "--output_interval", "0", "--frame_interval", "0", "--threads", "1"},
                    (run / "log.txt").string()});
    write_text((run / "case_given.toml").string(), case_file_text(c));
    job_point.push_back(k);
  }
  out << "stress: " << points.size() << " points, " << jobs.size() << " to run, " << o.jobs
      << " at a time (" << o.duration_s << " s each, wall limit " << o.wall_limit_s << " s)\n";
  std::size_t finished = 0;
  run_children(jobs, o.jobs, o.wall_limit_s, [&](std::size_t j, const ChildResult& r) {
    const StressPoint& p = points[job_point[j]];
    const fs::path run = dir / "runs" / p.name();
    std::ifstream in(run / "log.txt");
    const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (exit_code_of(r.exit_code) == ExitCode::interrupted) return;  // run again next time
    RunOutcome s = classify_outcome(r.exit_code, r.signal, r.timed_out, log);
    s.wall_s = r.wall_s;
    if (s.kind == "finished") run_extremes(run / "run" / "diagnostics.csv", s);
    write_outcome(run / "outcome.csv", s);
    out << "stress: " << ++finished << "/" << jobs.size() << " " << p.name() << ": " << s.kind
        << (s.time_s >= 0 ? " at t = " + format("%.4g", s.time_s) + " s" : "") << " ("
        << format("%.0f", r.wall_s) << " s wall)" << std::endl;
  });
  return write_stress_outputs(c, o, points, out, err);
}

CLI::App* StressCommand::add_to(CLI::App& app, Case& c) {
  StressOptions& o = options_;
  CLI::App* s = add_case_command(
      app, "stress",
      "The stability map over inlet velocity, lambda, time steps and scheme. The case from its "
      "packed bed at each point of the grid, output off, N at a time; each outcome named "
      "(finished, a guard, or a defect); tables and maps in --stress_dir",
      c);
  s->add_option("--stress_dir", o.stress_dir, "output directory [path]")->capture_default_str();
  s->add_option("--velocities", o.velocities, "inlet velocities [m/s]")->capture_default_str();
  s->add_option("--lambdas", o.lambdas, "kernel multipliers (decoupled scheme) [-]")
      ->capture_default_str();
  s->add_option("--cfd_dt_factors", o.cfd_dt_factors, "cfd_dt as multiples of the case's")
      ->capture_default_str();
  s->add_option("--dem_dt_factors", o.dem_dt_factors,
                "dem_dt as multiples of the case's, max: t_c/10 as the substep (at the largest multiple of it not above the case's cfd_dt)")
      ->capture_default_str();
  s->add_option("--schemes", o.schemes, "decoupled, coupled, or both")->capture_default_str();
  s->add_option("--duration", o.duration_s, "simulated time of each run [s]")
      ->capture_default_str()
      ->check(kPositive);
  s->add_option("--jobs", o.jobs, "runs at a time, one thread each [-]")
      ->capture_default_str()
      ->check(kPositive);
  s->add_option("--wall_limit", o.wall_limit_s, "wall time per run past which it is a hang [s]")
      ->capture_default_str()
      ->check(kPositive);
  return s;
}

ExitCode StressCommand::run(const Case& c, std::ostream& out, std::ostream& err) {
  return stress_command(c, options_, out, err);
}

}  // namespace bubblebed
