// The sphere's volume in the columns of a grid (coupling/sphere_overlap.hpp)
// against the cap formula and against the quadrant volumes integrated at 30
// digits with mpmath (the double integral of the chord 2 sqrt(R^2 - x^2 -
// y^2) over x < a, y < b, split at the slices' kinks), for the paper's
// particle, R = 0.7725 mm; and the shares of a sphere in the columns it
// crosses, which sum to 1.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/coupling/sphere_overlap.hpp"

using namespace bubblebed;

namespace {

constexpr double kR = 0.7725e-3;
const double kVolume = 4.0 / 3.0 * M_PI * kR * kR * kR;

}  // namespace

// A cap of height h = R + a: pi h^2 (3 R - h) / 3; half the sphere at a = 0.
TEST(SphereOverlap, LeftOfALineIsACap) {
  EXPECT_NEAR(sphere_volume_left_of(kR, 0.0), 0.5 * kVolume, 1e-15 * kVolume);
  const double h = kR + 0.3e-3;
  EXPECT_NEAR(sphere_volume_left_of(kR, 0.3e-3), M_PI * h * h * (3.0 * kR - h) / 3.0,
              1e-15 * kVolume);
  EXPECT_EQ(sphere_volume_left_of(kR, -kR), 0.0);
  EXPECT_NEAR(sphere_volume_left_of(kR, 2.0 * kR), kVolume, 1e-15 * kVolume);
}

TEST(SphereOverlap, QuadrantVolumesEqualTheMpmathIntegrals) {
  struct Case {
    double a, b, fraction;  // m, m, of the sphere's volume (mpmath, 30 digits)
  };
  const Case cases[] = {{0.3e-3, 0.2e-3, 0.52944175243318295941},
                        {-0.5e-3, 0.1e-3, 0.052567230664063793252},
                        {0.6e-3, -0.4e-3, 0.14592914786937815867},
                        {-0.2e-3, -0.3e-3, 0.062985575126994638748},
                        {0.0, 0.0, 0.25},
                        {0.7e-3, 0.75e-3, 0.99297055965555965977},
                        {-0.7e-3, 0.7e-3, 0.0063993653119756907344}};
  for (const Case& c : cases)
    EXPECT_NEAR(sphere_volume_quadrant(kR, c.a, c.b) / kVolume, c.fraction, 1e-13)
        << "a = " << c.a << ", b = " << c.b;
  // the quadrant's symmetry in a and b, and its limits
  EXPECT_NEAR(sphere_volume_quadrant(kR, 0.2e-3, 0.3e-3),
              sphere_volume_quadrant(kR, 0.3e-3, 0.2e-3), 1e-13 * kVolume);
  EXPECT_NEAR(sphere_volume_quadrant(kR, 0.3e-3, 1.0), sphere_volume_left_of(kR, 0.3e-3),
              1e-15 * kVolume);
  EXPECT_EQ(sphere_volume_quadrant(kR, 0.3e-3, -kR), 0.0);
}

// A sphere at a corner of four 4.5 mm columns: its shares are the quadrant
// volumes' inclusion-exclusion, sum to 1, and agree with the cap where it
// crosses one line only.
TEST(SphereOverlap, SharesOfTheColumnsSumToOneAndFollowTheVolumes) {
  const BinAxis ax{0.0, 4.5e-3, 20}, ay{0.0, 4.5e-3, 100};
  const double x_line = 9.0e-3, y_line = 27.0e-3;
  const DiscShares corner = sphere_shares(kR, x_line - 0.3e-3, y_line + 0.2e-3, ax, ay);
  EXPECT_EQ(corner.i0, 1);
  EXPECT_EQ(corner.j0, 5);
  EXPECT_NEAR(corner.w[0], sphere_volume_quadrant(kR, 0.3e-3, -0.2e-3) / kVolume, 1e-14);
  EXPECT_NEAR(corner.w[0] + corner.w[1] + corner.w[2] + corner.w[3], 1.0, 1e-14);
  const DiscShares edge = sphere_shares(kR, x_line + 0.5e-3, 38.25e-3, ax, ay);
  EXPECT_NEAR(edge.w[0], sphere_volume_left_of(kR, -0.5e-3) / kVolume, 1e-15);
  EXPECT_NEAR(edge.w[1], 1.0 - edge.w[0], 1e-15);
  EXPECT_EQ(edge.w[2], 0.0);
  const DiscShares inside = sphere_shares(kR, 11.0e-3, 38.25e-3, ax, ay);
  EXPECT_EQ(inside.w[0], 1.0);
}
