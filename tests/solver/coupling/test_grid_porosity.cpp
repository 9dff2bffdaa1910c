// The grid porosity of eq (11) and the mean particle velocity per cell
// (grid_porosity.hpp): the solid area is conserved (the cells hold exactly
// N pi r^2, discs at walls, edges and corners included), every share is
// non-negative, eq (11) holds per cell, and a bed moving as one has that
// velocity in every occupied cell.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/coupling/grid_porosity.hpp"

using namespace bubblebed;

TEST(GridPorosity, ConservesTheSolidAreaAndAppliesEq11) {
  const Grid g(20, 108, 0.09, 0.5);
  const double d = 1.545e-3, r = 0.5 * d;
  Particles p;
  p.resize(3000);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(0.0, g.width), uy(0.0, 0.2);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = ux(rng);
    p.y[i] = uy(rng);
    p.vx[i] = 0.3;
    p.vy[i] = -0.2;
  }
  // some exactly on cell lines and corners, touching lines, and at walls
  p.x[0] = 4 * g.dx;
  p.x[1] = 4 * g.dx + r;  // tangent to the lines x = 4 dx and y = 7 dy
  p.y[1] = 7 * g.dy - r;
  p.x[2] = 0.0;
  p.y[2] = 0.0;
  p.x[3] = g.width - 0.2 * r;
  GridPorosity gp(g, d, 0.475);
  gp.compute(p);
  double total = 0.0;
  for (std::size_t k = 0; k < gp.solid_area().size(); ++k) {
    total += gp.solid_area()[k];
    const double solid_2d = 1.0 - gp.area_porosity()[k];
    const double eq11 = 1.0 - 2.0 / std::sqrt(M_PI * std::sqrt(3.0)) * std::pow(solid_2d, 1.5);
    EXPECT_NEAR(gp.porosity()[k], std::max(eq11, 0.475), 1e-14);
    if (gp.solid_area()[k] > 0.0) {
      EXPECT_NEAR(gp.particle_u()[k], 0.3, 1e-14);
      EXPECT_NEAR(gp.particle_v()[k], -0.2, 1e-14);
    }
  }
  EXPECT_NEAR(total / (p.size() * M_PI * r * r), 1.0, 1e-12);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (double w : gp.shares(i).w) ASSERT_GE(w, 0.0) << "particle " << i;
}

// The sphere mode (slab_depth = D; the particles the spheres' projections
// on the plane, their z irrelevant): the cells hold exactly N (4/3) pi r^3
// of sphere volume, eps = 1 - (solid volume) / (dx dy D) with no transform,
// and a bed moving as one has its velocity in every occupied cell. A
// simple cubic column of spheres of spacing a = d filling the gap, five
// deep, in the middle of a cell: eps = 1 - 5 (pi/6) d^3 / (dx dy D).
TEST(GridPorosity, SpheresConserveTheirVolumeInTheSlabsCells) {
  const Grid g(20, 108, 0.09, 0.5);
  const double d = 1.545e-3, r = 0.5 * d, D = 0.008;
  Particles s;
  s.resize(3000);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> ux(0.0, g.width), uy(0.0, 0.2);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.x[i] = ux(rng);
    s.y[i] = uy(rng);
    s.vx[i] = 0.3;
    s.vy[i] = -0.2;
  }
  s.x[0] = 4 * g.dx;  // on a corner of four cells
  s.y[0] = 7 * g.dy;
  GridPorosity gp(g, d, 0.0, &porosity_3d_from_2d, D);
  gp.compute(s);
  double total = 0.0;
  for (std::size_t k = 0; k < gp.solid_area().size(); ++k) {
    total += gp.solid_area()[k];
    EXPECT_NEAR(gp.porosity()[k], 1.0 - gp.solid_area()[k] / (g.dx * g.dy * D), 1e-14);
    if (gp.solid_area()[k] > 0.0) {
      EXPECT_NEAR(gp.particle_u()[k], 0.3, 1e-14);
    }
  }
  EXPECT_NEAR(total / (s.size() * 4.0 / 3.0 * M_PI * r * r * r), 1.0, 1e-12);
  Particles column;  // five spheres one behind the other, z = (k + 1/2) d
  column.resize(5);
  for (int k = 0; k < 5; ++k) {
    column.x[k] = 10.5 * g.dx;
    column.y[k] = 30.5 * g.dy;
  }
  gp.compute(column);
  EXPECT_NEAR(gp.porosity()[10 + 20 * 30], 1.0 - 5.0 * M_PI / 6.0 * d * d * d / (g.dx * g.dy * D),
              1e-14);
}
