// Exact disc-rectangle overlap areas (disc_overlap.hpp) against an
// independent numerical integration and against conservation: the shares
// of a disc over the cells of a grid sum to its area.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "solver/coupling/disc_overlap.hpp"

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

namespace {

// Distance from (cx, cy) to bin k of an axis (the end bins extend to
// infinity), along that axis.
double distance_to_bin(double c, const BinAxis& a, int k) {
  const double lo = k == 0 ? -INFINITY : a.origin + k * a.spacing;
  const double hi = k == a.count - 1 ? INFINITY : a.origin + (k + 1) * a.spacing;
  return c < lo ? lo - c : c > hi ? c - hi : 0.0;
}

// Checks the shares of a disc: every bin with a share exists; a bin has a
// share of exactly 0 if and only if the disc does not reach it; each share
// is the exact overlap of the disc with its bin; they sum to 1.
void check_shares(double r, double cx, double cy, const BinAxis& ax, const BinAxis& ay,
                  const char* what) {
  const DiscShares s = disc_shares(r, cx, cy, ax, ay);
  double sum = 0.0;
  for (int q = 0; q < 4; ++q) {
    const int i = s.i0 + (q & 1), j = s.j0 + (q >> 1);
    const bool exists = i >= 0 && i < ax.count && j >= 0 && j < ay.count;
    if (!exists) {
      ASSERT_EQ(s.w[q], 0.0) << what << ": share " << q << " of bin (" << i << ", " << j
                             << ") outside the binning, centre (" << cx << ", " << cy << ")";
      continue;
    }
    const double dx = distance_to_bin(cx, ax, i), dy = distance_to_bin(cy, ay, j);
    const bool reached = dx * dx + dy * dy < r * r;
    if (!reached) {
      ASSERT_EQ(s.w[q], 0.0) << what << ": bin (" << i << ", " << j << ") not reached, centre ("
                             << cx << ", " << cy << ")";
    }
    const double x0 = i == 0 ? -1.0 : ax.origin + i * ax.spacing;
    const double x1 = i == ax.count - 1 ? 1.0 : ax.origin + (i + 1) * ax.spacing;
    const double y0 = j == 0 ? -1.0 : ay.origin + j * ay.spacing;
    const double y1 = j == ay.count - 1 ? 1.0 : ay.origin + (j + 1) * ay.spacing;
    const double exact = disc_rectangle_overlap(r, cx, cy, x0, x1, y0, y1) / (M_PI * r * r);
    ASSERT_NEAR(s.w[q], exact, 1e-12) << what << ": bin (" << i << ", " << j << ")";
    sum += s.w[q];
  }
  ASSERT_NEAR(sum, 1.0, 1e-12) << what << ": centre (" << cx << ", " << cy << ")";
}

}  // namespace

// The regression of a heap overflow at U = 2 m/s: a disc in the top row
// crossing a vertical cell line only got a share of 5.55e-17 (the residue
// of 1 - left - below + both) of the row above the grid, which grid
// porosity deposited there. Discs in every cell of the gas grid and of the
// coupled scheme's face control volumes, crossing no line, one, or two
// (the corner inside the disc and outside it).
TEST(DiscOverlap, SharesOfEveryCellStayInTheGridAndAreZeroWhereTheDiscDoesNotReach) {
  const double d = 1.545e-3, r = 0.5 * d, W = 0.09, H = 0.5;
  const int nx = 20, ny = 108;
  const double dx = W / nx, dy = H / ny;
  struct Binning {
    const char* what;
    BinAxis x, y;
  };
  const Binning binnings[] = {{"cells", {0.0, dx, nx}, {0.0, dy, ny}},
                              {"x-face volumes", {0.5 * dx, dx, nx - 1}, {0.0, dy, ny}},
                              {"y-face volumes", {0.0, dx, nx}, {0.5 * dy, dy, ny}}};
  // offsets within a bin, in r from its lower edge or from its upper edge:
  // the centre of the bin, a line crossed in x, in y, both with the corner
  // inside (0.5, 0.5) and outside (0.8, 0.8) the disc, and the particle
  // position of the original report (x = 0.0045283 m, top row)
  const double near[] = {0.5, 0.8, 0.999};
  long discs = 0;
  for (const Binning& b : binnings)
    for (int j = 0; j < b.y.count; ++j)
      for (int i = 0; i < b.x.count; ++i) {
        const double x_lo = b.x.origin + i * b.x.spacing, y_lo = b.y.origin + j * b.y.spacing;
        const double x_hi = x_lo + b.x.spacing, y_hi = y_lo + b.y.spacing;
        std::vector<double> xs = {0.5 * (x_lo + x_hi)}, ys = {0.5 * (y_lo + y_hi)};
        for (double f : near) {
          xs.insert(xs.end(), {x_lo + f * r, x_hi - f * r});
          ys.insert(ys.end(), {y_lo + f * r, y_hi - f * r});
        }
        for (double cx : xs)
          for (double cy : ys) {
            if (cx < r || cx > W - r || cy < r || cy > H - r) continue;  // inside the walls
            check_shares(r, cx, cy, b.x, b.y, b.what);
            ++discs;
          }
      }
  check_shares(r, 0.0045283, 0.4983029, binnings[0].x, binnings[0].y, "the reported particle");
  std::printf("  %ld discs in every bin of 3 binnings: shares exact, zero where not reached\n",
              discs);
}

// A particle the guards are about to stop may sit outside the domain, or
// at an infinite or NaN position: its bins still exist (and the float-to-
// int conversion is defined: UBSan float-cast-overflow).
TEST(DiscOverlap, SharesOfADiscOutsideTheDomainOrAtNaNStayInTheGrid) {
  const double r = 0.7725e-3;
  const BinAxis ax{0.0, 4.5e-3, 20}, ay{0.0, 0.5 / 108, 108};
  const double positions[] = {-1.0, -1e300, 0.5 + 1e-4, 1e300, INFINITY, -INFINITY, NAN};
  for (double cx : positions)
    for (double cy : positions) {
      const DiscShares s = disc_shares(r, cx, cy, ax, ay);
      for (int q = 0; q < 4; ++q) {
        if (s.w[q] == 0.0) continue;
        EXPECT_GE(s.i0 + (q & 1), 0);
        EXPECT_LT(s.i0 + (q & 1), ax.count) << cx << ", " << cy;
        EXPECT_GE(s.j0 + (q >> 1), 0);
        EXPECT_LT(s.j0 + (q >> 1), ay.count) << cx << ", " << cy;
      }
    }
}
