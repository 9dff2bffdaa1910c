// The bubble and flow measures on synthetic fields with known answers
// (measures/bubbles.hpp, gas_flux.hpp, circulation.hpp).
#include <gtest/gtest.h>

#include "solver/dem/particles.hpp"
#include "solver/measures/bubbles.hpp"
#include "solver/measures/circulation.hpp"
#include "solver/measures/gas_flux.hpp"

using namespace bubblebed;

namespace {

// The paper's grid with a bubble: eps = 0.95 in columns 5-9 (5 of 20) of
// rows 8-12, the emulsion at 0.475 elsewhere below row 40, gas above.
CellField bubbly(const Grid& g) {
  CellField eps(g, 0.475);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      if (j >= 40) eps(i, j) = 1.0;
      if (j >= 8 && j <= 12 && i >= 5 && i <= 9) eps(i, j) = 0.95;
    }
  return eps;
}

}  // namespace

TEST(BubbleMeasures, ChordFractionAndAreaOfAKnownBubble) {
  const Grid g(20, 108, 0.09, 0.5);
  const CellField eps = bubbly(g);
  // the line through the middle of row 10: 5 of 20 columns in the bubble
  EXPECT_DOUBLE_EQ(bubble_chord_fraction(g, eps, g.y_centre(10), 0.8), 0.25);
  // between rows 12 and 13, a quarter of the way up: 0.75 0.95 + 0.25 0.475 > 0.8
  EXPECT_DOUBLE_EQ(bubble_chord_fraction(g, eps, g.y_centre(12) + 0.25 * g.dy, 0.8), 0.25);
  // three quarters of the way: 0.25 0.95 + 0.75 0.475 < 0.8
  EXPECT_DOUBLE_EQ(bubble_chord_fraction(g, eps, g.y_centre(12) + 0.75 * g.dy, 0.8), 0.0);
  // 25 bubble cells below the bed surface at row 40
  EXPECT_NEAR(bubble_area(g, eps, 0.8, g.y_face(40)), 25 * g.cell_volume(), 1e-15);
}

TEST(BubbleMeasures, GasFluxSplitsTheSuperficialVelocityByRegion) {
  const Grid g(20, 108, 0.09, 0.5);
  const CellField eps = bubbly(g);
  // interstitial v such that eps v = 0.3 m/s in the emulsion faces and
  // 2.0 m/s through the bubble's faces (face row 10, between rows 9, 10)
  YFaceField v(g);
  for (int i = 0; i < g.nx; ++i) {
    const double e = 0.5 * (eps(i, 9) + eps(i, 10));
    v(i, 10) = (i >= 5 && i <= 9 ? 2.0 : 0.3) / e;
  }
  const GasFluxByRegion f = gas_flux_by_region(g, eps, v, g.y_face(10), 0.6, 0.8);
  EXPECT_NEAR(f.emulsion, 15.0 / 20.0 * 0.3, 1e-15);
  EXPECT_NEAR(f.bubble, 5.0 / 20.0 * 2.0, 1e-15);
  EXPECT_EQ(f.intermediate, 0.0);
  EXPECT_NEAR(f.total(), 0.725, 1e-15);
}

TEST(BubbleMeasures, CirculationIsUpInTheMiddleDownAtTheWalls) {
  Particles p;
  p.resize(6);
  const double W = 0.09;
  // centre fifth (0.4-0.6 W): +0.2 and +0.4; wall fifths: -0.1 and -0.3;
  // one between (0.3 W) and one above the lower bed, both not counted
  p.x = {0.5 * W, 0.45 * W, 0.1 * W, 0.9 * W, 0.3 * W, 0.5 * W};
  p.y = {0.05, 0.02, 0.03, 0.07, 0.05, 0.12};
  p.vy = {0.2, 0.4, -0.1, -0.3, 5.0, 5.0};
  EXPECT_NEAR(circulation_index(p, W), 0.3 - (-0.2), 1e-15);
  p.y.assign(6, 0.2);  // nothing in the lower bed
  EXPECT_EQ(circulation_index(p, W), 0.0);
}
