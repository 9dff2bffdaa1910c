// Starting states of the sphere mode's tests: a case's slab, one sphere at
// rest on a wall under a pressing force, a loose random cloud.
#pragma once

#include <cmath>

#include "solver/config/case.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/spheres/spheres.hpp"
#include "solver/util/random.hpp"

namespace bubblebed::test {

// A free-space case: a cube of side `side` (m), no gravity.
inline Case sphere_box(double side) {
  Case c;
  c.gravity = 0.0;
  c.domain_width = c.domain_height = c.plate_gap = side;
  return c;
}

inline double sphere_mass(const Case& c) {
  return c.particle_density * M_PI * std::pow(c.particle_diameter, 3) / 6.0;
}

// One sphere at (x, y, z) with velocity v, pressed onto wall `w` (spheres/slab.hpp's
// order: 2 the floor, 4 the back plate) by the force `press` (N): placed at
// the overlap where the wall's spring holds it, the wall force of that rest
// as its last evaluation. With press = m g on the floor, gravity presses it.
inline Spheres sphere_on_wall(const Case& c, int w, double press, double x, double y, double z,
                              double vx, double vy, double vz, bool gravity_presses) {
  const double r = 0.5 * c.particle_diameter, sink = press / c.spring_stiffness;
  Spheres s;
  s.resize(1);
  s.x = {x};
  s.y = {y};
  s.z = {z};
  if (w == 2) s.y = {r - sink};
  if (w == 4) s.z = {r - sink};
  s.vx = {vx};
  s.vy = {vy};
  s.vz = {vz};
  (w == 2 ? s.fy : s.fz) = {press};
  if (!gravity_presses) (w == 2 ? s.fy_ext : s.fz_ext) = {-press};
  return s;
}

// n spheres at random non-overlapping lattice sites of the slab's lower
// part, random velocities up to 0.5 m/s per component.
inline Spheres random_cloud(const Case& c, int n, std::uint64_t seed) {
  const double d = c.particle_diameter, spacing = 1.2 * d;
  const int nx = static_cast<int>(c.domain_width / spacing);
  const int nz = static_cast<int>(c.plate_gap / spacing);
  Random rng(seed);
  Spheres s;
  s.resize(n);
  for (int i = 0; i < n; ++i) {
    s.x[i] = (i % nx + 0.5) * spacing + rng.uniform(-0.05, 0.05) * d;
    s.z[i] = ((i / nx) % nz + 0.5) * spacing + rng.uniform(-0.05, 0.05) * d;
    s.y[i] = (i / (nx * nz) + 0.5) * spacing + rng.uniform(-0.05, 0.05) * d;
    s.vx[i] = rng.uniform(-0.5, 0.5);
    s.vy[i] = rng.uniform(-0.5, 0.5);
    s.vz[i] = rng.uniform(-0.5, 0.5);
  }
  return s;
}

}  // namespace bubblebed::test
