// The one list of Case fields: name (= TOML key = --option), reference to the
// field, help with unit and allowed range (a std::string or a string
// literal). The CLI binds options from it and to_toml() writes a resolved
// case file from it, so the two cannot drift. Names chosen from a table
// list the table's names; render's (output_fields, frame_scenes,
// frame_colour, movie_formats) are added by the CLI from render's tables.
#pragma once

#include <string>
#include <vector>

#include "solver/config/case.hpp"
#include "solver/coupling/coupling_scheme.hpp"
#include "solver/coupling/kernel_precision.hpp"
#include "solver/coupling/kernel_wall_correction.hpp"
#include "solver/gas/convection_scheme.hpp"

namespace bubblebed {

template <class CaseT, class Visit>
void for_each_case_field(CaseT& c, Visit&& f) {
  f("domain_width", c.domain_width, "bed width W [m]");
  f("domain_height", c.domain_height, "bed height H [m]");
  f("particle_count", c.particle_count, "number of particles N [-]");
  f("particle_diameter", c.particle_diameter, "particle diameter d_p [m], > 0");
  f("particle_density", c.particle_density, "particle density rho_p [kg/m3], > 0");
  f("spring_stiffness", c.spring_stiffness,
    "normal spring stiffness k_n [N/m], > 0 (the paper's 200 N/m is soft: a collision faster "
    "than 2.2 m/s overlaps by more than 10% of d_p and stops the run, the overlap guard; "
    "`bubblebed case --check` estimates a case's impacts and suggests k_n with dem_dt)");
  f("restitution", c.restitution, "restitution coefficient e [-], in (0, 1]");
  f("friction", c.friction, "Coulomb friction coefficient f [-], >= 0");
  f("tangential_stiffness_ratio", c.tangential_stiffness_ratio,
    "tangential stiffness k_t / k_n [-], > 0");
  f("tangential_damping_ratio", c.tangential_damping_ratio,
    "tangential damping eta_t / eta_n [-], >= 0");
  f("gravity", c.gravity, "gravitational acceleration, in -y [m/s2], >= 0");
  f("rolling_friction", c.rolling_friction,
    "rolling resistance mu_r of pairs and walls (constant torque, Ai et al. 2011 type A) [-], "
    ">= 0, 0 = none (the paper's)");
  f("plate_friction", c.plate_friction,
    "friction mu_w of the front and back plates of a pseudo-2D bed on its particles [-], >= 0, "
    "0 = none (the paper's)");
  f("plate_gap", c.plate_gap, "gap D between the front and back plates [m], >= particle_diameter");
  f("plate_stress_ratio", c.plate_stress_ratio,
    "ratio K of the stress on the plates to the in-plane granular pressure [-], > 0");
  f("cfd_dt", c.cfd_dt, "gas (CFD) time step dt_g [s]");
  f("dem_dt", c.dem_dt,
    "largest DEM time step dt_p [s], <= t_c/10; the DEM runs ceil(cfd_dt/dem_dt) equal substeps");
  f("neighbour_skin", c.neighbour_skin, "Verlet list skin [d_p], > 0");
  f("gas_density", c.gas_density, "gas density rho_g [kg/m3]");
  f("gas_viscosity", c.gas_viscosity, "gas dynamic viscosity mu_g [Pa s]");
  f("inlet_velocity", c.inlet_velocity,
    "superficial inlet velocity U [m/s] (past about 1.5 m/s the paper's soft spring lets "
    "collisions overlap past the overlap guard: see spring_stiffness)");
  f("inlet_ramp_time", c.inlet_ramp_time,
    "time over which the inlet is raised linearly from 0 to inlet_velocity [s], >= 0 and finite, "
    "0 = switched on at t = 0 (the paper's; a gentler start from the packed bed keeps the "
    "start-up slug off the lid)");
  f("grid_nx", c.grid_nx, "gas cells across the bed [-], >= 3, dx >= d_p");
  f("grid_ny", c.grid_ny, "gas cells up the bed [-], >= 3, dy >= d_p");
  f("domain_depth", c.domain_depth, "depth of the 2D bed [d_p], > 0");
  f("gas_convection", c.gas_convection, "gas convection scheme: " + names_of(kConvectionSchemes));
  f("gas_mass_tolerance", c.gas_mass_tolerance,
    "SIMPLER stops when the mass residual over rho_g U W is below [-], > 0");
  f("gas_max_outer_iterations", c.gas_max_outer_iterations,
    "SIMPLER outer iterations per step before the run stops [-], >= 1");
  f("coupling", c.coupling,
    "interaction scheme: " + names_of(kCouplingSchemes) +
        " (decoupled, the paper's: local-porosity drag, grid-scale Gidaspow source; coupled, "
        "the classic: source = sum of particle drags)");
  f("kernel_length", c.kernel_length, "kernel smoothing length l [d_p]");
  f("kernel_lambda", c.kernel_lambda, "local porosity multiplier lambda [-]");
  f("porosity_min", c.porosity_min, "porosity floor eps_min [-], in (0, 1)");
  f("local_porosity_interval", c.local_porosity_interval,
    "CFD steps between local-porosity kernel sums [-], >= 1");
  f("kernel_wall_correction", c.kernel_wall_correction,
    "the local-porosity kernel at the side walls and the distributor: " +
        names_of(kKernelWallCorrections) +
        " (none, the paper's: a cut kernel sees fewer neighbours; mirror: images of the "
        "particles across the walls)");
  f("kernel_precision", c.kernel_precision,
    "floating-point precision of the local-porosity kernel sum: " + names_of(kKernelPrecisions) +
        " (float, the default: twice as fast as double, eps_i within about 1e-6; 6e-10 d_p "
        "after 2 ms, the README's accuracy study)");
  f("end_time", c.end_time, "simulated time of bubblebed run [s], > 0");
  f("run_dir", c.run_dir, "output directory of bubblebed run [path]");
  f("diagnostics_interval", c.diagnostics_interval,
    "simulated time between rows of diagnostics.csv [s], >= cfd_dt");
  f("checkpoint_interval", c.checkpoint_interval, "simulated time between checkpoints [s], > 0");
  f("probe_height", c.probe_height,
    "height of the measuring line (solids fraction, pressure) [m], in (0, H)");
  f("bubble_porosity", c.bubble_porosity, "eps_g above which a cell counts as bubble [-]");
  f("emulsion_porosity", c.emulsion_porosity,
    "eps_g below which a cell counts as emulsion in the gas-flux diagnostics [-], in (0, "
    "bubble_porosity)");
  f("bubble_interval", c.bubble_interval,
    "simulated time between bubble censuses (RUN_DIR/bubbles.csv: the connected regions of grid "
    "porosity above bubble_porosity, tracked) [s], 0 = none, else >= cfd_dt");
  f("bubble_min_cells", c.bubble_min_cells,
    "smallest bubble of the statistics, in grid cells [-], >= 1 (4: a 2 x 2 block, the "
    "smallest region whose size the grid resolves)");
  f("minimum_fluidization_velocity", c.minimum_fluidization_velocity,
    "U_mf of the bubble correlations (Darton's excess gas U - U_mf) [m/s], >= 0, 0 = Wen & Yu "
    "(1966) from the particles and the gas (0.51 m/s for the paper's; the model bed's own, from "
    "a U sweep, is about 0.75 m/s: docs/exercises/1_onset_of_bubbling.md)");
  f("output_interval", c.output_interval,
    "simulated time between ParaView files (particles.pvd, fields.pvd) [s], 0 = none");
  f("output_fields", c.output_fields,
    "fields written to the series: all, or a comma-separated list of");
  f("frame_interval", c.frame_interval, "simulated time between PNG frames [s], 0 = none");
  f("frame_start", c.frame_start, "time of the first PNG frame [s], >= 0");
  f("frame_end", c.frame_end,
    "time of the last PNG frame [s], > frame_start, 0 = to the end of the run");
  f("frame_scenes", c.frame_scenes, "frames drawn: a comma-separated list of");
  f("frame_colour", c.frame_colour, "particle colour:");
  f("frame_width", c.frame_width, "frame width [px], 64-4096");
  f("frame_height", c.frame_height, "frame height [px], 64-4096");
  f("frame_view_height", c.frame_view_height,
    "height of bed shown from the distributor up [m], 0 = the whole bed");
  f("frame_speed_max", c.frame_speed_max, "top of the speed colour scale [m/s], > 0");
  f("movie_fps", c.movie_fps, "frames per second of the animation [-], 0 = none");
  f("movie_formats", c.movie_formats,
    "animations of each scene (RUN_DIR/<scene>.<format>; mp4 and gif need ffmpeg on PATH): a "
    "comma-separated list of");
  f("pack_seed", c.pack_seed, "random seed of the particle insertion [-]");
  f("pack_fill_fraction", c.pack_fill_fraction,
    "area fraction of the insertion region [-], in (0, 0.5)");
  f("pack_ke_threshold", c.pack_ke_threshold,
    "settled when the kinetic energy per particle is below [J]");
  f("pack_max_speed", c.pack_max_speed,
    "speed cap while settling (gentle deposition) [m/s], >= 0, 0 = free fall");
  f("pack_min_time", c.pack_min_time, "settle for at least [s]");
  f("pack_max_time", c.pack_max_time,
    "fail if not settled after [s], > pack_min_time and finite (a limit: inf is an error)");
  f("pack_file", c.pack_file, "packed-state checkpoint file [path]");
  f("threads", c.threads, "OpenMP threads [-], 0 = all cores");
}

// Every field as `key = value`, doubles to full precision (round-trips).
std::string to_toml(const Case& c);

}  // namespace bubblebed
