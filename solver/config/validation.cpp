// Case::validate(): the ranges of the key table (case_keys.hpp) first, in
// the table's order, then the checks that involve several keys (the grid
// against the particle, the DEM step against the contact time, ...), each
// naming its key, its range as the table says it, and its unit.
#include <cmath>
#include <sstream>
#include <type_traits>

#include "solver/config/case.hpp"
#include "solver/config/case_keys.hpp"
#include "solver/config/derived.hpp"
#include "solver/laws/plenum.hpp"
#include "solver/util/number_text.hpp"

namespace bubblebed {
namespace {

// "name = value is out of range: must be RANGE [unit]"
[[noreturn]] void out_of_range(const char* name, double value, const std::string& range) {
  const CaseKey& k = case_key(name);
  std::ostringstream msg;
  msg << name << " = " << value << " is out of range: must be " << range << " ["
      << (*k.unit ? k.unit : "-") << "]";
  throw CaseError(msg.str(), name);
}

// A key's own range, from the table.
template <class T>
void check_own_range(const CaseKey& k, const T& v) {
  const Range& r = k.range;
  if constexpr (std::is_same_v<T, std::string>) {
    if (r.kind == Range::Kind::names && r.known && !r.known(v))
      throw CaseError(std::string(k.name) + " = \"" + v + "\" is not one of " + r.text(), k.name);
    if (r.kind == Range::Kind::path && v.empty())
      throw CaseError(std::string(k.name) + " is empty: must be " +
                      (k.section == Section::run ? "a directory path" : "a file path"),
                      k.name);
  } else {
    if (r.numeric() && !r.admits(static_cast<double>(v)))
      out_of_range(k.name, static_cast<double>(v), r.text());
  }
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

// Random insertion of spheres jams near a volume fraction of 0.38; the
// slab may be filled to this fraction.
constexpr double kMaxInsertionVolumeFraction = 0.3;

// The discs' capacity at kMaxInsertionAreaFraction of the bed's area, the
// spheres' at kMaxInsertionVolumeFraction of the slab's volume.
void check_particles_fit(const Case& c) {
  if (c.particle_count < 1) out_of_range("particle_count", c.particle_count, ">= 1");
  const double r = 0.5 * c.particle_diameter;
  const bool spheres = c.particles == "spheres";
  const double usable = (c.domain_width - 2 * r) * (c.domain_height - 2 * r) *
                        (spheres ? c.plate_gap - 2 * r : 1.0);
  const double capacity = spheres
                              ? kMaxInsertionVolumeFraction * usable / (4.0 / 3.0 * M_PI * r * r * r)
                              : kMaxInsertionAreaFraction * usable / (M_PI * r * r);
  if (c.particle_count > capacity || usable <= 0.0) {
    std::ostringstream msg;
    msg << "particle_count = " << c.particle_count << " is out of range: at most "
        << static_cast<long>(std::max(0.0, capacity)) << " particles of diameter "
        << c.particle_diameter << " m fit in the " << c.domain_width << " m x "
        << c.domain_height << " m bed";
    if (spheres)
      msg << " between plates " << c.plate_gap << " m apart (volume fraction "
          << kMaxInsertionVolumeFraction << " for random insertion)";
    else
      msg << " (area fraction " << kMaxInsertionAreaFraction << " for random insertion)";
    throw CaseError(msg.str(), "particle_count");
  }
}

// What the discs' model has and the spheres do not need: the plates'
// friction as a force (the spheres touch the plates themselves) and the
// overlapped step.
void check_sphere_mode(const Case& c) {
  if (c.particles != "spheres") return;
  if (c.plate_friction != 0.0)
    throw CaseError("plate_friction = " + shortest_text(c.plate_friction) +
                        " is the discs' model of the plates; the spheres touch the plates, with "
                        "the contact law's friction: leave plate_friction = 0 with particles = "
                        "\"spheres\"",
                    "plate_friction");
  if (c.step_order != "sequential")
    throw CaseError("step_order = \"" + c.step_order +
                        "\": the sphere mode steps sequentially; leave step_order = "
                        "\"sequential\" with particles = \"spheres\"",
                    "step_order");
}

void check_dem_step(const Case& c) {
  // before derive(): the substep count must be a sane int
  if (!(c.dem_dt > 0.0) || !std::isfinite(c.dem_dt)) out_of_range("dem_dt", c.dem_dt, "> 0");
  if (!(c.cfd_dt / c.dem_dt <= kMaxDemSubsteps)) {
    std::ostringstream range;
    range << ">= cfd_dt / " << kMaxDemSubsteps << " = " << c.cfd_dt / kMaxDemSubsteps
          << " (at most " << kMaxDemSubsteps << " DEM substeps per CFD step)";
    out_of_range("dem_dt", c.dem_dt, range.str());
  }
  const Derived d = derive(c);
  const double tc = std::min(d.contact_time_pair, d.contact_time_wall);
  if (c.dem_dt > tc / 10.0) {
    std::ostringstream msg;
    msg << "dem_dt = " << c.dem_dt << " is out of range: must be <= t_c/10 = " << tc / 10.0
        << " s, where t_c = " << tc
        << " s is the shortest contact time (particle-particle, k_n = " << c.spring_stiffness
        << " N/m, e = " << c.restitution << ")";
    throw CaseError(msg.str(), "dem_dt");
  }
}

// Cells of at least one particle diameter (the disc-overlap split assumes
// it); about 3 d_p is the model's (a warning of the start-up report,
// startup_report.cpp).
void check_grid(const Case& c) {
  if (c.grid_nx < 3) out_of_range("grid_nx", c.grid_nx, ">= 3");
  if (c.grid_ny < 3) out_of_range("grid_ny", c.grid_ny, ">= 3");
  const double dx = c.domain_width / c.grid_nx, dy = c.domain_height / c.grid_ny;
  if (dx < c.particle_diameter) {
    std::ostringstream r;
    r << "<= " << static_cast<int>(c.domain_width / c.particle_diameter)
      << " (cells at least one particle diameter wide)";
    out_of_range("grid_nx", c.grid_nx, r.str());
  }
  if (dy < c.particle_diameter) {
    std::ostringstream r;
    r << "<= " << static_cast<int>(c.domain_height / c.particle_diameter)
      << " (cells at least one particle diameter high)";
    out_of_range("grid_ny", c.grid_ny, r.str());
  }
}

// The kernel's support 3 l at least the contact distance 1.5 d_p (below
// it the sum is a particle's own disc, not a porosity) and at most the
// bed height (above it every particle sees the whole bed).
void check_kernel(const Case& c) {
  if (!(c.kernel_length >= 0.5 && 3.0 * c.kernel_length * c.particle_diameter <= c.domain_height)) {
    std::ostringstream range;
    range << "in [0.5, domain_height / (3 particle_diameter)] = [0.5, "
          << c.domain_height / (3.0 * c.particle_diameter) << "]";
    out_of_range("kernel_length", c.kernel_length, range.str());
  }
}

// An interval that is 0 (off) or at least one CFD step.
void check_interval(const char* name, double v, double cfd_dt) {
  if (!(v >= 0.0) || !std::isfinite(v)) out_of_range(name, v, ">= 0");
  if (v > 0.0 && v < cfd_dt) out_of_range(name, v, "0 or >= cfd_dt");
}

void check_run(const Case& c) {
  if (!(c.end_time > 0.0) || !std::isfinite(c.end_time)) out_of_range("end_time", c.end_time, "> 0");
  if (!(c.end_time / c.cfd_dt <= kMaxRunSteps)) {
    std::ostringstream range;
    range << "<= " << kMaxRunSteps << " cfd_dt = " << kMaxRunSteps * c.cfd_dt;
    out_of_range("end_time", c.end_time, range.str());
  }
  if (!(c.diagnostics_interval >= c.cfd_dt) || !std::isfinite(c.diagnostics_interval))
    out_of_range("diagnostics_interval", c.diagnostics_interval, ">= cfd_dt");
}

void check_measures(const Case& c) {
  if (!(c.probe_height > 0.0 && c.probe_height < c.domain_height)) {
    std::ostringstream range;
    range << "in (0, " << c.domain_height << ")";
    out_of_range("probe_height", c.probe_height, range.str());
  }
  if (!(c.emulsion_porosity > 0.0 && c.emulsion_porosity < c.bubble_porosity)) {
    std::ostringstream range;
    range << "in (0, " << c.bubble_porosity << ")";
    out_of_range("emulsion_porosity", c.emulsion_porosity, range.str());
  }
  check_interval("bubble_interval", c.bubble_interval, c.cfd_dt);
}

void check_output(const Case& c) {
  check_interval("output_interval", c.output_interval, c.cfd_dt);
  check_interval("frame_interval", c.frame_interval, c.cfd_dt);
  if (!(c.frame_start >= 0.0) || !std::isfinite(c.frame_start))
    out_of_range("frame_start", c.frame_start, ">= 0");
  if (c.frame_interval > 0.0 && !(c.frame_start < c.end_time))
    out_of_range("frame_start", c.frame_start, "< end_time (frames from frame_start on)");
  if (!(c.frame_end >= 0.0) || !std::isfinite(c.frame_end))
    out_of_range("frame_end", c.frame_end, ">= 0");
  if (c.frame_end > 0.0 && !(c.frame_end > c.frame_start))
    out_of_range("frame_end", c.frame_end, "0 (to the end) or > frame_start");
  if (!(c.frame_view_height >= 0.0 && c.frame_view_height <= c.domain_height))
    out_of_range("frame_view_height", c.frame_view_height, "in [0, domain_height]");
}

// A jet has a slot inside the bed; the slot's keys are a jet's alone.
void check_inlet(const Case& c) {
  if (c.inlet_profile != "jet") {
    if (c.jet_width != 0.0 || c.jet_velocity != 0.0)
      out_of_range(c.jet_width != 0.0 ? "jet_width" : "jet_velocity",
                   c.jet_width != 0.0 ? c.jet_width : c.jet_velocity,
                   "0 unless inlet_profile = \"jet\"");
    return;
  }
  if (!(c.jet_width > 0.0 && c.jet_width <= c.domain_width)) {
    std::ostringstream range;
    range << "in (0, domain_width = " << c.domain_width << "] for inlet_profile = \"jet\"";
    out_of_range("jet_width", c.jet_width, range.str());
  }
}

// A plenum feeds the whole plate through its resistance; without one the
// resistance is not read.
void check_plenum(const Case& c) {
  if (c.plenum_volume == 0.0) {
    if (c.distributor_resistance != 0.0)
      out_of_range("distributor_resistance", c.distributor_resistance, "0 unless plenum_volume > 0");
    return;
  }
  if (c.inlet_profile != "uniform") {
    std::ostringstream msg;
    msg << "plenum_volume = " << c.plenum_volume << " needs inlet_profile = \"uniform\" (not \""
        << c.inlet_profile << "\"): the plenum feeds the whole plate";
    throw CaseError(msg.str(), "plenum_volume");
  }
  if (!(c.distributor_resistance > 0.0))
    out_of_range("distributor_resistance", c.distributor_resistance,
                 "> 0 with plenum_volume > 0 (e.g. 100-1000 Pa s/m, docs/model.md#the-air-supply)");
  // the plenum's pressure is stepped explicitly: cfd_dt below its time constant
  const double tau = plenum_time_constant(c.plenum_volume / (c.domain_width * c.plate_gap),
                                          c.distributor_resistance);
  if (!(c.cfd_dt < tau)) {
    std::ostringstream msg;
    msg << "plenum_volume = " << c.plenum_volume << " m3 with distributor_resistance = "
        << c.distributor_resistance << " Pa s/m relaxes in tau = " << tau
        << " s, not longer than cfd_dt = " << c.cfd_dt
        << " s: the plenum is too small to matter; raise plenum_volume above "
        << c.plenum_volume * c.cfd_dt / tau << " m3 or set it to 0 (no plenum)";
    throw CaseError(msg.str(), "plenum_volume");
  }
}

// The grid-scale drag is the decoupled scheme's: the coupled gas feels the
// sum of the particles' drags.
void check_laws(const Case& c) {
  if (c.coupling == "coupled" && c.grid_drag != "gidaspow")
    throw CaseError("grid_drag = \"" + c.grid_drag +
                        "\" is the decoupled scheme's: with coupling = \"coupled\" the gas feels "
                        "the particles' drag (particle_drag); leave grid_drag = \"gidaspow\"",
                    "grid_drag");
}

void check_contact_and_pack(const Case& c) {
  if (!(c.plate_gap >= c.particle_diameter) || !std::isfinite(c.plate_gap))
    out_of_range("plate_gap", c.plate_gap, ">= particle_diameter");
  // a limit is finite: inf would be "never give up", and a packing that
  // does not settle would never end
  if (!(c.pack_max_time > c.pack_min_time) || !std::isfinite(c.pack_max_time))
    out_of_range("pack_max_time", c.pack_max_time, "> pack_min_time and finite");
}

}  // namespace

void Case::validate() const {
  for_each_case_key(*this, [](const CaseKey& k, const auto& v) { check_own_range(k, v); });
  check_contact_and_pack(*this);
  check_inlet(*this);
  check_plenum(*this);
  check_laws(*this);
  check_grid(*this);
  check_kernel(*this);
  check_run(*this);
  check_measures(*this);
  check_output(*this);
  check_particles_fit(*this);
  check_sphere_mode(*this);
  check_dem_step(*this);
}

}  // namespace bubblebed
