#include "solver/config/startup_report.hpp"

#include <algorithm>
#include <cstdio>

namespace bubblebed {

void report_derived(const Case& c, const Derived& d, std::ostream& out) {
  const double tc = std::min(d.contact_time_pair, d.contact_time_wall);
  char line[256];
  std::snprintf(line, sizeof line,
                "particle mass %.4e kg, inertia %.4e kg m2; contact time t_c = %.4e s "
                "(pair), %.4e s (wall)\n",
                d.mass, d.inertia, d.contact_time_pair, d.contact_time_wall);
  out << line;
  std::snprintf(line, sizeof line,
                "DEM substep %.4e s = t_c/%.1f (%d substeps per CFD step of %.2e s)\n",
                d.dem_substep, tc / d.dem_substep, d.dem_substeps, c.cfd_dt);
  out << line;
}

void report_grid(const Case& c, std::ostream& out) {
  const double dx = c.domain_width / c.grid_nx, dy = c.domain_height / c.grid_ny;
  const bool spheres = c.particles == "spheres";
  const double depth = c.domain_depth * c.particle_diameter;
  char line[300];
  std::snprintf(line, sizeof line,
                "gas grid %d x %d, cells %.3g x %.3g mm = %.2f x %.2f d_p; depth %.3g mm%s; "
                "coupling %s; kernel l = %.3g mm, lambda %.3g\n",
                c.grid_nx, c.grid_ny, 1e3 * dx, 1e3 * dy, dx / c.particle_diameter,
                dy / c.particle_diameter, 1e3 * (spheres ? c.plate_gap : depth),
                spheres ? ", the plates' gap" : "",
                c.coupling.c_str(), 1e3 * c.kernel_length * c.particle_diameter, c.kernel_lambda);
  out << line;
  // cells of about 3 d_p or larger (docs/model.md#pitfalls)
  if (std::min(dx, dy) < 2.5 * c.particle_diameter)
    out << "warning: gas cells smaller than 2.5 d_p: the grid porosity and beta become noisy "
           "(about 3 d_p keeps them smooth: docs/model.md#the-choices-the-paper-leaves-open)\n";
}

}  // namespace bubblebed
