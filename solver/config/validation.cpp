#include "solver/config/case.hpp"

#include <cmath>
#include <sstream>

#include "solver/config/case_fields.hpp"
#include "solver/config/derived.hpp"
#include "solver/coupling/coupling_scheme.hpp"
#include "solver/coupling/kernel_precision.hpp"
#include "solver/coupling/kernel_wall_correction.hpp"
#include "solver/gas/convection_scheme.hpp"

namespace bubblebed {
namespace {

// "name = value is out of range: must be RANGE [unit]"
[[noreturn]] void out_of_range(const char* name, double value, const char* range,
                               const char* unit) {
  std::ostringstream msg;
  msg << name << " = " << value << " is out of range: must be " << range << " [" << unit << "]";
  throw CaseError(msg.str());
}

void require_positive(const char* name, double v, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v)) out_of_range(name, v, "> 0", unit);
}

void require_in_open_closed(const char* name, double v, double lo, double hi, const char* unit) {
  if (!(v > lo && v <= hi)) {
    std::ostringstream range;
    range << "in (" << lo << ", " << hi << "]";
    out_of_range(name, v, range.str().c_str(), unit);
  }
}

void require_in_open(const char* name, double v, double lo, double hi, const char* unit) {
  if (!(v > lo && v < hi)) {
    std::ostringstream range;
    range << "in (" << lo << ", " << hi << ")";
    out_of_range(name, v, range.str().c_str(), unit);
  }
}

// A name of the table (solver/util/name_table.hpp).
template <class T, std::size_t N>
void require_name(const Named<T> (&table)[N], const char* option, const std::string& value) {
  if (!find_name(table, value)) throw CaseError(unknown_name_message(table, option, value));
}

void require_non_negative(const char* name, double v, const char* unit) {
  if (!(v >= 0.0) || !std::isfinite(v)) out_of_range(name, v, ">= 0", unit);
}

// DEM substeps per CFD step: far above any useful ratio (the default is 3;
// a time-step study at dem_dt = 1e-8 s with the default cfd_dt takes 5000).
constexpr double kMaxDemSubsteps = 10000;

// CFD steps of a run: 1e10 steps of 1 ms each are 300 years of wall time,
// and the step count stays exact in a double.
constexpr double kMaxRunSteps = 1e10;

// Random insertion cannot place discs above about the random-sequential-
// adsorption jamming area fraction (0.547); we allow up to this fraction of
// the whole bed.
constexpr double kMaxInsertionAreaFraction = 0.5;

void check_particles_fit(const Case& c) {
  const double r = 0.5 * c.particle_diameter;
  const double usable = (c.domain_width - 2 * r) * (c.domain_height - 2 * r);
  const double capacity = kMaxInsertionAreaFraction * usable / (M_PI * r * r);
  if (c.particle_count > capacity || usable <= 0.0) {
    std::ostringstream msg;
    msg << "particle_count = " << c.particle_count << " is out of range: at most "
        << static_cast<long>(std::max(0.0, capacity)) << " particles of diameter "
        << c.particle_diameter << " m fit in the " << c.domain_width << " m x "
        << c.domain_height << " m bed (area fraction " << kMaxInsertionAreaFraction
        << " for random insertion)";
    throw CaseError(msg.str());
  }
}

void check_dem_step(const Case& c) {
  // before derive(): the substep count must be a sane int
  if (!(c.cfd_dt / c.dem_dt <= kMaxDemSubsteps)) {
    std::ostringstream range;
    range << ">= cfd_dt / " << kMaxDemSubsteps << " = " << c.cfd_dt / kMaxDemSubsteps
          << " (at most " << kMaxDemSubsteps << " DEM substeps per CFD step)";
    out_of_range("dem_dt", c.dem_dt, range.str().c_str(), "s");
  }
  const Derived d = derive(c);
  const double tc = std::min(d.contact_time_pair, d.contact_time_wall);
  if (c.dem_dt > tc / 10.0) {
    std::ostringstream msg;
    msg << "dem_dt = " << c.dem_dt << " is out of range: must be <= t_c/10 = " << tc / 10.0
        << " s, where t_c = " << tc
        << " s is the shortest contact time (particle-particle, k_n = " << c.spring_stiffness
        << " N/m, e = " << c.restitution << ")";
    throw CaseError(msg.str());
  }
}

// Cells of at least one particle diameter (the disc-overlap split assumes
// it); MODEL.md section 7 asks for about 3 d_p (a warning of the start-up
// report, startup_report.cpp).
void check_grid(const Case& c) {
  const double dx = c.domain_width / c.grid_nx, dy = c.domain_height / c.grid_ny;
  if (dx < c.particle_diameter) {
    std::ostringstream r;
    r << "<= " << static_cast<int>(c.domain_width / c.particle_diameter)
      << " (cells at least one particle diameter wide)";
    out_of_range("grid_nx", c.grid_nx, r.str().c_str(), "-");
  }
  if (dy < c.particle_diameter) {
    std::ostringstream r;
    r << "<= " << static_cast<int>(c.domain_height / c.particle_diameter)
      << " (cells at least one particle diameter high)";
    out_of_range("grid_ny", c.grid_ny, r.str().c_str(), "-");
  }
}

void check_output(const Case& c) {
  require_non_negative("output_interval", c.output_interval, "s");
  require_non_negative("frame_interval", c.frame_interval, "s");
  if (c.output_interval > 0.0 && c.output_interval < c.cfd_dt)
    out_of_range("output_interval", c.output_interval, "0 or >= cfd_dt", "s");
  if (c.frame_interval > 0.0 && c.frame_interval < c.cfd_dt)
    out_of_range("frame_interval", c.frame_interval, "0 or >= cfd_dt", "s");
  require_non_negative("frame_start", c.frame_start, "s");
  require_non_negative("frame_end", c.frame_end, "s");
  if (c.frame_end > 0.0 && !(c.frame_end > c.frame_start))
    out_of_range("frame_end", c.frame_end, "0 (to the end) or > frame_start", "s");
  if (c.frame_width < 64 || c.frame_width > 4096)
    out_of_range("frame_width", c.frame_width, "in [64, 4096]", "px");
  if (c.frame_height < 64 || c.frame_height > 4096)
    out_of_range("frame_height", c.frame_height, "in [64, 4096]", "px");
  if (!(c.frame_view_height >= 0.0 && c.frame_view_height <= c.domain_height))
    out_of_range("frame_view_height", c.frame_view_height, "in [0, domain_height]", "m");
  require_positive("frame_speed_max", c.frame_speed_max, "m/s");
  if (c.movie_fps < 0 || c.movie_fps > 120) out_of_range("movie_fps", c.movie_fps, "in [0, 120]", "-");
}

}  // namespace

void Case::validate() const {
  require_positive("domain_width", domain_width, "m");
  require_positive("domain_height", domain_height, "m");
  if (particle_count < 1) out_of_range("particle_count", particle_count, ">= 1", "-");
  require_positive("particle_diameter", particle_diameter, "m");
  require_positive("particle_density", particle_density, "kg/m3");
  require_positive("spring_stiffness", spring_stiffness, "N/m");
  require_in_open_closed("restitution", restitution, 0.0, 1.0, "-");
  require_non_negative("friction", friction, "-");
  require_positive("tangential_stiffness_ratio", tangential_stiffness_ratio, "-");
  require_non_negative("tangential_damping_ratio", tangential_damping_ratio, "-");
  require_non_negative("gravity", gravity, "m/s2");
  require_non_negative("rolling_friction", rolling_friction, "-");
  require_non_negative("plate_friction", plate_friction, "-");
  if (!(plate_gap >= particle_diameter) || !std::isfinite(plate_gap))
    out_of_range("plate_gap", plate_gap, ">= particle_diameter", "m");
  require_positive("plate_stress_ratio", plate_stress_ratio, "-");
  require_positive("cfd_dt", cfd_dt, "s");
  require_positive("dem_dt", dem_dt, "s");
  require_positive("neighbour_skin", neighbour_skin, "d_p");
  require_positive("gas_density", gas_density, "kg/m3");
  require_positive("gas_viscosity", gas_viscosity, "Pa s");
  require_non_negative("inlet_velocity", inlet_velocity, "m/s");
  require_non_negative("inlet_ramp_time", inlet_ramp_time, "s");
  if (grid_nx < 3) out_of_range("grid_nx", grid_nx, ">= 3", "-");
  if (grid_ny < 3) out_of_range("grid_ny", grid_ny, ">= 3", "-");
  check_grid(*this);
  require_positive("domain_depth", domain_depth, "d_p");
  require_name(kConvectionSchemes, "gas_convection", gas_convection);
  require_positive("gas_mass_tolerance", gas_mass_tolerance, "-");
  if (gas_max_outer_iterations < 1)
    out_of_range("gas_max_outer_iterations", gas_max_outer_iterations, ">= 1", "-");
  require_name(kCouplingSchemes, "coupling", coupling);
  require_name(kKernelWallCorrections, "kernel_wall_correction", kernel_wall_correction);
  require_name(kKernelPrecisions, "kernel_precision", kernel_precision);
  require_positive("kernel_length", kernel_length, "d_p");
  // the kernel's support 3 l at least the contact distance 1.5 d_p (below
  // it the sum is a particle's own disc, not a porosity) and at most the
  // bed height (above it every particle sees the whole bed)
  if (!(kernel_length >= 0.5 && 3.0 * kernel_length * particle_diameter <= domain_height)) {
    std::ostringstream range;
    range << "in [0.5, domain_height / (3 particle_diameter)] = [0.5, "
          << domain_height / (3.0 * particle_diameter) << "]";
    out_of_range("kernel_length", kernel_length, range.str().c_str(), "d_p");
  }
  require_positive("kernel_lambda", kernel_lambda, "-");
  require_in_open("porosity_min", porosity_min, 0.0, 1.0, "-");
  if (local_porosity_interval < 1)
    out_of_range("local_porosity_interval", local_porosity_interval, ">= 1", "-");
  require_positive("end_time", end_time, "s");
  if (!(end_time / cfd_dt <= kMaxRunSteps)) {
    std::ostringstream range;
    range << "<= " << kMaxRunSteps << " cfd_dt = " << kMaxRunSteps * cfd_dt;
    out_of_range("end_time", end_time, range.str().c_str(), "s");
  }
  if (run_dir.empty()) throw CaseError("run_dir is empty: must be a directory path");
  if (!(diagnostics_interval >= cfd_dt) || !std::isfinite(diagnostics_interval))
    out_of_range("diagnostics_interval", diagnostics_interval, ">= cfd_dt", "s");
  require_positive("checkpoint_interval", checkpoint_interval, "s");
  require_in_open("probe_height", probe_height, 0.0, domain_height, "m");
  require_in_open("bubble_porosity", bubble_porosity, 0.0, 1.0, "-");
  require_in_open("emulsion_porosity", emulsion_porosity, 0.0, bubble_porosity, "-");
  if (frame_interval > 0.0 && !(frame_start < end_time))
    out_of_range("frame_start", frame_start, "< end_time (frames from frame_start on)", "s");
  require_non_negative("bubble_interval", bubble_interval, "s");
  if (bubble_interval > 0.0 && bubble_interval < cfd_dt)
    out_of_range("bubble_interval", bubble_interval, "0 or >= cfd_dt", "s");
  if (bubble_min_cells < 1) out_of_range("bubble_min_cells", bubble_min_cells, ">= 1", "-");
  require_non_negative("minimum_fluidization_velocity", minimum_fluidization_velocity, "m/s");
  check_output(*this);
  require_in_open("pack_fill_fraction", pack_fill_fraction, 0.0, kMaxInsertionAreaFraction, "-");
  require_positive("pack_ke_threshold", pack_ke_threshold, "J");
  require_non_negative("pack_max_speed", pack_max_speed, "m/s");
  require_non_negative("pack_min_time", pack_min_time, "s");
  // a limit is finite: inf would be "never give up", a packing that does
  // not settle would never end (issue 13)
  if (!(pack_max_time > pack_min_time) || !std::isfinite(pack_max_time))
    out_of_range("pack_max_time", pack_max_time, "> pack_min_time and finite", "s");
  if (pack_file.empty()) throw CaseError("pack_file is empty: must be a file path");
  if (threads < 0) out_of_range("threads", threads, ">= 0 (0 = all cores)", "-");
  check_particles_fit(*this);
  check_dem_step(*this);
}

}  // namespace bubblebed
