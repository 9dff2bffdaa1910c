#include "solver/run/diagnostics.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "solver/measures/bed_height.hpp"
#include "solver/util/durable_file.hpp"
#include "solver/measures/bubbles.hpp"
#include "solver/measures/circulation.hpp"
#include "solver/measures/gas_flux.hpp"
#include "solver/measures/probes.hpp"
#include "solver/run/fluidization_curve.hpp"

namespace bubblebed {

void measure_step(const Simulation& s, const MeasureParameters& c, DiagnosticsRow& row) {
  const Grid& g = s.grid();
  const CellField& eps = s.coupling().porosity();
  const LineAverage line = line_average(g, eps, s.gas().p(), c.probe_height);
  row.solids_fraction_probe = line.solids_fraction;
  row.pressure_probe = line.pressure;
  row.pressure_wall = wall_pressure(g, s.gas().p(), c.probe_height);
  row.plenum_pressure = s.gas().plenum_pressure();
  row.inlet_velocity = s.gas().distributor_velocity();
  row.bed_pressure_drop = bed_pressure_drop(s);
  row.bubble_chord_probe = bubble_chord_fraction(g, eps, c.probe_height, c.bubble_porosity);
  const GasFluxByRegion flux = gas_flux_by_region(g, eps, s.gas().v(), c.probe_height,
                                                  c.emulsion_porosity, c.bubble_porosity);
  row.flux_emulsion = flux.emulsion;
  row.flux_intermediate = flux.intermediate;
  row.flux_bubble = flux.bubble;
  row.gas_mass_residual = s.gas_report().mass_residual;
  row.gas_outer_iterations = s.gas_report().outer_iterations;
  const MomentumExchange& e = s.coupling().exchange();
  row.imbalance_x = e.imbalance_x();
  row.imbalance_y = e.imbalance_y();
  row.particle_drag_y = e.particle_drag_y;
  row.gas_drag_y = e.gas_source_y;
  const StepTimes ms = s.step_times().scaled(1e3);
  row.wall_dem_ms = ms.dem;
  row.wall_local_porosity_ms = ms.local_porosity;
  row.wall_grid_porosity_ms = ms.grid_porosity;
  row.wall_gas_ms = ms.gas;
}

void measure_instant(const Simulation& s, const MeasureParameters& c, DiagnosticsRow& row,
                     std::vector<double>& scratch) {
  const Particles& p = s.particles();
  const double r = 0.5 * s.dem().diameter();
  row.time = s.time();
  row.bed_height_top = bed_height_top(p, r);
  row.bed_height_p99 = bed_height_percentile(p, r, 0.99, scratch);
  row.bed_height_profile =
      bed_height_profile(s.grid(), s.coupling().grid_porosity().area_porosity());
  row.kinetic_energy = s.kinetic_energy();
  row.max_overlap = s.max_overlap() / s.dem().diameter();
  row.bubble_area =
      bubble_area(s.grid(), s.coupling().porosity(), c.bubble_porosity, row.bed_height_p99);
  row.circulation = circulation_index(p, s.grid().width);
}

std::string probe_tag(double probe_height) {
  char tag[32];
  std::snprintf(tag, sizeof tag, "%gmm", 1e3 * probe_height);
  return tag;
}

std::vector<DiagnosticsColumn> diagnostics_columns(double probe_height) {
  using R = DiagnosticsRow;
  const Reduction mean = Reduction::mean, largest = Reduction::largest,
                  instant = Reduction::instant;
  const std::string probe = probe_tag(probe_height);
  return {
      {"time", "t_s", "%.6f", &R::time, instant},
      {"solids_fraction_probe", "solids_fraction_" + probe, "%.6f", &R::solids_fraction_probe,
       mean},
      {"pressure_probe", "pressure_" + probe + "_Pa", "%.4f", &R::pressure_probe, mean},
      {"bed_height_top", "bed_height_top_m", "%.6f", &R::bed_height_top, instant},
      {"bed_height_p99", "bed_height_p99_m", "%.6f", &R::bed_height_p99, instant},
      {"bed_height_profile", "bed_height_profile_m", "%.6f", &R::bed_height_profile, instant},
      {"kinetic_energy", "kinetic_energy_J", "%.6e", &R::kinetic_energy, instant},
      {"max_overlap", "max_overlap_dp", "%.5f", &R::max_overlap, instant},
      {"gas_mass_residual", "gas_mass_residual", "%.3e", &R::gas_mass_residual, largest},
      {"gas_outer_iterations", "gas_outer_iterations", "%.3f", &R::gas_outer_iterations, mean},
      {"imbalance_x", "imbalance_x_N", "%.6e", &R::imbalance_x, mean},
      {"imbalance_y", "imbalance_y_N", "%.6e", &R::imbalance_y, mean},
      {"particle_drag_y", "particle_drag_y_N", "%.6e", &R::particle_drag_y, mean},
      {"gas_drag_y", "gas_drag_y_N", "%.6e", &R::gas_drag_y, mean},
      {"bubble_area", "bubble_area_m2", "%.6e", &R::bubble_area, instant},
      {"bubble_chord_probe", "bubble_chord_" + probe, "%.5f", &R::bubble_chord_probe, mean},
      {"flux_emulsion", "gas_flux_emulsion_" + probe + "_m_s", "%.5f", &R::flux_emulsion, mean},
      {"flux_intermediate", "gas_flux_intermediate_" + probe + "_m_s", "%.5f",
       &R::flux_intermediate, mean},
      {"flux_bubble", "gas_flux_bubble_" + probe + "_m_s", "%.5f", &R::flux_bubble, mean},
      {"circulation", "circulation_m_s", "%.5f", &R::circulation, instant},
      {"bed_pressure_drop", "bed_pressure_drop_Pa", "%.4f", &R::bed_pressure_drop, mean},
      {"pressure_wall", "pressure_wall_" + probe + "_Pa", "%.4f", &R::pressure_wall, mean},
      {"plenum_pressure", "plenum_pressure_Pa", "%.4f", &R::plenum_pressure, mean},
      {"inlet_velocity", "inlet_velocity_m_s", "%.6f", &R::inlet_velocity, mean},
      {"wall_dem", "wall_dem_ms", "%.4f", &R::wall_dem_ms, mean},
      {"wall_local_porosity", "wall_local_porosity_ms", "%.4f", &R::wall_local_porosity_ms, mean},
      {"wall_grid_porosity", "wall_grid_porosity_ms", "%.4f", &R::wall_grid_porosity_ms, mean},
      {"wall_gas", "wall_gas_ms", "%.4f", &R::wall_gas_ms, mean},
  };
}

std::string diagnostics_column_name(const std::string& key, double probe_height) {
  for (const DiagnosticsColumn& c : diagnostics_columns(probe_height))
    if (key == c.key) return c.name;
  throw std::invalid_argument("diagnostics: no column " + key);
}

DiagnosticsFile::DiagnosticsFile(const std::string& path, double probe_height, bool append,
                                 double keep_until)
    : path_(path), columns_(diagnostics_columns(probe_height)) {
  // the header and (a restart) the rows kept, written durably: a failed
  // write leaves the old file as it was (util/durable_file.hpp)
  std::string start;
  for (std::size_t k = 0; k < columns_.size(); ++k)
    start += (k ? "," : "") + columns_[k].name;
  start += "\n";
  if (append) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header: the columns this version writes, or refuse
    if (line + "\n" != start)
      throw BadInput("--restart: " + path + " has other columns than this bubblebed writes (a "
                      "run of another version): its rows would not line up; continue it with "
                      "the bubblebed that made it, or start anew (--overwrite)");
    // (a row cut short by a failed write has fewer columns: dropped)
    const auto commas = static_cast<std::ptrdiff_t>(columns_.size()) - 1;
    while (std::getline(in, line))
      if (std::count(line.begin(), line.end(), ',') == commas &&
          std::stod(line) <= keep_until * (1.0 + 1e-12))
        start += line + "\n";
  }
  write_file_durably(path, start, "diagnostics");
  file_ = std::fopen(path.c_str(), "a");
  if (!file_) throw FileWriteError("cannot write diagnostics " + path + ": " + std::strerror(errno));
}

void DiagnosticsFile::check(const char* doing) {
  if (std::ferror(file_) || std::fflush(file_) != 0)
    throw FileWriteError(std::string("cannot ") + doing + " diagnostics " + path_ + ": " +
                         std::strerror(errno));
}

DiagnosticsFile::~DiagnosticsFile() {
  if (file_) std::fclose(file_);
}

void DiagnosticsFile::write(const DiagnosticsRow& r) {
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    if (k) std::fputc(',', file_);
    std::fprintf(file_, columns_[k].format, r.*columns_[k].field);
  }
  std::fputc('\n', file_);
  check("write");
}

void IntervalReduction::add(const DiagnosticsRow& step) {
  const bool first = steps_ == 0;
  for (const DiagnosticsColumn& c : columns_) {
    double& a = acc_.*c.field;
    const double v = step.*c.field;
    if (c.reduction == Reduction::mean)
      a = (first ? 0.0 : a) + v;
    else if (c.reduction == Reduction::largest)
      a = first ? v : std::max(a, v);
    else
      a = v;
  }
  ++steps_;
}

DiagnosticsRow IntervalReduction::take() {
  DiagnosticsRow row = steps_ > 0 ? acc_ : DiagnosticsRow{};
  for (const DiagnosticsColumn& c : columns_)
    if (c.reduction == Reduction::mean && steps_ > 0) row.*c.field /= steps_;
  steps_ = 0;
  return row;
}

DiagnosticsRecorder::DiagnosticsRecorder(const std::string& path, const Simulation& sim,
                                         const MeasureParameters& m, long every, bool restart)
    : measures_(m),
      file_(path, m.probe_height, restart, sim.time()),
      every_(every),
      interval_(file_.columns()) {
  scratch_.reserve(sim.particles().size());
  if (restart) return;
  DiagnosticsRow start;  // the state at start: every column its instant
  measure_step(sim, measures_, start);
  start.wall_dem_ms = start.wall_local_porosity_ms = start.wall_grid_porosity_ms =
      start.wall_gas_ms = 0.0;
  measure_instant(sim, measures_, start, scratch_);
  file_.write(start);
}

void DiagnosticsRecorder::after_step(const Simulation& sim) {
  measure_step(sim, measures_, step_);
  interval_.add(step_);
  if (sim.steps() % every_ != 0) return;
  DiagnosticsRow row = interval_.take();
  measure_instant(sim, measures_, row, scratch_);
  file_.write(row);
}

}  // namespace bubblebed
