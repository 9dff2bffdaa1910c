// The DEM engine (dem/dem.hpp) applies the contact law of
// laws/contact_law.hpp with the right signs and magnitude, for a pair and
// for a wall.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/config/case.hpp"
#include "solver/dem/dem.hpp"
#include "solver/dem/particles.hpp"
#include "solver/laws/contact_law.hpp"
#include "solver/run/module_parameters.hpp"
#include "tests/solver/default_particle.hpp"

using namespace bubblebed;

namespace {

using namespace test;

int index_of(const Particles& p, int id) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id[i] == id) return static_cast<int>(i);
  return -1;
}

}  // namespace

// The engine applies those forces with the right signs: two overlapping
// particles closing at v_rel are pushed apart by k_n delta + eta_n rate
// (eta_n of m_eff = m/2), and a particle pressed into the floor is pushed up
// by k_n delta + eta_n rate (eta_n of m_eff = m), where rate is the
// semi-implicit end-of-step approach rate (v - h k delta) / (1 + h eta),
// h = dt / (2 m_eff). Velocities in the force are the half-step ones, which
// equal the initial ones when the old forces are zero.
TEST(DemEngine, ContactForcesPushApartWithTheLawsMagnitude) {
  Case c;
  c.gravity = 0.0;
  c.domain_width = c.domain_height = 0.02;
  const double d = c.particle_diameter, r = 0.5 * d, dt = 1e-9;
  {
    Dem dem(module_parameters(c).dem, 2);
    Particles p;
    p.resize(2);
    p.x = {0.01 - 0.5 * d + 5e-6, 0.01 + 0.5 * d - 5e-6};
    p.y = {0.01, 0.01};
    p.vx = {0.1, -0.1};
    dem.step(p, dt);
    const int a = index_of(p, 0), b = index_of(p, 1);
    const double delta = d - (p.x[b] - p.x[a]);
    const double eta = normal_damping(kKn, c.restitution, kPairMass), h = 0.5 * dt / kPairMass;
    const double fn = kKn * delta + eta * (0.2 - h * kKn * delta) / (1.0 + h * eta);
    EXPECT_GT(delta, 0.0);
    EXPECT_NEAR(p.fx[a], -fn, 1e-9 * fn);
    EXPECT_NEAR(p.fx[b], fn, 1e-9 * fn);
    EXPECT_NEAR(p.fy[a], 0.0, 1e-12 * fn);
  }
  {
    Dem dem(module_parameters(c).dem, 1);
    Particles p;
    p.resize(1);
    p.x = {0.01};
    p.y = {r - 5e-6};
    p.vy = {-0.1};
    dem.step(p, dt);
    const double delta = r - p.y[0];
    const double eta = normal_damping(kKn, c.restitution, kMass), h = 0.5 * dt / kMass;
    const double fn = kKn * delta + eta * (0.1 - h * kKn * delta) / (1.0 + h * eta);
    EXPECT_NEAR(p.fy[0], fn, 1e-9 * fn);
    EXPECT_NEAR(p.fx[0], 0.0, 1e-12 * fn);
  }
}
