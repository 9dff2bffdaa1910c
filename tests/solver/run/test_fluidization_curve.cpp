// The fluidization curve (run/fluidization_curve.hpp) on the paper's bed:
// above minimum fluidization the time-averaged pressure drop of the
// classic coupled scheme equals the bed's buoyant weight per area,
// N m g (1 - rho_g/rho_p) / (W depth) (momentum conservation: the gas
// carries the bed). A cheap check of the plateau, at the paper's U =
// 0.9 m/s, reached in steps from a fixed bed; the whole curve, both
// schemes, is a study: `bubblebed study fluidization [--coupling coupled]`
// (README, "Validation").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/config/derived.hpp"
#include "solver/run/fluidization_curve.hpp"
#include "solver/run/simulation.hpp"
#include "tests/solver/run/test_bed_support.hpp"

using namespace bubblebed;

// The tolerance: at U = 0.9 m/s the means of eight consecutive 0.8 s
// windows of the coupled plateau were 0.993-1.009 of the weight, mean 1.003,
// standard deviation 0.62% (`bubblebed study fluidization --coupling
// coupled --threads 1 --steps 0.2:0.05:0,0.6:0.2:0,0.9:0.2:0.8` and seven
// more `0.9:0:0.8`, 6.85 s simulated; README): 2% is three of them.
TEST(FluidizationCurve, CoupledSchemePlateauIsTheBuoyantWeight) {
  Case c = bed_test::full_bed_case();
  c.coupling = "coupled";
  c.inlet_velocity = 0.2;
  Simulation sim(module_parameters(c), bed_test::packed(c));
  const double weight = buoyant_weight_per_area(module_parameters(c));
  const auto curve = fluidization_curve(sim, {{0.2, 0.05, 0.05}, {0.6, 0.2, 0.0}, {0.9, 0.2, 0.8}});
  for (const FluidizationPoint& p : curve)
    if (!std::isnan(p.dp_mean))
      std::printf("  U = %.2f m/s: dp = %7.1f Pa (std %5.1f) = %.3f of the weight %.1f Pa\n",
                  p.velocity, p.dp_mean, p.dp_std, p.dp_mean / weight, weight);
  EXPECT_NEAR(curve.back().dp_mean, weight, 0.02 * weight);
  // the fixed bed below minimum fluidization carries less than the weight
  EXPECT_LT(curve.front().dp_mean, 0.5 * weight);
}

// Overlapped steps (the gas one CFD step behind the particles) keep the
// momentum balance of the time means: the same plateau, the same
// tolerance.
TEST(FluidizationCurve, OverlappedStepsKeepThePlateauAtTheBuoyantWeight) {
  Case c = bed_test::full_bed_case();
  c.coupling = "coupled";
  c.step_order = "overlapped";
  c.inlet_velocity = 0.2;
  Simulation sim(module_parameters(c), bed_test::packed(c));
  const double weight = buoyant_weight_per_area(module_parameters(c));
  const auto curve = fluidization_curve(sim, {{0.2, 0.05, 0.05}, {0.6, 0.2, 0.0}, {0.9, 0.2, 0.8}});
  std::printf("  overlapped, U = 0.9 m/s: dp = %.1f Pa = %.3f of the weight\n",
              curve.back().dp_mean, curve.back().dp_mean / weight);
  EXPECT_NEAR(curve.back().dp_mean, weight, 0.02 * weight);
}
