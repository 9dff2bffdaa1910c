// The sphere mode's spheres as the 2D gas, the interaction and the measures
// see them (docs/model.md#the-sphere-mode): each sphere's centre and velocity
// in the (x, y) plane of the grid, and back, the gas's force on it.
//
// The gas has no velocity across the gap, so the drag across it is the drag
// law's at rest gas: F_z = -K_i w_i, with K_i the particle's drag over its
// slip in the plane (InteractionScheme::drag_coefficients()). The pressure
// does not vary across the gap: no pressure force along z.
#pragma once

#include <cstddef>
#include <vector>

#include "solver/dem/particles.hpp"
#include "solver/spheres/spheres.hpp"

namespace bubblebed {

// The plane's particles of the spheres, in the spheres' order; `plane` is
// sized on its first use and then reused (no allocation in the time loop).
inline void project_onto_plane(const Spheres& s, Particles& plane) {
  const std::size_t n = s.size();
  if (plane.size() != n) plane.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    plane.x[i] = s.x[i];
    plane.y[i] = s.y[i];
    plane.vx[i] = s.vx[i];
    plane.vy[i] = s.vy[i];
    plane.omega[i] = s.wz[i];
    plane.id[i] = s.id[i];
  }
}

// The gas's force on each sphere, held over the DEM substeps [N]: the
// plane's fx_ext, fy_ext and the drag across the gap, -K_i w_i.
inline void take_gas_forces(const Particles& plane, const std::vector<double>& drag_coefficient,
                            Spheres& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.fx_ext[i] = plane.fx_ext[i];
    s.fy_ext[i] = plane.fy_ext[i];
    s.fz_ext[i] = -drag_coefficient[i] * s.vz[i];
  }
}

}  // namespace bubblebed
