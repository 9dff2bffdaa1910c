// `bubblebed stress`: the stability map (issue 13). Runs the case from its
// packed bed at every point of a grid, output off, N at a time with a
// wall-clock limit each (app/child_runs.hpp), into STRESS_DIR/runs/NAME,
// and names each outcome (app/run_outcome.hpp: finished, a guard, refused,
// or a defect: crash, hang, unexplained).
// A point with an outcome is not run again (re-running resumes a map).
// Writes STRESS_DIR/outcomes.csv and .md, stable_cfd_dt.md (the largest
// stable cfd_dt at each U) and map_SCHEME.png (U against lambda, a panel
// per cfd_dt).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/run_outcome.hpp"
#include "solver/config/case.hpp"

namespace bubblebed {

struct StressOptions {
  std::string stress_dir = "out/stress";
  std::string velocities = "0.3,0.6,0.9,1.5,2.0,3.0";  // m/s
  std::string lambdas = "0.5,0.8,1.12,1.5,2.0";        // -, decoupled only
  std::string cfd_dt_factors = "0.5,1,2,3";            // x the case's cfd_dt
  std::string dem_dt_factors = "0.5,1,max";            // x the case's dem_dt; max: t_c/10
  std::string schemes = "decoupled,coupled";
  double duration_s = 1.0;       // simulated, from the packed bed
  int jobs = 2;                  // runs at a time (one thread each)
  double wall_limit_s = 3600.0;  // per run: past it, a hang
  std::string program;           // the bubblebed binary (default: this one)
};

// One point of the grid.
struct StressPoint {
  std::string scheme;
  double velocity, lambda, cfd_dt, dem_dt;
  std::string name() const;
};

// The grid: for each scheme, U x lambda x cfd_dt at the case's dem_dt,
// and U x dem_dt at the case's cfd_dt (max: at the multiple of t_c/10 below
// it) and lambda (the coupled scheme has
// no lambda: its points take the case's). Throws std::invalid_argument
// naming the option of a bad list.
std::vector<StressPoint> stress_points(const Case& c, const StressOptions& o);

int stress_command(const Case& c, const StressOptions& o, std::ostream& out, std::ostream& err);

// The subcommand `stress` with the case options and o's.
CLI::App* add_stress_subcommand(CLI::App& app, Case& c, StressOptions& o);

}  // namespace bubblebed
