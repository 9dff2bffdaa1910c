// The diagnostics of a run (issue 4, MODEL.md section 6), one row per
// sample: the measured signals, the health of the numerics and the cost.
// Written as CSV, flushed after every row so that an interrupted run keeps
// what it measured. The columns are one table (diagnostics_columns():
// name with unit, format, value); the probe's columns are named after its
// height (solids_fraction_45mm, pressure_45mm_Pa), and `bubblebed analyze`
// finds them by the same names.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "solver/run/run_driver.hpp"
#include "solver/run/simulation.hpp"

namespace bubblebed {

struct DiagnosticsRow {
  double time;                    // s
  double solids_fraction_probe;   // -, 1 - eps_g averaged over the line at probe_height
  double pressure_probe;          // Pa, averaged over the same line
  double bed_height_top;          // m, highest particle top
  double bed_height_p99;          // m, 99th percentile of the particle tops (the default measure)
  double bed_height_profile;      // m, surface of the solids profile (measures/bed_height.hpp)
  double kinetic_energy;          // J
  double max_overlap;             // d_p
  double gas_mass_residual;       // -
  double gas_outer_iterations;    // -
  double imbalance_x, imbalance_y;       // N, particle drag - gas source
  double particle_drag_y, gas_drag_y;    // N
  double bubble_area;             // m^2 of cells with eps_g > bubble_porosity below the bed top
  StepTimes wall_ms;              // ms per step, mean since the last row
};

DiagnosticsRow measure(const Simulation& s, const StepTimes& mean_ms);

struct DiagnosticsColumn {
  const char* key;    // stable, the field of DiagnosticsRow ("pressure_probe")
  std::string name;   // header, with its unit ("pressure_45mm_Pa")
  const char* format; // printf format of the value
  double (*value)(const DiagnosticsRow&);
};

// "45mm" for a probe at 0.045 m: the tag of the probe's columns.
std::string probe_tag(double probe_height);
// The columns, in file order, for a probe at `probe_height` [m].
std::vector<DiagnosticsColumn> diagnostics_columns(double probe_height);
// The header name of the column `key` (throws std::invalid_argument on an
// unknown key).
std::string diagnostics_column_name(const std::string& key, double probe_height);

class DiagnosticsFile {
 public:
  // Opens path; append = true keeps the rows with t <= keep_until (a restart).
  DiagnosticsFile(const std::string& path, double probe_height, bool append, double keep_until);
  ~DiagnosticsFile();
  DiagnosticsFile(const DiagnosticsFile&) = delete;
  DiagnosticsFile& operator=(const DiagnosticsFile&) = delete;
  void write(const DiagnosticsRow& r);

 private:
  std::FILE* file_ = nullptr;
  std::vector<DiagnosticsColumn> columns_;
};

// The rows of a run, every `every` steps (diagnostics_interval), the wall
// times the mean of the steps since the last row. A fresh run writes the
// row of its state at start now; a restart keeps the file's rows up to its
// time.
class DiagnosticsRecorder : public RunObserver {
 public:
  DiagnosticsRecorder(const std::string& path, const Simulation& sim, long every, bool restart);
  void after_step(const Simulation& sim) override;

 private:
  DiagnosticsFile file_;
  long every_;
  StepTimes since_;
  long in_sample_ = 0;
};

}  // namespace bubblebed
