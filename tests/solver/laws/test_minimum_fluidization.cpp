// Wen & Yu's minimum fluidization velocity (laws/minimum_fluidization.hpp).
#include <gtest/gtest.h>

#include "solver/laws/minimum_fluidization.hpp"

using namespace bubblebed;

// Small particles: the Carman-Kozeny limit d^2 (rho_p - rho_g) g / (1650 mu)
// (Kunii & Levenspiel 1991, eq. 3.25; 1650 is 2 x 33.7 / 0.0408 = 1652
// rounded, hence 0.3%), here 50 um sand in air.
TEST(MinimumFluidization, TendsToTheSmallParticleLimit) {
  const double d = 50e-6, rho_g = 1.2, rho_p = 2600.0, mu = 1.8e-5, g = 9.81;
  const double limit = d * d * (rho_p - rho_g) * g / (1650.0 * mu);
  EXPECT_NEAR(wen_yu_minimum_fluidization(d, rho_g, rho_p, mu, g), limit, 3e-3 * limit);
}

// The paper's particles, by hand: Ar = 1.8407e5, Re_mf = 59.28, U_mf = 0.510 m/s.
TEST(MinimumFluidization, ThePapersParticles) {
  const double d = 1.545e-3, rho_g = 1.28, rho_p = 1150.0, mu = 1.7e-5, g = 9.81;
  EXPECT_NEAR(archimedes_number(d, rho_g, rho_p, mu, g), 1.8407e5, 0.001e5);
  EXPECT_NEAR(wen_yu_minimum_fluidization(d, rho_g, rho_p, mu, g), 0.510, 0.001);
}
