// The quintic kernel of eq (2) and the local porosity of eqs (1), (3):
// normalisation by quadrature, smoothness at the knots, and the local
// porosity against a lattice sum and a brute-force pair sum computed here.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <vector>

#include "solver/laws/kernel.hpp"
#include "solver/coupling/local_porosity.hpp"

using namespace bubblebed;

namespace {

// eq (2) typed out again, piece by piece (not the branch-free form).
double kernel_by_pieces(double r, double l) {
  const double q = r / l, a = 7.0 / (478.0 * M_PI * l * l);
  if (q < 1) return a * (std::pow(3 - q, 5) - 6 * std::pow(2 - q, 5) + 15 * std::pow(1 - q, 5));
  if (q < 2) return a * (std::pow(3 - q, 5) - 6 * std::pow(2 - q, 5));
  if (q < 3) return a * std::pow(3 - q, 5);
  return 0.0;
}

}  // namespace

TEST(Kernel, IntegralOverThePlaneIsOne) {
  const double l = 3.8625e-3;  // 2.5 d_p
  // 2 pi int_0^3l W(r) r dr, Gauss-Legendre 5 points on 300 pieces per knot
  // interval (W r is a polynomial of degree 6 on each: exact to round-off)
  const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                        0.9061798459386640};
  const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                        0.4786286704993665, 0.2369268850561891};
  double sum = 0.0;
  const int pieces = 900;
  const double h = 3 * l / pieces;
  for (int k = 0; k < pieces; ++k)
    for (int g = 0; g < 5; ++g) {
      const double r = (k + 0.5) * h + 0.5 * h * xg[g];
      sum += 0.5 * h * wg[g] * 2 * M_PI * r * quintic_kernel(r, l);
    }
  EXPECT_NEAR(sum, 1.0, 1e-6);
  std::printf("  integral of W over the plane: 1 + %.2e\n", sum - 1.0);
}

TEST(Kernel, EqualsTheFormulaOfEq2) {
  const double l = 2.0;
  for (double q = 0.0; q < 3.5; q += 0.0137)
    EXPECT_NEAR(quintic_kernel(q * l, l), kernel_by_pieces(q * l, l), 1e-15) << "q = " << q;
}

TEST(Kernel, ValueAndSlopeAreContinuousAtTheKnots) {
  // the pieces of eq (2) (without alpha) and their derivatives, each
  // evaluated at the knots from both sides
  const auto piece = [](int k, double q) {
    const double t[3] = {std::pow(3 - q, 5), -6 * std::pow(2 - q, 5), 15 * std::pow(1 - q, 5)};
    double s = 0.0;
    for (int m = 0; m < 3 - k; ++m) s += t[m];
    return s;  // piece k holds the first 3 - k terms; piece 3 is zero
  };
  const auto slope = [](int k, double q) {
    const double t[3] = {-5 * std::pow(3 - q, 4), 30 * std::pow(2 - q, 4), -75 * std::pow(1 - q, 4)};
    double s = 0.0;
    for (int m = 0; m < 3 - k; ++m) s += t[m];
    return s;
  };
  for (int knot = 1; knot <= 3; ++knot) {
    EXPECT_NEAR(piece(knot - 1, knot), piece(knot, knot), 1e-12) << "W at q = " << knot;
    EXPECT_NEAR(slope(knot - 1, knot), slope(knot, knot), 1e-12) << "dW/dq at q = " << knot;
    // and the code's branch-free form agrees with the pieces there
    EXPECT_NEAR(quintic_shape(knot), piece(knot, knot), 1e-12);
    EXPECT_NEAR(quintic_kernel_derivative(knot, 1.0) / quintic_normalisation(1.0),
                slope(knot, knot), 1e-12);
  }
  EXPECT_EQ(quintic_kernel(3.0, 1.0), 0.0);
  EXPECT_EQ(quintic_kernel(3.7, 1.0), 0.0);
}

TEST(LocalPorosity, LoneParticleSeesItsOwnKernelTerm) {
  // MODEL.md section 3: eps = 1 - lambda 66 alpha (pi/6) d^2 = 0.971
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

TEST(LocalPorosity, EqualsBruteForcePairSumAndIsThreadCountIndependent) {
  const double d = 1.545e-3, l = 2.5 * d, W = 0.09, H = 0.5;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(0.0, W), uy(0.0, 0.15);
  std::vector<double> x(3000), y(3000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = ux(rng);
    y[i] = uy(rng);
  }
  LocalPorosity lp({W, H, d, l, 1.12, 0.0 + 1e-9});
  std::vector<double> eps1(x.size()), eps2(x.size());
  omp_set_num_threads(1);
  lp.compute(x.data(), y.data(), x.size(), eps1.data());
  omp_set_num_threads(2);
  lp.compute(x.data(), y.data(), x.size(), eps2.data());
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double s = 0.0;
    for (std::size_t j = 0; j < x.size(); ++j)
      s += kernel_by_pieces(std::hypot(x[i] - x[j], y[i] - y[j]), l) * M_PI / 6.0 * d * d;
    worst = std::max(worst, std::abs(lp.solids_sum()[i] - s));
    ASSERT_EQ(eps1[i], eps2[i]) << "particle " << i;
  }
  EXPECT_LT(worst, 1e-12);
}
