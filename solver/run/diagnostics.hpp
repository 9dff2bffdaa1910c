// The diagnostics of a run (issue 4, MODEL.md section 6), one row per
// sample: the measured signals, the health of the numerics and the cost.
// Written as CSV (columns named with their units), flushed after every row
// so that an interrupted run keeps what it measured.
#pragma once

#include <cstdio>
#include <string>

#include "solver/run/simulation.hpp"

namespace bubblebed {

struct DiagnosticsRow {
  double time;                    // s
  double solids_fraction_probe;   // -, 1 - eps_g averaged over the line at probe_height
  double pressure_probe;          // Pa, averaged over the same line
  double bed_height_top;          // m, highest particle top
  double bed_height_p99;          // m, 99th percentile of the particle tops (the default measure)
  double bed_height_profile;      // m, surface of the solids profile (probes.hpp)
  double kinetic_energy;          // J
  double max_overlap;             // d_p
  double gas_mass_residual;       // -
  int gas_outer_iterations;       // -
  double imbalance_x, imbalance_y;       // N, particle drag - gas source
  double particle_drag_y, gas_drag_y;    // N
  double bubble_area;             // m^2 of cells with eps_g > bubble_porosity below the bed top
  StepTimes wall_ms;              // ms per step, mean since the last row
};

DiagnosticsRow measure(const Simulation& s, const StepTimes& mean_ms);

class DiagnosticsFile {
 public:
  // Opens path; append = true keeps the rows with t <= keep_until (a restart).
  DiagnosticsFile(const std::string& path, bool append, double keep_until);
  ~DiagnosticsFile();
  DiagnosticsFile(const DiagnosticsFile&) = delete;
  DiagnosticsFile& operator=(const DiagnosticsFile&) = delete;
  void write(const DiagnosticsRow& r);
  static const char* header();

 private:
  std::FILE* file_ = nullptr;
};

}  // namespace bubblebed
