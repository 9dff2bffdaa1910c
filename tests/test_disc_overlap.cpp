// Exact disc-rectangle overlap areas (disc_overlap.hpp) against an
// independent numerical integration and against conservation: the shares
// of a disc over the cells of a grid sum to its area.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "disc_overlap.hpp"

using namespace bubblebed;

namespace {

// Area of the disc (r, centre origin) in [x0, x1] x [y0, y1] by composite
// Gauss-Legendre over x of the clipped chord, after substituting
// x = r sin(theta) (smooth integrand).
double overlap_by_quadrature(double r, double x0, double x1, double y0, double y1) {
  const double t0 = std::asin(std::clamp(x0 / r, -1.0, 1.0));
  const double t1 = std::asin(std::clamp(x1 / r, -1.0, 1.0));
  const double xg[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, wg[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  const int n = 20000;
  const double h = (t1 - t0) / n;
  double sum = 0.0;
  for (int k = 0; k < n; ++k)
    for (int g = 0; g < 3; ++g) {
      const double t = t0 + (k + 0.5) * h + 0.5 * h * xg[g];
      const double s = r * std::cos(t);
      const double len = std::max(0.0, std::min(s, y1) - std::max(-s, y0));
      sum += 0.5 * h * wg[g] * len * r * std::cos(t);
    }
  return sum;
}

}  // namespace

TEST(DiscOverlap, RectanglesMatchNumericalIntegration) {
  const double r = 0.7725e-3;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.2 * r, 1.2 * r);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    double x0 = u(rng), x1 = u(rng), y0 = u(rng), y1 = u(rng);
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    const double exact = disc_rectangle_overlap(r, 0.0, 0.0, x0, x1, y0, y1);
    const double numeric = overlap_by_quadrature(r, x0, x1, y0, y1);
    worst = std::max(worst, std::abs(exact - numeric) / (M_PI * r * r));
  }
  EXPECT_LT(worst, 1e-7);
  std::printf("  200 random rectangles: worst |exact - quadrature| = %.1e of the disc area\n", worst);
}

TEST(DiscOverlap, SymmetricCasesAreExact) {
  const double r = 1.0, area = M_PI;
  EXPECT_NEAR(disc_area_left_of(r, 0.0), area / 2, 1e-15);
  EXPECT_NEAR(disc_area_quadrant(r, 0.0, 0.0), area / 4, 1e-15);
  EXPECT_NEAR(disc_area_quadrant(r, 5.0, 5.0), area, 1e-15);
  EXPECT_EQ(disc_area_quadrant(r, -1.0, 0.3), 0.0);
  // circular segment: r^2 acos(a/r) - a sqrt(r^2 - a^2) right of x = a
  for (double a : {-0.9, -0.3, 0.2, 0.77})
    EXPECT_NEAR(area - disc_area_left_of(r, a), std::acos(a) - a * std::sqrt(1 - a * a), 1e-14);
}

TEST(DiscOverlap, SharesOverAllCellsSumToTheDiscOnEdgesAndCorners) {
  const double r = 0.7725e-3, dx = 4.5e-3, dy = 0.5 / 108;
  const BinAxis ax{0.0, dx, 20}, ay{0.0, dy, 108};
  // centres: on a vertical edge, a horizontal edge, a corner, near a corner,
  // at a wall, in a domain corner, cell interior
  const double cx[] = {4 * dx, 4.3 * dx, 4 * dx, 4 * dx + 0.3 * r, 0.0, 0.2 * r, 7.5 * dx};
  const double cy[] = {9.5 * dy, 9 * dy, 9 * dy, 9 * dy - 0.4 * r, 3 * dy, 0.1 * r, 2.5 * dy};
  for (int k = 0; k < 7; ++k) {
    const DiscShares s = disc_shares(r, cx[k], cy[k], ax, ay);
    EXPECT_NEAR(s.w[0] + s.w[1] + s.w[2] + s.w[3], 1.0, 1e-12) << "case " << k;
    // the sum of exact overlaps with every cell, ends extended to infinity
    double total = 0.0;
    for (int j = 0; j < 108; ++j)
      for (int i = 0; i < 20; ++i) {
        const double x0 = i == 0 ? -1.0 : i * dx, x1 = i == 19 ? 1.0 : (i + 1) * dx;
        const double y0 = j == 0 ? -1.0 : j * dy, y1 = j == 107 ? 1.0 : (j + 1) * dy;
        const double a = disc_rectangle_overlap(r, cx[k], cy[k], x0, x1, y0, y1);
        total += a;
        // the share of this cell equals its exact overlap
        double share = 0.0;
        for (int q = 0; q < 4; ++q)
          if (s.i0 + (q & 1) == i && s.j0 + (q >> 1) == j) share += s.w[q];
        EXPECT_NEAR(share * M_PI * r * r, a, 1e-12 * M_PI * r * r) << "case " << k;
      }
    EXPECT_NEAR(total / (M_PI * r * r), 1.0, 1e-9) << "case " << k;
  }
}
