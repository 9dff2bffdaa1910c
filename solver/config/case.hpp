// The Case: every parameter of a bubblebed run, in SI units, with the
// paper's values as defaults (Table 1 of the paper). One member per
// key; the member's name is the key's name everywhere: in the case file,
// as --option, in a sweep. The members are grouped by the sections of the
// case file; every other fact of a key (its section, unit, range, help, what
// it changes) is its row of the one table, case_keys.hpp. validate() checks
// each value and throws CaseError naming the option and the allowed range.
// Derived numbers (masses, contact time, substep) live in derived.hpp, so
// the Case stays a plain record of what the user chose.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "solver/util/errors.hpp"

namespace bubblebed {

// A case value out of its range, or an unknown name: names the option.
struct CaseError : BadInput {
  // key: the key the value is of, when the error is about one key's value
  // (the command line then says where that value was set).
  explicit CaseError(const std::string& what, std::string key = "")
      : BadInput(what), key(std::move(key)) {}
  std::string key;
};

struct Case {
  // [bed]: the 2D box, one particle layer deep.
  double domain_width = 0.09;    // m
  double domain_height = 0.5;    // m
  double domain_depth = 1.0;     // d_p, depth of the 2D bed [choice]
  double gravity = 9.81;         // m/s2, acting in -y

  // [particles]
  std::string particles = "discs";       // discs (the paper's) or spheres between the plates
  int particle_count = 4080;             // -
  double particle_diameter = 1.545e-3;   // m
  double particle_density = 1150.0;      // kg/m3

  // [contact]: linear spring-dashpot, Cundall-Strack tangential spring.
  double spring_stiffness = 200.0;             // N/m, k_n
  double restitution = 0.9;                    // -, e in (0, 1]
  double friction = 0.3;                       // -, Coulomb f >= 0
  double tangential_stiffness_ratio = 2.0 / 7.0;  // -, k_t / k_n [choice]
  double tangential_damping_ratio = 0.5;       // -, eta_t / eta_n [choice, LAMMPS default]
  // The mechanisms of a pseudo-2D bed that a monolayer lacks, off (0) in
  // the paper's model (laws/rolling_resistance.hpp, laws/plate_friction.hpp).
  double rolling_friction = 0.0;               // -, mu_r of pairs and walls
  double plate_friction = 0.0;                 // -, mu_w of the front and back plates
  double plate_gap = 0.008;                    // m, D, the experiment's bed depth
  double plate_stress_ratio = 1.0;             // -, K, plate stress / in-plane pressure

  // [steps]: the time steps and the neighbour search.
  double cfd_dt = 5e-5;           // s, gas step dt_g
  double dem_dt = 2e-5;           // s, largest DEM step dt_p; substep = cfd_dt / ceil(cfd_dt / dem_dt)
  double neighbour_skin = 0.25;   // d_p, Verlet skin
  std::string step_order = "sequential";  // sequential (the paper's) or overlapped (the gas beside the DEM) [choice]

  // [gas]
  double gas_density = 1.28;       // kg/m3
  double gas_viscosity = 1.7e-5;   // Pa s
  double inlet_velocity = 0.9;     // m/s, superficial [choice: the experiment's]
  std::string inlet_profile = "uniform";  // uniform (the paper's) or jet
  double jet_width = 0.0;          // m, the jet's slot, centred (inlet_profile = "jet")
  double jet_velocity = 0.0;       // m/s, superficial, in the slot (inlet_profile = "jet")
  double inlet_ramp_time = 0.0;    // s, inlet raised linearly from 0 to U over it; 0 = switched on at t = 0 (the paper's)
  double plenum_volume = 0.0;       // m3, V_p of the experiment's plenum; 0 = none, the inlet fixes U (the paper's)
  double distributor_resistance = 0.0;  // Pa s/m, R_d: pressure drop over the plate per m/s (plenum_volume > 0)
  int grid_nx = 20;                // cells across, dx = W / nx [choice: about 3 d_p]
  int grid_ny = 108;               // cells up, dy = H / ny
  std::string gas_convection = "power_law";  // power_law, hybrid, upwind, van_leer
  double gas_mass_tolerance = 1e-5;  // -, SIMPLER mass residual / (rho_g U W)
  int gas_max_outer_iterations = 50; // -, SIMPLER outer iterations per step

  // [coupling]: the interaction scheme and the local porosity of eqs (1)-(3).
  std::string coupling = "decoupled";  // "decoupled" (the paper's) or "coupled" (classic)
  double kernel_length = 2.5;      // d_p, smoothing length l = h
  double kernel_lambda = 1.12;     // -, multiplier lambda
  double porosity_min = 0.475;     // -, floor eps_min (the paper's eps_mf)
  int local_porosity_interval = 1; // CFD steps between kernel sums
  std::string kernel_wall_correction = "mirror";  // mirror (images across the walls) or none (a cut kernel) [choice]
  std::string grid_drag = "gidaspow";      // the decoupled gas's beta: gidaspow (the paper's), beetstra, koch_hill
  std::string particle_drag = "paper";     // each particle's drag: paper (eqs 4-5) or di_felice
  std::string porosity_transform = "hoomans";  // grid porosity 2D to 3D: hoomans (eq 11, the paper's) or layer
  std::string kernel_precision = "float";  // float or double (the kernel sum) [choice]

  // [run]: bubblebed run.
  double end_time = 6.0;               // s, simulated
  std::string run_dir = "out/run";     // output directory
  double diagnostics_interval = 1e-3;  // s, rows of diagnostics.csv
  double checkpoint_interval = 0.5;    // s, periodic checkpoints
  int threads = 0;                     // OpenMP threads, 0 = the cores other processes leave free

  // [measures]: the probe line, the bubbles.
  double probe_height = 0.045;         // m, the measuring line above the distributor
  double bubble_porosity = 0.8;        // -, eps_g above which a cell is bubble
  double emulsion_porosity = 0.6;      // -, eps_g below which a cell is emulsion [choice]
  double bubble_interval = 0.01;       // s between bubble censuses (bubbles.csv), 0 = none
  int bubble_min_cells = 4;            // -, smallest bubble counted in the statistics [choice: 2 x 2 cells]
  double minimum_fluidization_velocity = 0.0;  // m/s, U_mf of the bubble correlations, 0 = Wen & Yu [choice]

  // [output]: ParaView series.
  double output_interval = 0.02;       // s between .vtu/.vti files, 0 = none
  std::string output_fields = "all";   // comma-separated names (render/output_fields.hpp), or "all"

  // [frames]: PNG frames and animations.
  double frame_interval = 0.02;        // s between PNG frames, 0 = none
  double frame_start = 0.0;            // s, first frame time
  double frame_end = 0.0;              // s, last frame time, 0 = end_time
  std::string frame_scenes = "combined";  // comma-separated: particles, porosity, combined
  std::string frame_colour = "speed";  // particles coloured by "speed" or "local_porosity"
  int frame_width = 1280;              // px
  int frame_height = 720;              // px
  double frame_view_height = 0.25;     // m of bed shown from the distributor up, 0 = all
  double frame_speed_max = 1.0;        // m/s, top of the speed colour bar
  int movie_fps = 25;                  // frames per second of the animation, 0 = none
  std::string movie_formats = "mp4,gif";  // comma-separated: mp4, gif, ogv (render/movie.hpp)

  // [pack]: the packing stage.
  std::uint64_t pack_seed = 1;          // -, random insertion seed
  double pack_fill_fraction = 0.45;     // -, area fraction of the insertion region
  double pack_ke_threshold = 1e-11;     // J, settled when kinetic energy per particle is below
  double pack_max_speed = 0.05;         // m/s, speed cap while settling, 0 = free fall [choice]
  double pack_min_time = 0.3;           // s, settle at least this long
  double pack_max_time = 5.0;           // s, give up (error) after this
  std::string pack_file = "out/packed.bbck";  // path of the packed-state checkpoint

  // Throws CaseError naming the first bad option and its allowed range.
  void validate() const;
};

}  // namespace bubblebed
