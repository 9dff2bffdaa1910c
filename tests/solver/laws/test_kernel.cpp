// The quintic kernel of eq (2) (laws/kernel.hpp): normalisation by
// quadrature, the formula typed out again, smoothness at the knots.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "solver/laws/kernel.hpp"
#include "tests/solver/laws/kernel_by_pieces.hpp"

using namespace bubblebed;

using test::kernel_by_pieces;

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
