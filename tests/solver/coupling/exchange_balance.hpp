// Newton's third law for the coupled scheme: `steps` steps of sim, each
// checked so that what the gas takes sums to what the particles take, to
// round-off (1e-12 of the drag's size).
#pragma once

#include <gtest/gtest.h>

#include <cmath>

#include "solver/run/simulation.hpp"

namespace bubblebed::test {

inline void expect_exchange_balanced(Simulation& sim, int steps) {
  for (int k = 0; k < steps; ++k) {
    sim.step();
    const MomentumExchange& e = sim.coupling().exchange();
    const double scale = std::hypot(e.particle_drag_x, e.particle_drag_y);
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(std::abs(e.imbalance_x()), 1e-12 * scale) << "step " << k;
    EXPECT_LT(std::abs(e.imbalance_y()), 1e-12 * scale) << "step " << k;
  }
}

}  // namespace bubblebed::test
