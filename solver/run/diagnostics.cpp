#include "solver/run/diagnostics.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "solver/measures/bed_height.hpp"
#include "solver/measures/bubble_area.hpp"
#include "solver/measures/probes.hpp"

namespace bubblebed {

DiagnosticsRow measure(const Simulation& s, const StepTimes& mean_ms) {
  const Case& c = s.case_parameters();
  const Particles& p = s.particles();
  const double r = 0.5 * c.particle_diameter;
  const CellField& eps = s.coupling().porosity();
  DiagnosticsRow row{};
  row.time = s.time();
  const LineAverage line = line_average(s.grid(), eps, s.gas().p(), c.probe_height);
  row.solids_fraction_probe = line.solids_fraction;
  row.pressure_probe = line.pressure;
  row.bed_height_top = bed_height_top(p, r);
  row.bed_height_p99 = bed_height_percentile(p, r, 0.99);
  row.bed_height_profile =
      bed_height_profile(s.grid(), s.coupling().grid_porosity().area_porosity());
  row.kinetic_energy = s.dem().kinetic_energy(p);
  row.max_overlap = s.dem().max_overlap(p) / c.particle_diameter;
  row.gas_mass_residual = s.gas_report().mass_residual;
  row.gas_outer_iterations = s.gas_report().outer_iterations;
  const MomentumExchange& e = s.coupling().exchange();
  row.imbalance_x = e.imbalance_x();
  row.imbalance_y = e.imbalance_y();
  row.particle_drag_y = e.particle_drag_y;
  row.gas_drag_y = e.gas_source_y;
  row.bubble_area = bubble_area(s.grid(), eps, c.bubble_porosity, row.bed_height_p99);
  row.wall_ms = mean_ms;
  return row;
}

std::string probe_tag(double probe_height) {
  char tag[32];
  std::snprintf(tag, sizeof tag, "%gmm", 1e3 * probe_height);
  return tag;
}

std::vector<DiagnosticsColumn> diagnostics_columns(double probe_height) {
  using R = const DiagnosticsRow&;
  const std::string probe = probe_tag(probe_height);
  return {
      {"time", "t_s", "%.6f", [](R r) { return r.time; }},
      {"solids_fraction_probe", "solids_fraction_" + probe, "%.6f",
       [](R r) { return r.solids_fraction_probe; }},
      {"pressure_probe", "pressure_" + probe + "_Pa", "%.4f", [](R r) { return r.pressure_probe; }},
      {"bed_height_top", "bed_height_top_m", "%.6f", [](R r) { return r.bed_height_top; }},
      {"bed_height_p99", "bed_height_p99_m", "%.6f", [](R r) { return r.bed_height_p99; }},
      {"bed_height_profile", "bed_height_profile_m", "%.6f",
       [](R r) { return r.bed_height_profile; }},
      {"kinetic_energy", "kinetic_energy_J", "%.6e", [](R r) { return r.kinetic_energy; }},
      {"max_overlap", "max_overlap_dp", "%.5f", [](R r) { return r.max_overlap; }},
      {"gas_mass_residual", "gas_mass_residual", "%.3e", [](R r) { return r.gas_mass_residual; }},
      {"gas_outer_iterations", "gas_outer_iterations", "%.0f",
       [](R r) { return r.gas_outer_iterations; }},
      {"imbalance_x", "imbalance_x_N", "%.6e", [](R r) { return r.imbalance_x; }},
      {"imbalance_y", "imbalance_y_N", "%.6e", [](R r) { return r.imbalance_y; }},
      {"particle_drag_y", "particle_drag_y_N", "%.6e", [](R r) { return r.particle_drag_y; }},
      {"gas_drag_y", "gas_drag_y_N", "%.6e", [](R r) { return r.gas_drag_y; }},
      {"bubble_area", "bubble_area_m2", "%.6e", [](R r) { return r.bubble_area; }},
      {"wall_dem", "wall_dem_ms", "%.4f", [](R r) { return r.wall_ms.dem; }},
      {"wall_local_porosity", "wall_local_porosity_ms", "%.4f",
       [](R r) { return r.wall_ms.local_porosity; }},
      {"wall_grid_porosity", "wall_grid_porosity_ms", "%.4f",
       [](R r) { return r.wall_ms.grid_porosity; }},
      {"wall_gas", "wall_gas_ms", "%.4f", [](R r) { return r.wall_ms.gas; }},
  };
}

std::string diagnostics_column_name(const std::string& key, double probe_height) {
  for (const DiagnosticsColumn& c : diagnostics_columns(probe_height))
    if (key == c.key) return c.name;
  throw std::invalid_argument("diagnostics: no column " + key);
}

DiagnosticsFile::DiagnosticsFile(const std::string& path, double probe_height, bool append,
                                 double keep_until)
    : columns_(diagnostics_columns(probe_height)) {
  std::vector<std::string> kept;
  if (append) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line))
      if (!line.empty() && std::stod(line) <= keep_until * (1.0 + 1e-12)) kept.push_back(line);
  }
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot write " + path);
  for (std::size_t k = 0; k < columns_.size(); ++k)
    std::fprintf(file_, "%s%s", k ? "," : "", columns_[k].name.c_str());
  std::fprintf(file_, "\n");
  for (const auto& l : kept) std::fprintf(file_, "%s\n", l.c_str());
  std::fflush(file_);
}

DiagnosticsFile::~DiagnosticsFile() {
  if (file_) std::fclose(file_);
}

void DiagnosticsFile::write(const DiagnosticsRow& r) {
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    if (k) std::fputc(',', file_);
    std::fprintf(file_, columns_[k].format, columns_[k].value(r));
  }
  std::fputc('\n', file_);
  std::fflush(file_);
}

DiagnosticsRecorder::DiagnosticsRecorder(const std::string& path, const Simulation& sim,
                                         long every, bool restart)
    : file_(path, sim.case_parameters().probe_height, restart, sim.time()), every_(every) {
  if (!restart) file_.write(measure(sim, {}));
}

void DiagnosticsRecorder::after_step(const Simulation& sim) {
  since_ += sim.step_times();
  ++in_sample_;
  if (sim.steps() % every_ != 0) return;
  file_.write(measure(sim, since_.scaled(1e3 / in_sample_)));
  since_ = {};
  in_sample_ = 0;
}

}  // namespace bubblebed
