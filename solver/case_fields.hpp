// The one list of Case fields: name (= TOML key = --option), reference to the
// field, help with unit and allowed range. The CLI binds options from it and
// to_toml() writes a resolved case file from it, so the two cannot drift.
#pragma once

#include <string>

#include "case.hpp"

namespace bubblebed {

template <class CaseT, class Visit>
void for_each_case_field(CaseT& c, Visit&& f) {
  f("domain_width", c.domain_width, "bed width W [m]");
  f("domain_height", c.domain_height, "bed height H [m]");
  f("particle_count", c.particle_count, "number of particles N [-]");
  f("particle_diameter", c.particle_diameter, "particle diameter d_p [m], > 0");
  f("particle_density", c.particle_density, "particle density rho_p [kg/m3], > 0");
  f("spring_stiffness", c.spring_stiffness, "normal spring stiffness k_n [N/m], > 0");
  f("restitution", c.restitution, "restitution coefficient e [-], in (0, 1]");
  f("friction", c.friction, "Coulomb friction coefficient f [-], >= 0");
  f("tangential_stiffness_ratio", c.tangential_stiffness_ratio,
    "tangential stiffness k_t / k_n [-], > 0");
  f("tangential_damping_ratio", c.tangential_damping_ratio,
    "tangential damping eta_t / eta_n [-], >= 0");
  f("gravity", c.gravity, "gravitational acceleration, in -y [m/s2], >= 0");
  f("cfd_dt", c.cfd_dt, "gas (CFD) time step dt_g [s]");
  f("dem_dt", c.dem_dt,
    "largest DEM time step dt_p [s], <= t_c/10; the DEM runs ceil(cfd_dt/dem_dt) equal substeps");
  f("neighbour_skin", c.neighbour_skin, "Verlet list skin [d_p], > 0");
  f("gas_density", c.gas_density, "gas density rho_g [kg/m3]");
  f("gas_viscosity", c.gas_viscosity, "gas dynamic viscosity mu_g [Pa s]");
  f("inlet_velocity", c.inlet_velocity, "superficial inlet velocity U [m/s]");
  f("kernel_length", c.kernel_length, "kernel smoothing length l [d_p]");
  f("kernel_lambda", c.kernel_lambda, "local porosity multiplier lambda [-]");
  f("porosity_min", c.porosity_min, "porosity floor eps_min [-], in (0, 1)");
  f("pack_seed", c.pack_seed, "random seed of the particle insertion [-]");
  f("pack_fill_fraction", c.pack_fill_fraction,
    "area fraction of the insertion region [-], in (0, 0.5)");
  f("pack_ke_threshold", c.pack_ke_threshold,
    "settled when the kinetic energy per particle is below [J]");
  f("pack_max_speed", c.pack_max_speed,
    "speed cap while settling (gentle deposition) [m/s], >= 0, 0 = free fall");
  f("pack_min_time", c.pack_min_time, "settle for at least [s]");
  f("pack_max_time", c.pack_max_time, "fail if not settled after [s]");
  f("pack_file", c.pack_file, "packed-state checkpoint file [path]");
  f("threads", c.threads, "OpenMP threads [-], 0 = all cores");
}

// Every field as `key = value`, doubles to full precision (round-trips).
std::string to_toml(const Case& c);

}  // namespace bubblebed
