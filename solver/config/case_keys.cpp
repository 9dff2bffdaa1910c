#include "solver/config/case_keys.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "solver/config/particle_kind.hpp"
#include "solver/config/step_order.hpp"
#include "solver/coupling/drag_laws.hpp"
#include "solver/coupling/interaction_schemes.hpp"
#include "solver/coupling/kernel_precision.hpp"
#include "solver/coupling/kernel_wall_correction.hpp"
#include "solver/gas/convection_scheme.hpp"
#include "solver/gas/inlet_schedule.hpp"
#include "solver/util/number_text.hpp"

namespace bubblebed {
namespace {

using K = Range::Kind;

constexpr Range positive() { return {K::positive}; }
constexpr Range non_negative() { return {K::non_negative}; }
constexpr Range at_least(double lo) { return {K::at_least, lo}; }
constexpr Range open(double lo, double hi) { return {K::open, lo, hi}; }
constexpr Range open_closed(double lo, double hi) { return {K::open_closed, lo, hi}; }
constexpr Range closed(double lo, double hi) { return {K::closed, lo, hi}; }
constexpr Range path() { return {K::path}; }
constexpr Range in_code(const char* said) { return {K::in_code, 0.0, 0.0, said}; }

template <const auto& Table>
std::string table_names() {
  return names_of(Table);
}
template <const auto& Table>
bool table_knows(const std::string& name) {
  return find_name(Table, name) != nullptr;
}
template <const auto& Table>
constexpr Range one_of() {
  return {K::names, 0.0, 0.0, "", &table_names<Table>, &table_knows<Table>};
}
// A name of render's vocabulary (output fields, scenes, colours, formats):
// the solver does not know render's tables; the command line adds the names
// to the help and checks them (app/run/run_snapshot.hpp, output_options()).
constexpr Range render_names(const char* said) { return {K::names, 0.0, 0.0, said}; }

constexpr Section bed = Section::bed, particles = Section::particles, contact = Section::contact,
                  steps = Section::steps, gas = Section::gas, coupling = Section::coupling,
                  run = Section::run, measures = Section::measures, output = Section::output,
                  frames = Section::frames, pack = Section::pack;
constexpr Packing changes = Packing::changes, numerics = Packing::numerics, keeps = Packing::keeps;
constexpr OnRestart fixed = OnRestart::fixed, may_change = OnRestart::may_change;
constexpr InReports shown = InReports::shown, hidden = InReports::hidden;

const std::vector<SectionFacts> kSections = {
    {bed, "bed", "the bed: a 2D box of one particle layer, the distributor at y = 0"},
    {particles, "particles", "the particles: equal discs moving in the plane, or equal spheres between the plates"},
    {contact, "contact",
     "the contact law: linear spring-dashpot normal force, Cundall-Strack tangential spring "
     "with Coulomb's limit, and what a one-layer model of a pseudo-2D bed lacks (off by default)"},
    {steps, "steps", "the time steps and the DEM neighbour search"},
    {gas, "gas", "the gas: its properties, the inlet, the grid and the SIMPLER solver"},
    {coupling, "coupling",
     "the particle-gas interaction: the scheme and the local porosity of the decoupled model"},
    {run, "run", "a run of `bubblebed run`: its length, its directory, its records"},
    {measures, "measures", "what is measured: the probe line, the bubbles"},
    {output, "output", "the ParaView series (particles.pvd, fields.pvd)"},
    {frames, "frames", "the PNG frames and their animations"},
    {pack, "pack", "the packing stage: random insertion, settling under gravity"},
};

// name, member, section, unit, range, packing, restart, reports, what it is, note, fingerprint
const std::vector<CaseKey> kKeys = {
    // [bed]
    {"domain_width", &Case::domain_width, bed, "m", positive(), changes, fixed, hidden,
     "bed width W", "", 2},
    {"domain_height", &Case::domain_height, bed, "m", positive(), changes, fixed, hidden,
     "bed height H", "", 3},
    {"domain_depth", &Case::domain_depth, bed, "d_p", positive(), keeps, fixed, hidden,
     "depth of the 2D bed, the gas's third dimension",
     "one particle diameter, a monolayer [choice]", -1},
    {"gravity", &Case::gravity, bed, "m/s2", non_negative(), changes, fixed, hidden,
     "gravitational acceleration, in -y", "", -1},
    // [particles]
    {"particles", &Case::particles, particles, "", one_of<kParticleKinds>(), changes, fixed, shown,
     "what the particles are",
     "discs, the paper's: a monolayer of discs moving in the plane, the gas domain_depth deep; "
     "spheres: the experiment's bed, spheres with six degrees of freedom between the front and "
     "back plates plate_gap apart, the gas plate_gap deep (docs/model.md#the-sphere-mode)",
     -1},
    {"particle_count", &Case::particle_count, particles, "-",
     in_code(">= 1, at most as many as fit the bed at an area fraction of 0.5 (discs) or the "
             "slab at a volume fraction of 0.3 (spheres)"),
     changes, fixed,
     shown, "number of particles N", "", 7},
    {"particle_diameter", &Case::particle_diameter, particles, "m", positive(), changes, fixed,
     hidden, "particle diameter d_p", "", 0},
    {"particle_density", &Case::particle_density, particles, "kg/m3", positive(), changes, fixed,
     hidden, "particle density rho_p", "", 1},
    // [contact]
    {"spring_stiffness", &Case::spring_stiffness, contact, "N/m", positive(), changes, fixed,
     hidden, "normal spring stiffness k_n",
     "the paper's 200 N/m is soft: a collision faster than 2.2 m/s overlaps by more than 10% of "
     "d_p and stops the run, the overlap guard; `bubblebed case --check` estimates a case's "
     "impacts and suggests k_n with dem_dt",
     4},
    {"restitution", &Case::restitution, contact, "-", open_closed(0.0, 1.0), changes, fixed, hidden,
     "restitution coefficient e", "", 5},
    {"friction", &Case::friction, contact, "-", non_negative(), changes, fixed, hidden,
     "Coulomb friction coefficient f", "", 6},
    {"tangential_stiffness_ratio", &Case::tangential_stiffness_ratio, contact, "-", positive(),
     changes, fixed, hidden, "tangential stiffness k_t / k_n",
     "2/7, the ratio that gives normal and tangential oscillations one period [choice]", -1},
    {"tangential_damping_ratio", &Case::tangential_damping_ratio, contact, "-", non_negative(),
     changes, fixed, hidden, "tangential damping eta_t / eta_n",
     "0.5, LAMMPS's default [choice]", -1},
    {"rolling_friction", &Case::rolling_friction, contact, "-", non_negative(), changes, fixed,
     hidden, "rolling resistance mu_r of pairs and walls (constant torque, Ai et al. 2011 type A)",
     "0 = none (the paper's)", -1},
    {"plate_friction", &Case::plate_friction, contact, "-", non_negative(), changes, fixed, hidden,
     "friction mu_w of the front and back plates of a pseudo-2D bed on its particles",
     "0 = none (the paper's)", -1},
    {"plate_gap", &Case::plate_gap, contact, "m", in_code(">= particle_diameter"), changes, fixed,
     hidden, "gap D between the front and back plates", "the experiment's 8 mm", -1},
    {"plate_stress_ratio", &Case::plate_stress_ratio, contact, "-", positive(), changes, fixed,
     hidden, "ratio K of the stress on the plates to the in-plane granular pressure", "", -1},
    // [steps]
    {"cfd_dt", &Case::cfd_dt, steps, "s", positive(), numerics, fixed, shown,
     "gas (CFD) time step dt_g", "", -1},
    {"dem_dt", &Case::dem_dt, steps, "s", in_code("<= t_c/10"), numerics, fixed, hidden,
     "largest DEM time step dt_p",
     "the DEM runs ceil(cfd_dt/dem_dt) equal substeps per CFD step (3 of 1.667e-5 s by default)",
     -1},
    {"neighbour_skin", &Case::neighbour_skin, steps, "d_p", positive(), numerics, fixed, hidden,
     "Verlet list skin", "", -1},
    {"step_order", &Case::step_order, steps, "", one_of<kStepOrders>(), keeps, fixed, hidden,
     "order of the DEM substeps and the gas step within a CFD step",
     "sequential, the paper's: the gas after the DEM, with the moved particles; overlapped: the "
     "gas beside the DEM on the other core, seeing the particles of the step's start (one CFD "
     "step of lag) [choice: an option for speed]",
     -1},
    // [gas]
    {"gas_density", &Case::gas_density, gas, "kg/m3", positive(), keeps, fixed, hidden,
     "gas density rho_g", "", -1},
    {"gas_viscosity", &Case::gas_viscosity, gas, "Pa s", positive(), keeps, fixed, hidden,
     "gas dynamic viscosity mu_g", "", -1},
    {"inlet_velocity", &Case::inlet_velocity, gas, "m/s", non_negative(), keeps, fixed, shown,
     "superficial inlet velocity U",
     "the experiment's 0.9 m/s [choice]; past about 1.5 m/s the paper's soft spring lets "
     "collisions overlap past the overlap guard: see spring_stiffness",
     -1},
    {"inlet_ramp_time", &Case::inlet_ramp_time, gas, "s", non_negative(), keeps, fixed, hidden,
     "time over which the inlet is raised linearly from 0 to inlet_velocity",
     "0 = switched on at t = 0 (the paper's); a gentler start from the packed bed keeps the "
     "start-up slug off the lid",
     -1},
    {"inlet_profile", &Case::inlet_profile, gas, "", one_of<kInletProfiles>(), keeps, fixed, hidden,
     "the inlet across the distributor",
     "uniform (the paper's porous plate), or jet: jet_velocity over a central slot of "
     "jet_width, inlet_velocity beside it",
     -1},
    {"jet_width", &Case::jet_width, gas, "m", non_negative(), keeps, fixed, hidden,
     "width of the central slot of a jet inlet", "0 unless inlet_profile = \"jet\"", -1},
    {"jet_velocity", &Case::jet_velocity, gas, "m/s", non_negative(), keeps, fixed, hidden,
     "superficial velocity in the slot of a jet inlet", "0 unless inlet_profile = \"jet\"",
     -1},
    {"plenum_volume", &Case::plenum_volume, gas, "m3", non_negative(), keeps, fixed, hidden,
     "volume of the plenum below the distributor, over which the blower's flow inlet_velocity "
     "reaches the bed through the distributor (docs/model.md#the-air-supply)",
     "0 = none: the inlet fixes the velocity, the paper's; the distributor's area is "
     "domain_width x plate_gap; needs distributor_resistance > 0 and a uniform inlet",
     -1},
    {"distributor_resistance", &Case::distributor_resistance, gas, "Pa s/m", non_negative(), keeps,
     fixed, hidden, "the distributor's pressure drop per unit superficial velocity, R_d",
     "read with plenum_volume > 0; 0 otherwise", -1},
    {"grid_nx", &Case::grid_nx, gas, "-", in_code(">= 3, dx >= d_p"), keeps, fixed, hidden,
     "gas cells across the bed", "20: dx = 4.5 mm, about 3 d_p [choice]", -1},
    {"grid_ny", &Case::grid_ny, gas, "-", in_code(">= 3, dy >= d_p"), keeps, fixed, hidden,
     "gas cells up the bed", "108: dy = 4.63 mm", -1},
    {"gas_convection", &Case::gas_convection, gas, "", one_of<kConvectionSchemes>(), keeps, fixed,
     hidden, "gas convection scheme", "", -1},
    {"gas_mass_tolerance", &Case::gas_mass_tolerance, gas, "-", positive(), keeps, fixed, hidden,
     "SIMPLER stops when the mass residual over rho_g U W is below", "", -1},
    {"gas_max_outer_iterations", &Case::gas_max_outer_iterations, gas, "-", at_least(1), keeps,
     fixed, hidden, "SIMPLER outer iterations per step before the run stops", "", -1},
    // [coupling]
    {"coupling", &Case::coupling, coupling, "", one_of<kInteractionSchemes>(), keeps, fixed, shown,
     "interaction scheme",
     "decoupled, the paper's: local-porosity drag, grid-scale Gidaspow source; coupled, the "
     "classic: source = sum of particle drags",
     -1},
    {"kernel_length", &Case::kernel_length, coupling, "d_p",
     in_code("in [0.5, domain_height / (3 particle_diameter)]"), keeps, fixed, hidden,
     "kernel smoothing length l", "", -1},
    {"kernel_lambda", &Case::kernel_lambda, coupling, "-", positive(), keeps, fixed, hidden,
     "local porosity multiplier lambda", "", -1},
    {"porosity_min", &Case::porosity_min, coupling, "-", open(0.0, 1.0), keeps, fixed, hidden,
     "porosity floor eps_min", "the paper's eps_mf", -1},
    {"local_porosity_interval", &Case::local_porosity_interval, coupling, "-", at_least(1), keeps,
     fixed, hidden, "CFD steps between local-porosity kernel sums", "", -1},
    {"kernel_wall_correction", &Case::kernel_wall_correction, coupling, "",
     one_of<kKernelWallCorrections>(), keeps, fixed, hidden,
     "the local-porosity kernel at the side walls and the distributor",
     "mirror, the default: images of the particles across the walls, so that a wall layer of "
     "the bulk's packing has the bulk's porosity [choice: the paper is silent]; none: a cut "
     "kernel sees fewer neighbours",
     -1},
    {"grid_drag", &Case::grid_drag, coupling, "", one_of<kGridDragLaws>(), keeps, fixed, shown,
     "the decoupled scheme's grid-scale drag, the gas's source (docs/model.md#the-gas-source)",
     "gidaspow, the paper's eqs (7)-(8); beetstra (Beetstra et al. 2007) or koch_hill (Hill, "
     "Koch & Ladd 2001), fitted to resolved flow through sphere arrays; the coupled scheme's gas "
     "feels the particles' drag instead",
     -1},
    {"particle_drag", &Case::particle_drag, coupling, "", one_of<kParticleDragLaws>(), keeps,
     fixed, shown, "the drag law on each particle (docs/model.md#the-drag-law)",
     "paper, eqs (4)-(5); di_felice (Di Felice 1994), its exponent following Re: at this "
     "bed's slips of 0.5-1.5 m/s a fifth to a third less drag than eqs (4)-(5) in a dense "
     "bed, within 12% in a dilute one",
     -1},
    {"porosity_transform", &Case::porosity_transform, coupling, "",
     one_of<kPorosityTransforms>(), keeps, fixed, shown,
     "the grid porosity's 2D-to-3D transform (docs/model.md#the-grid-porosity)",
     "hoomans, the paper's eq (11): a disc packing as the sphere packing of its kind; layer: "
     "the discs as spheres in a layer one diameter deep, 1 - (2/3)(1 - eps_2D)",
     -1},
    {"kernel_precision", &Case::kernel_precision, coupling, "", one_of<kKernelPrecisions>(), keeps,
     fixed, hidden, "floating-point precision of the local-porosity kernel sum",
     "float, the default: twice as fast as double, eps_i within about 1e-6; 6e-10 d_p after "
     "2 ms, the accuracy study [choice]",
     -1},
    // [run]
    {"end_time", &Case::end_time, run, "s", in_code("> 0, <= 1e10 cfd_dt"), keeps, may_change,
     shown, "simulated time of bubblebed run", "", -1},
    {"run_dir", &Case::run_dir, run, "", path(), keeps, may_change, hidden,
     "output directory of bubblebed run", "", -1},
    {"diagnostics_interval", &Case::diagnostics_interval, run, "s", in_code(">= cfd_dt"), keeps,
     fixed, hidden, "simulated time between rows of diagnostics.csv", "", -1},
    {"checkpoint_interval", &Case::checkpoint_interval, run, "s", positive(), keeps, may_change,
     hidden, "simulated time between checkpoints", "", -1},
    {"threads", &Case::threads, run, "-", at_least(0), keeps, may_change, hidden, "OpenMP threads",
     "0 = all cores, fewer while other processes use some (a run's and a packing's, checked "
     "every second; a count in OMP_NUM_THREADS is kept); the results are the same for any "
     "count",
     -1},
    // [measures]
    {"probe_height", &Case::probe_height, measures, "m", in_code("in (0, domain_height)"), keeps,
     fixed, hidden, "height of the measuring line (solids fraction, pressure)",
     "45 mm, the experiment's", -1},
    {"bubble_porosity", &Case::bubble_porosity, measures, "-", open(0.0, 1.0), keeps, fixed,
     hidden, "eps_g above which a cell counts as bubble", "", -1},
    {"emulsion_porosity", &Case::emulsion_porosity, measures, "-",
     in_code("in (0, bubble_porosity)"), keeps, fixed, hidden,
     "eps_g below which a cell counts as emulsion in the gas-flux diagnostics", "[choice]", -1},
    {"bubble_interval", &Case::bubble_interval, measures, "s", in_code("0 or >= cfd_dt"), keeps,
     fixed, hidden,
     "simulated time between bubble censuses (RUN_DIR/bubbles.csv: the connected regions of "
     "grid porosity above bubble_porosity, tracked)",
     "0 = none", -1},
    {"bubble_min_cells", &Case::bubble_min_cells, measures, "-", at_least(1), keeps, fixed, hidden,
     "smallest bubble of the statistics, in grid cells",
     "4: a 2 x 2 block, the smallest region whose size the grid resolves [choice]", -1},
    {"minimum_fluidization_velocity", &Case::minimum_fluidization_velocity, measures, "m/s",
     non_negative(), keeps, fixed, hidden,
     "U_mf of the bubble correlations (Darton's excess gas U - U_mf)",
     "0 = Wen & Yu (1966) from the particles and the gas (0.51 m/s for the paper's); the model "
     "bed's own, from a U sweep, is about 0.75 m/s (docs/exercises/1_onset_of_bubbling.md) "
     "[choice]",
     -1},
    // [output]
    {"output_interval", &Case::output_interval, output, "s", in_code("0 or >= cfd_dt"), keeps,
     fixed, hidden,
     "simulated time between ParaView files (particles.pvd, fields.pvd)", "0 = none", -1},
    {"output_fields", &Case::output_fields, output, "",
     render_names("all, or a comma-separated list of"), keeps, fixed, hidden,
     "fields written to the series", "", -1},
    // [frames]
    {"frame_interval", &Case::frame_interval, frames, "s", in_code("0 or >= cfd_dt"), keeps, fixed,
     hidden, "simulated time between PNG frames", "0 = none", -1},
    {"frame_start", &Case::frame_start, frames, "s", in_code(">= 0, < end_time"), keeps, fixed,
     hidden, "time of the first PNG frame", "", -1},
    {"frame_end", &Case::frame_end, frames, "s", in_code("0 or > frame_start"), keeps, fixed,
     hidden, "time of the last PNG frame", "0 = to the end of the run", -1},
    {"frame_scenes", &Case::frame_scenes, frames, "", render_names("a comma-separated list of"),
     keeps, fixed, hidden, "frames drawn", "", -1},
    {"frame_colour", &Case::frame_colour, frames, "", render_names("one of"), keeps, fixed, hidden,
     "particle colour", "", -1},
    {"frame_width", &Case::frame_width, frames, "px", closed(64, 4096), keeps, fixed, hidden,
     "frame width", "", -1},
    {"frame_height", &Case::frame_height, frames, "px", closed(64, 4096), keeps, fixed, hidden,
     "frame height", "", -1},
    {"frame_view_height", &Case::frame_view_height, frames, "m", in_code("in [0, domain_height]"),
     keeps, fixed, hidden, "height of bed shown from the distributor up", "0 = the whole bed",
     -1},
    {"frame_speed_max", &Case::frame_speed_max, frames, "m/s", positive(), keeps, fixed, hidden,
     "top of the speed colour scale", "", -1},
    {"movie_fps", &Case::movie_fps, frames, "-", closed(0, 120), keeps, fixed, hidden,
     "frames per second of the animation", "0 = none", -1},
    {"movie_formats", &Case::movie_formats, frames, "",
     render_names("a comma-separated list of"), keeps, fixed, hidden,
     "animations of each scene (RUN_DIR/<scene>.<format>; mp4 and gif need ffmpeg on PATH)", "",
     -1},
    // [pack]
    {"pack_seed", &Case::pack_seed, pack, "-", at_least(0), changes, fixed, hidden,
     "random seed of the particle insertion", "", -1},
    {"pack_fill_fraction", &Case::pack_fill_fraction, pack, "-", open(0.0, 0.5), changes, fixed,
     hidden, "area fraction of the insertion region", "", -1},
    {"pack_ke_threshold", &Case::pack_ke_threshold, pack, "J", positive(), changes, fixed, hidden,
     "settled when the kinetic energy per particle is below", "", -1},
    {"pack_max_speed", &Case::pack_max_speed, pack, "m/s", non_negative(), changes, fixed, hidden,
     "speed cap while settling (gentle deposition)", "0 = free fall [choice]", -1},
    {"pack_min_time", &Case::pack_min_time, pack, "s", non_negative(), changes, fixed, hidden,
     "settle for at least", "", -1},
    {"pack_max_time", &Case::pack_max_time, pack, "s", in_code("> pack_min_time and finite"),
     changes, fixed, hidden, "fail if not settled after",
     "a limit: inf is an error", -1},
    {"pack_file", &Case::pack_file, pack, "", path(), keeps, may_change, hidden,
     "packed-state checkpoint file", "", -1},
};

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

bool Range::numeric() const { return kind != Kind::names && kind != Kind::path && kind != Kind::in_code; }

std::string Range::text() const {
  switch (kind) {
    case Kind::positive: return "> 0";
    case Kind::non_negative: return ">= 0";
    case Kind::at_least: return ">= " + number_text(lo);
    case Kind::open: return "in (" + number_text(lo) + ", " + number_text(hi) + ")";
    case Kind::open_closed: return "in (" + number_text(lo) + ", " + number_text(hi) + "]";
    case Kind::closed: return "in [" + number_text(lo) + ", " + number_text(hi) + "]";
    case Kind::names: return names ? names() : said;
    case Kind::path: return "a path";
    case Kind::in_code: return said;
  }
  return said;
}

bool Range::admits(double v) const {
  switch (kind) {
    case Kind::positive: return v > 0.0 && std::isfinite(v);
    case Kind::non_negative: return v >= 0.0 && std::isfinite(v);
    case Kind::at_least: return v >= lo && std::isfinite(v);
    case Kind::open: return v > lo && v < hi;
    case Kind::open_closed: return v > lo && v <= hi;
    case Kind::closed: return v >= lo && v <= hi;
    default: return true;
  }
}

const std::vector<SectionFacts>& case_sections() { return kSections; }

const SectionFacts& section_facts(Section s) {
  for (const SectionFacts& f : kSections)
    if (f.section == s) return f;
  throw std::out_of_range("section_facts: a section without facts");
}

const SectionFacts* find_section(const std::string& name) {
  for (const SectionFacts& f : kSections)
    if (name == f.name) return &f;
  return nullptr;
}

const std::vector<CaseKey>& case_keys() { return kKeys; }

const CaseKey* find_case_key(const std::string& name) {
  for (const CaseKey& k : kKeys)
    if (name == k.name) return &k;
  return nullptr;
}

const CaseKey& case_key(const std::string& name) {
  if (const CaseKey* k = find_case_key(name)) return *k;
  throw std::out_of_range("case_key: no key " + name);
}

std::string key_help(const CaseKey& k, const std::string& names) {
  std::string help = k.what;
  if (*k.unit) help += std::string(" [") + k.unit + "]";
  const std::string range = k.range.text();
  if (k.range.kind == Range::Kind::names)
    help += ": " + range + (names.empty() ? "" : " " + names);
  else if (k.range.kind != Range::Kind::path)
    help += ", " + range;
  if (*k.note) help += std::string("; ") + k.note;
  return help;
}

std::string key_value_text(const CaseKey& k, const Case& c) {
  return std::visit(
      [&](auto m) -> std::string {
        const auto& v = c.*m;
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>)
          return '"' + v + '"';
        else if constexpr (std::is_floating_point_v<T>)
          return shortest_text(v);
        else
          return std::to_string(v);
      },
      k.member);
}

}  // namespace bubblebed
