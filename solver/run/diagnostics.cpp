#include "solver/run/diagnostics.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "solver/measures/bed_height.hpp"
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
  row.bed_height_profile = bed_height_profile(s.grid(), s.coupling().grid_porosity().area_porosity());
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

const char* DiagnosticsFile::header() {
  return "t_s,solids_fraction_45mm,pressure_45mm_Pa,bed_height_top_m,bed_height_p99_m,"
         "bed_height_profile_m,kinetic_energy_J,max_overlap_dp,gas_mass_residual,"
         "gas_outer_iterations,imbalance_x_N,imbalance_y_N,particle_drag_y_N,gas_drag_y_N,"
         "bubble_area_m2,wall_dem_ms,wall_local_porosity_ms,wall_grid_porosity_ms,wall_gas_ms";
}

DiagnosticsFile::DiagnosticsFile(const std::string& path, bool append, double keep_until) {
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
  std::fprintf(file_, "%s\n", header());
  for (const auto& l : kept) std::fprintf(file_, "%s\n", l.c_str());
  std::fflush(file_);
}

DiagnosticsFile::~DiagnosticsFile() {
  if (file_) std::fclose(file_);
}

void DiagnosticsFile::write(const DiagnosticsRow& r) {
  std::fprintf(file_,
               "%.6f,%.6f,%.4f,%.6f,%.6f,%.6f,%.6e,%.5f,%.3e,%d,%.6e,%.6e,%.6e,%.6e,%.6e,"
               "%.4f,%.4f,%.4f,%.4f\n",
               r.time, r.solids_fraction_probe, r.pressure_probe, r.bed_height_top,
               r.bed_height_p99, r.bed_height_profile, r.kinetic_energy, r.max_overlap,
               r.gas_mass_residual, r.gas_outer_iterations, r.imbalance_x, r.imbalance_y,
               r.particle_drag_y, r.gas_drag_y, r.bubble_area, r.wall_ms.dem,
               r.wall_ms.local_porosity, r.wall_ms.grid_porosity, r.wall_ms.gas);
  std::fflush(file_);
}

}  // namespace bubblebed
