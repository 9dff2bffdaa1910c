#include "app/stress_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "app/case_options.hpp"
#include "app/child_runs.hpp"
#include "app/pack_command.hpp"
#include "app/stress_outputs.hpp"
#include "app/study_output.hpp"
#include "solver/config/case_fields.hpp"
#include "solver/config/derived.hpp"
#include "solver/coupling/coupling_scheme.hpp"
#include "solver/run/module_parameters.hpp"

namespace bubblebed {
namespace fs = std::filesystem;

std::string StressPoint::name() const {
  char s[160];
  std::snprintf(s, sizeof s, "%s_U%g_lambda%g_cfd%g_dem%.4g", scheme.c_str(), velocity, lambda,
                cfd_dt, dem_dt);
  return s;
}

namespace {

// "0.5,1,max": factors of the case's dem_dt; max: the largest it allows,
// t_c / 10 (the validation's limit), as the substep itself: at the cfd_dt
// that is the largest multiple of it not above the case's (at the case's
// cfd_dt the substep is cfd_dt / ceil(cfd_dt / dem_dt), below the limit).
struct DemStep {
  double dem_dt, cfd_dt;
};
std::vector<DemStep> dem_steps(const Case& c, const std::string& list) {
  std::vector<DemStep> v;
  std::stringstream words(list);
  const Derived d = derive(c);
  const double largest = std::min(d.contact_time_pair, d.contact_time_wall) / 10.0;
  const double multiple = std::floor(c.cfd_dt / largest);  // 0: cfd_dt < t_c/10
  for (std::string w; std::getline(words, w, ',');)
    v.push_back(w != "max" ? DemStep{c.dem_dt * parse_numbers("--dem_dt_factors", w).at(0), c.cfd_dt}
                : multiple >= 1.0 ? DemStep{largest, multiple * largest}
                                  : DemStep{c.cfd_dt, c.cfd_dt});  // one substep
  if (v.empty()) throw std::invalid_argument("--dem_dt_factors is empty");
  return v;
}

// Names of the coupling-scheme table (coupling_scheme.hpp), comma-separated.
std::vector<std::string> scheme_names(const std::string& list) {
  std::vector<std::string> v;
  std::stringstream words(list);
  for (std::string w; std::getline(words, w, ',');) {
    if (!find_name(kCouplingSchemes, w))
      throw std::invalid_argument(unknown_name_message(kCouplingSchemes, "--schemes", w));
    v.push_back(w);
  }
  return v;
}

}  // namespace

std::vector<StressPoint> stress_points(const Case& c, const StressOptions& o) {
  const auto us = parse_numbers("--velocities", o.velocities);
  const auto lambdas = parse_numbers("--lambdas", o.lambdas);
  const auto factors = parse_numbers("--cfd_dt_factors", o.cfd_dt_factors);
  const auto dems = dem_steps(c, o.dem_dt_factors);
  std::vector<StressPoint> points;
  const auto add = [&](const StressPoint& p) {
    for (const StressPoint& q : points)
      if (q.name() == p.name()) return;
    points.push_back(p);
  };
  for (const std::string& scheme : scheme_names(o.schemes)) {
    const std::vector<double> ls =
        scheme == "decoupled" ? lambdas : std::vector<double>{c.kernel_lambda};
    for (double f : factors)
      for (double l : ls)
        for (double u : us) add({scheme, u, l, f * c.cfd_dt, c.dem_dt});
    for (const DemStep& dem : dems)
      for (double u : us) add({scheme, u, c.kernel_lambda, dem.cfd_dt, dem.dem_dt});
  }
  return points;
}

int stress_command(const Case& c, const StressOptions& o, std::ostream& out, std::ostream& err) {
  std::vector<StressPoint> points;
  try {
    points = stress_points(c, o);
  } catch (const std::invalid_argument& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  }
  if (o.jobs < 1 || !(o.duration_s > 0.0) || !(o.wall_limit_s > 0.0)) {
    err << "error: --jobs must be >= 1, --duration and --wall_limit > 0\n";
    return 2;
  }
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
    write_text(run / "case_given.toml", to_toml(c));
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
    if (r.exit_code == 130) return;  // interrupted: run again next time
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

CLI::App* add_stress_subcommand(CLI::App& app, Case& c, StressOptions& o) {
  CLI::App* s = app.add_subcommand(
      "stress", "the stability map: the case from its packed bed at a grid of inlet velocity, "
                "lambda, cfd_dt, dem_dt and scheme, output off, N at a time; each outcome named "
                "(finished, a guard, or a defect); tables and maps in --stress_dir");
  add_case_options(*s, c);
  s->fallthrough();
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
      ->check(CLI::PositiveNumber);
  s->add_option("--jobs", o.jobs, "runs at a time, one thread each [-]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  s->add_option("--wall_limit", o.wall_limit_s, "wall time per run past which it is a hang [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return s;
}

}  // namespace bubblebed
