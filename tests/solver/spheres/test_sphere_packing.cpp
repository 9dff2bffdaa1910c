// The packed bed of the sphere mode's case, the experiment's 39 g (17,562
// spheres of 1.545 mm) between plates 8 mm apart (docs/model.md#the-sphere-mode),
// against the mass balance: the bed's height h holds their volume
// N (pi/6) d^3 at a mean solids fraction phi over the slab W x D, so
//   h = N (pi/6) d^3 / (W D phi).
// A random packing of equal spheres lies between random loose packing,
// phi = 0.555 (Onoda & Liniger, Phys. Rev. Lett. 64 (1990) 2727: the
// loosest stable one), and random close packing, phi = 0.64 (Scott &
// Kilgour, J. Phys. D 2 (1969) 863), so h lies in 0.0736-0.0849 m; the
// plates loosen the layers next to them, so the loose end is expected. The
// experiment's bed packs to about 0.08 m. At rest the walls carry the weight
// N m g (static equilibrium), every sphere is inside the slab and the largest
// overlap is small.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "solver/coupling/sphere_projection.hpp"
#include "solver/measures/bed_height.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/run/sphere_packing.hpp"

using namespace bubblebed;

namespace {

Case experiment_slab() {  // cases/vanwachem2001_3d.toml
  Case c;
  c.particles = "spheres";
  c.particle_count = 17562;
  c.plate_gap = 0.008;
  c.pack_fill_fraction = 0.3;
  c.pack_max_speed = 0.3;
  return c;
}

// h of the mass balance at the mean solids fraction phi, m.
double height_at(const Case& c, double phi) {
  const double volume = c.particle_count * M_PI / 6.0 * std::pow(c.particle_diameter, 3);
  return volume / (c.domain_width * c.plate_gap * phi);
}

}  // namespace

TEST(SpherePacking, TheExperimentsBedPacksBetweenLooseAndClosePacking) {
  const Case c = experiment_slab();
  const ModuleParameters m = module_parameters(c);
  Spheres s = insert_random_spheres(m.packing, c.plate_gap);
  ASSERT_EQ(s.size(), 17562u);
  SphereDem dem(m.spheres, s.size());
  const SettleResult res = settle_spheres(m.packing, dem, s, nullptr);
  ASSERT_TRUE(res.settled) << "KE/particle " << res.kinetic_per_particle;
  Particles plane;
  project_onto_plane(s, plane);
  const double r = 0.5 * c.particle_diameter;
  const double h = bed_height_percentile(plane, r, 0.99);
  std::cout << "packed height " << h << " m (99%), mean solids fraction " << height_at(c, 1.0) / h
            << "; loose packing " << height_at(c, 0.555) << " m, close packing "
            << height_at(c, 0.64) << " m; largest overlap "
            << 100 * dem.max_overlap(s) / c.particle_diameter << "% of d_p, settled in " << res.time
            << " s\n";
  EXPECT_GE(h, height_at(c, 0.64));
  EXPECT_LE(h, height_at(c, 0.555));
  EXPECT_LT(dem.max_overlap(s), 0.02 * c.particle_diameter);
  // Static equilibrium: pair forces cancel, the six walls push up by N m g.
  const double mass = c.particle_density * M_PI / 6.0 * std::pow(c.particle_diameter, 3);
  const double weight = s.size() * mass * c.gravity;
  double wall_up = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) wall_up += s.fy[i];
  EXPECT_NEAR(wall_up, weight, 0.01 * weight);
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_GT(s.x[i], 0.0);
    ASSERT_LT(s.x[i], c.domain_width);
    ASSERT_GT(s.y[i], 0.0);
    ASSERT_GT(s.z[i], 0.0);
    ASSERT_LT(s.z[i], c.plate_gap);
  }
}
