// The local porosity of eqs (1), (3) (coupling/local_porosity.hpp): a lone
// particle's own kernel term, a lattice sum and a brute-force pair sum
// computed here, for one and two threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <vector>

#include "solver/coupling/local_porosity.hpp"
#include "solver/laws/kernel.hpp"
#include "tests/solver/laws/kernel_by_pieces.hpp"

using namespace bubblebed;
using test::kernel_by_pieces;

namespace {

// n particles uniformly at random over [0, width] x [0, height] (seeded).
void random_bed(std::size_t n, unsigned seed, double width, double height,
                std::vector<double>& x, std::vector<double>& y) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, width), uy(0.0, height);
  x.resize(n);
  y.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = ux(rng);
    y[i] = uy(rng);
  }
}

}  // namespace

TEST(LocalPorosity, LoneParticleSeesItsOwnKernelTerm) {
  // docs/model.md#the-kernel: eps = 1 - lambda 66 alpha (pi/6) d^2 = 0.971
  const double d = 1.545e-3;
  LocalPorosity lp({0.09, 0.5, d, 2.5 * d, 1.12, 0.475});
  const double x = 0.045, y = 0.2;
  double eps = 0.0;
  lp.compute(&x, &y, 1, &eps);
  EXPECT_NEAR(eps, 1.0 - 1.12 * 66.0 * 7.0 / (478.0 * 6.0 * 2.5 * 2.5), 1e-14);
  EXPECT_NEAR(eps, 0.971, 5e-4);
}

TEST(LocalPorosity, HexagonalLatticeEqualsTheLatticeSum) {
  // a hexagonal lattice of spacing a = 1.05 d over a patch much larger than
  // the support; interior particles see the infinite-lattice sum
  const double d = 1.545e-3, a = 1.05 * d, l = 2.5 * d, lambda = 1.12;
  const int nx = 60, ny = 60;
  std::vector<double> x, y;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      x.push_back(0.01 + (i + 0.5 * (j % 2)) * a);
      y.push_back(0.01 + j * a * std::sqrt(3.0) / 2.0);
    }
  // lattice sum over all lattice vectors within 3 l
  double lattice = 0.0;
  for (int j = -20; j <= 20; ++j)
    for (int i = -20; i <= 20; ++i) {
      const double rx = (i + 0.5 * j) * a, ry = j * a * std::sqrt(3.0) / 2.0;
      lattice += kernel_by_pieces(std::hypot(rx, ry), l) * M_PI / 6.0 * d * d;
    }
  const double expected = 1.0 - lambda * lattice;
  LocalPorosity lp({0.2, 0.2, d, l, lambda, 0.01});
  std::vector<double> eps(x.size());
  lp.compute(x.data(), y.data(), x.size(), eps.data());
  int checked = 0;
  double worst = 0.0;
  for (int j = 10; j < ny - 10; ++j)
    for (int i = 10; i < nx - 10; ++i) {
      worst = std::max(worst, std::abs(eps[i + nx * j] - expected));
      ++checked;
    }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(checked, 1000);
  std::printf("  hexagonal lattice a = 1.05 d: eps = %.6f (lattice sum), worst interior "
              "deviation %.1e\n", expected, worst);
}

namespace {
// lp's sums of (x, y) against the O(N^2) pair sum of W(r, l) * volume (m3 of
// a particle over its layer's depth, m): the worst difference; the 1- and
// 2-thread porosities must be the same bits.
double worst_against_brute_force(LocalPorosity& lp, const std::vector<double>& x,
                                 const std::vector<double>& y, double l, double volume) {
  std::vector<double> eps1(x.size()), eps2(x.size());
  omp_set_num_threads(1);
  lp.compute(x.data(), y.data(), x.size(), eps1.data());
  omp_set_num_threads(2);
  lp.compute(x.data(), y.data(), x.size(), eps2.data());
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double s = 0.0;
    for (std::size_t j = 0; j < x.size(); ++j)
      s += kernel_by_pieces(std::hypot(x[i] - x[j], y[i] - y[j]), l) * volume;
    worst = std::max(worst, std::abs(lp.solids_sum()[i] - s));
    EXPECT_EQ(eps1[i], eps2[i]) << "particle " << i;
  }
  return worst;
}
}  // namespace

TEST(LocalPorosity, EqualsBruteForcePairSumAndIsThreadCountIndependent) {
  const double d = 1.545e-3, l = 2.5 * d, W = 0.09, H = 0.5;
  std::vector<double> x, y;
  random_bed(3000, 7, W, 0.15, x, y);
  LocalPorosity lp({W, H, d, l, 1.12, 0.0 + 1e-9});
  EXPECT_LT(worst_against_brute_force(lp, x, y, l, M_PI / 6.0 * d * d), 1e-12);
}

// The sphere mode's sum (layer_depth = D) bins in its own, finer cells; as
// dense in the plane as the 3D bed's spheres, it is the same pair sum.
TEST(LocalPorosity, SpheresOnTheirFinerCellsEqualTheBruteForcePairSum) {
  const double d = 1.545e-3, l = 2.5 * d, W = 0.09, H = 0.5, D = 0.008;
  std::vector<double> x, y;
  random_bed(3000, 9, W, 0.03, x, y);
  LocalPorosity lp({W, H, d, l, 1.12, 1e-9, false, false, D});
  EXPECT_LT(worst_against_brute_force(lp, x, y, l, M_PI / 6.0 * d * d * d / D), 1e-12);
}

// Mirror images (kernel_wall_correction = mirror): a square lattice whose
// walls lie half a spacing beyond its outer columns and below its first
// row is its own mirror image across each, so with the images every
// particle, those at the walls and in the corners included, sees the
// infinite-lattice sum (computed here). Without them a particle at a wall
// sees about half its neighbours: a porosity well above the lattice's.
TEST(LocalPorosity, MirrorImagesGiveTheBulkValueAtTheWalls) {
  const double d = 1.545e-3, a = 1.1 * d, l = 2.5 * d, lambda = 1.12;
  const int nx = 40, ny = 40;  // a bed of 40 x 40 spacings, walls at 0, W and the floor
  const double W = nx * a, H = 0.3;
  std::vector<double> x, y;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      x.push_back((i + 0.5) * a);
      y.push_back((j + 0.5) * a);
    }
  double lattice = 0.0;
  for (int j = -20; j <= 20; ++j)
    for (int i = -20; i <= 20; ++i)
      lattice += kernel_by_pieces(std::hypot(i * a, j * a), l) * M_PI / 6.0 * d * d;
  const double expected = 1.0 - lambda * lattice;
  LocalPorosityParameters p{W, H, d, l, lambda, 0.01};
  p.mirror_walls = true;
  LocalPorosity mirrored(p, x.size());
  std::vector<double> eps(x.size());
  mirrored.compute(x.data(), y.data(), x.size(), eps.data());
  double worst = 0.0;
  for (int j = 0; j < ny - 10; ++j)  // all but the rows near the open top
    for (int i = 0; i < nx; ++i) worst = std::max(worst, std::abs(eps[i + nx * j] - expected));
  EXPECT_LT(worst, 1e-12);
  p.mirror_walls = false;
  LocalPorosity plain(p, x.size());
  std::vector<double> eps_plain(x.size());
  plain.compute(x.data(), y.data(), x.size(), eps_plain.data());
  const double corner = eps_plain[0], wall = eps_plain[nx * 15], bulk = eps_plain[20 + nx * 15];
  EXPECT_NEAR(bulk, expected, 1e-12);
  EXPECT_GT(wall, expected + 0.1);
  EXPECT_GT(corner, wall);
  std::printf("  square lattice a = 1.1 d: bulk eps %.4f; at a wall %.4f, in a corner %.4f "
              "without images; worst deviation with images %.1e\n",
              expected, wall, corner, worst);
}

// Mirror walls against the images placed explicitly: every particle's
// reflections across the left wall, the right wall, the floor and both
// corners, summed by brute force over all particles and images. Random
// particles fill the whole width and a layer at the floor, so that every
// wall region and both corners hold pairs; one and two threads.
TEST(LocalPorosity, MirrorWallsEqualTheBruteForceSumWithExplicitImages) {
  const double d = 1.545e-3, l = 2.5 * d, W = 0.09, H = 0.5;
  std::vector<double> x, y;
  random_bed(2000, 11, W, 0.06, x, y);
  LocalPorosityParameters p{W, H, d, l, 1.12, 1e-9};
  p.mirror_walls = true;
  LocalPorosity lp(p, x.size());
  std::vector<double> eps1(x.size()), eps2(x.size());
  omp_set_num_threads(1);
  lp.compute(x.data(), y.data(), x.size(), eps1.data());
  const std::vector<double> sum1 = lp.solids_sum();
  omp_set_num_threads(2);
  lp.compute(x.data(), y.data(), x.size(), eps2.data());
  const double f = M_PI / 6.0 * d * d;
  double worst = 0.0, most_images = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double s = 0.0, images = 0.0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      s += kernel_by_pieces(std::hypot(x[i] - x[j], y[i] - y[j]), l) * f;
      for (const double mx : {x[j], -x[j], 2.0 * W - x[j]})
        for (const double my : {y[j], -y[j]})
          if (mx != x[j] || my != y[j])
            images += kernel_by_pieces(std::hypot(x[i] - mx, y[i] - my), l) * f;
    }
    worst = std::max(worst, std::abs(lp.solids_sum()[i] - s - images));
    most_images = std::max(most_images, images);
    ASSERT_EQ(sum1[i], lp.solids_sum()[i]) << "particle " << i;
    ASSERT_EQ(eps1[i], eps2[i]) << "particle " << i;
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(most_images, 0.2);  // the images matter: a wall particle gains a large share
  std::printf("  2000 random particles, mirror walls: worst deviation %.1e, largest image "
              "share %.3f\n", worst, most_images);
}

// Single precision (kernel_precision = float) against the double sum of the
// same particles: float rounds the positions to about 3e-9 m at 0.06 m and
// each pair term to 6e-8 of itself: eps_i = 1 - lambda sum of about 90
// terms of at most 0.08 each, whose rounding adds up to about 5e-7 in the
// worst case (90 x 0.08 x 6e-8 x 1.12), and the rounded positions move
// q = r / l by 1e-6 at most; so eps_i moves by less than 2e-6. One and two
// threads agree bit for bit.
TEST(LocalPorosity, SinglePrecisionIsWithin2e6OfDoubleAndThreadCountIndependent) {
  const double d = 1.545e-3, l = 2.5 * d, W = 0.09, H = 0.5;
  std::vector<double> x, y;
  random_bed(3000, 5, W, 0.06, x, y);
  LocalPorosityParameters p{W, H, d, l, 1.12, 1e-9};
  p.mirror_walls = true;
  LocalPorosity exact(p, x.size());
  p.single_precision = true;
  LocalPorosity single(p, x.size());
  std::vector<double> eps(x.size()), eps1(x.size()), eps2(x.size());
  exact.compute(x.data(), y.data(), x.size(), eps.data());
  omp_set_num_threads(1);
  single.compute(x.data(), y.data(), x.size(), eps1.data());
  omp_set_num_threads(2);
  single.compute(x.data(), y.data(), x.size(), eps2.data());
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    worst = std::max(worst, std::abs(eps1[i] - eps[i]));
    ASSERT_EQ(eps1[i], eps2[i]) << "particle " << i;
  }
  EXPECT_LT(worst, 2e-6);
  EXPECT_GT(worst, 0.0);  // it is the float path
  std::printf("  3000 random particles: float against double, worst |d eps| = %.1e\n", worst);
}

// The sphere mode's kernel (layer_depth = D, the plates' gap): a simple
// cubic lattice of spheres of spacing a = 1.1 d filling a gap of five
// spacings has the solids fraction (pi/6) (d/a)^3 = 0.3934. Each (x, y) site
// holds a column of five spheres, so the sum is the square lattice's 2D
// kernel sum times 5 (pi/6) d^3 / D = (pi/6) d^3 / a, and the 2D sum over a
// square lattice is 1/a^2 up to the kernel's Fourier transform at the
// reciprocal lattice vectors (Poisson's summation), 3e-6 of it for a kernel
// of l = 2.5 d = 2.27 a (measured here against the lattice sum, which the
// code must give to rounding).
TEST(LocalPorosity, SpheresBetweenThePlatesSeeTheirLatticesSolidFraction) {
  const double d = 1.545e-3, a = 1.1 * d, l = 2.5 * d, lambda = 1.0, D = 5.0 * a;
  const int nx = 40, ny = 40, nz = 5;
  std::vector<double> x, y;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < nz; ++k) {
        x.push_back((i + 0.5) * a);
        y.push_back((j + 0.5) * a);
      }
  LocalPorosityParameters p{nx * a, 2.0 * ny * a, d, l, lambda, 0.01};
  p.mirror_walls = true;
  p.layer_depth = D;
  LocalPorosity lp(p);
  std::vector<double> eps(x.size());
  lp.compute(x.data(), y.data(), x.size(), eps.data());
  const double solids = M_PI / 6.0 * std::pow(d / a, 3);
  double lattice = 0.0;
  for (int j = -20; j <= 20; ++j)
    for (int i = -20; i <= 20; ++i)
      lattice += nz * kernel_by_pieces(std::hypot(i * a, j * a), l) * M_PI / 6.0 * d * d * d / D;
  double worst = 0.0;
  for (int j = 0; j < ny / 2; ++j)  // the lower half, walls and corners included
    for (int i = 0; i < nx; ++i)
      worst = std::max(worst, std::abs(1.0 - eps[nz * (i + nx * j)] - lattice));
  std::printf("  simple cubic spheres a = 1.1 d in a gap of 5 a: solids %.6f, kernel sum %.6f "
              "(relative %.1e), worst deviation from it %.1e\n", solids, lattice,
              lattice / solids - 1.0, worst);
  EXPECT_NEAR(solids, 0.3934, 5e-5);
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(lattice, solids, 1e-5 * solids);
}
