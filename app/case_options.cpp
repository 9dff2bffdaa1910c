#include "case_options.hpp"

#include "default_case.hpp"

namespace bubblebed {

namespace {

template <class T>
void opt(CLI::App& app, const char* name, T& field, const std::string& help) {
  app.add_option(std::string("--") + name, field, help)->capture_default_str()->group("Case");
}

}  // namespace

void add_case_options(CLI::App& app, Case& c) {
  opt(app, "domain_width", c.domain_width, "bed width W [m]");
  opt(app, "domain_height", c.domain_height, "bed height H [m]");
  opt(app, "particle_count", c.particle_count, "number of particles N [-]");
  opt(app, "particle_diameter", c.particle_diameter, "particle diameter d_p [m], > 0");
  opt(app, "particle_density", c.particle_density, "particle density rho_p [kg/m3], > 0");
  opt(app, "spring_stiffness", c.spring_stiffness, "normal spring stiffness k_n [N/m], > 0");
  opt(app, "restitution", c.restitution, "restitution coefficient e [-], in (0, 1]");
  opt(app, "friction", c.friction, "Coulomb friction coefficient f [-], >= 0");
  opt(app, "tangential_stiffness_ratio", c.tangential_stiffness_ratio,
      "tangential stiffness k_t / k_n [-], > 0");
  opt(app, "tangential_damping_ratio", c.tangential_damping_ratio,
      "tangential damping eta_t / eta_n [-], >= 0");
  opt(app, "gravity", c.gravity, "gravitational acceleration, in -y [m/s2], >= 0");
  opt(app, "cfd_dt", c.cfd_dt, "gas (CFD) time step dt_g [s]");
  opt(app, "dem_dt", c.dem_dt,
      "largest DEM time step dt_p [s], <= t_c/10; the DEM runs ceil(cfd_dt/dem_dt) equal substeps");
  opt(app, "neighbour_skin", c.neighbour_skin, "Verlet list skin [d_p], > 0");
  opt(app, "gas_density", c.gas_density, "gas density rho_g [kg/m3]");
  opt(app, "gas_viscosity", c.gas_viscosity, "gas dynamic viscosity mu_g [Pa s]");
  opt(app, "inlet_velocity", c.inlet_velocity, "superficial inlet velocity U [m/s]");
  opt(app, "kernel_length", c.kernel_length, "kernel smoothing length l [d_p]");
  opt(app, "kernel_lambda", c.kernel_lambda, "local porosity multiplier lambda [-]");
  opt(app, "porosity_min", c.porosity_min, "porosity floor eps_min [-], in (0, 1)");
  opt(app, "pack_seed", c.pack_seed, "random seed of the particle insertion [-]");
  opt(app, "pack_fill_fraction", c.pack_fill_fraction,
      "area fraction of the insertion region [-], in (0, 0.5)");
  opt(app, "pack_ke_threshold", c.pack_ke_threshold,
      "settled when the kinetic energy per particle is below [J]");
  opt(app, "pack_min_time", c.pack_min_time, "settle for at least [s]");
  opt(app, "pack_max_time", c.pack_max_time, "fail if not settled after [s]");
  opt(app, "pack_file", c.pack_file, "packed-state checkpoint file [path]");
  opt(app, "threads", c.threads, "OpenMP threads [-], 0 = all cores");
}

const char* default_case_toml() { return kDefaultCaseToml; }

}  // namespace bubblebed
