#include "app/bench/lammps_inputs.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "solver/util/durable_file.hpp"

namespace bubblebed {
namespace {

std::string data_file(const Case& c, const Spheres& s) {
  std::ostringstream f;
  f.precision(17);
  f << "bubblebed: the settled spheres of the case\n\n"
    << s.size() << " atoms\n1 atom types\n\n"
    << "0 " << c.domain_width << " xlo xhi\n0 " << c.domain_height << " ylo yhi\n0 " << c.plate_gap
    << " zlo zhi\n\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < s.size(); ++i)
    f << i + 1 << " 1 " << c.particle_diameter << " " << c.particle_density << " " << s.x[i] << " "
      << s.y[i] << " " << s.z[i] << "\n";
  return f.str();
}

// "Kn Kt gamma_n gamma_t xmu 1" of a contact.
std::string law(const SpringDashpot& k) {
  char line[200];
  std::snprintf(line, sizeof line, "%.17g %.17g %.17g %.17g %.17g 1", k.kn, k.kt, k.eta_n / k.m_eff,
                k.eta_t / k.m_eff, k.friction);
  return line;
}

std::string input_script(const Case& c, const ModuleParameters& m, long steps) {
  const std::string wall = "wall/gran hooke/history " + law(m.derived.wall);
  std::ostringstream f;
  f.precision(17);
  f << "# the settled bed of bubblebed's sphere mode, its DEM alone (no gas)\n"
    << "units si\natom_style sphere\nboundary f f f\ncomm_modify vel yes\n"
    << "read_data bed.data\n"
    << "pair_style gran/hooke/history " << law(m.derived.pair) << "\npair_coeff * *\n"
    << "neighbor " << c.neighbour_skin * c.particle_diameter << " bin\n"
    << "neigh_modify delay 0 every 1 check yes\n"
    << "fix wx all " << wall << " xplane 0 " << c.domain_width << "\n"
    << "fix wy all " << wall << " yplane 0 " << c.domain_height << "\n"
    << "fix wz all " << wall << " zplane 0 " << c.plate_gap << "\n"
    << "fix move all nve/sphere\n"
    << "fix down all gravity " << c.gravity << " vector 0 -1 0\n"
    << "timestep " << m.derived.dem_substep << "\nthermo " << steps << "\n"
    << "run " << steps << "\n";
  return f.str();
}

}  // namespace

void write_lammps_inputs(const Case& c, const ModuleParameters& m, const Spheres& s, long steps,
                         const std::string& dir) {
  std::filesystem::create_directories(dir);
  write_file_durably(dir + "/bed.data", data_file(c, s), "LAMMPS data file");
  write_file_durably(dir + "/in.bed", input_script(c, m, steps), "LAMMPS input");
}

}  // namespace bubblebed
