// The accuracy study's error measures (analysis/accuracy_errors.hpp)
// against hand-computed values, and the observed order against a method of
// known order: forward Euler on dy/dt = -y (first order) and the midpoint
// rule (second order), whose errors at t = 1 come from exp(-1).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/accuracy_errors.hpp"

using namespace bubblebed;

TEST(AccuracyErrors, PositionRmsAndRelativeL2ByHand) {
  // particle 0 moved by (3, 4) mm, particle 1 not: sqrt(25 / 2) mm
  EXPECT_NEAR(position_rms({0.0, 1.0}, {0.0, 1.0}, {0.003, 1.0}, {0.004, 1.0}, 1e-3),
              std::sqrt(12.5), 1e-12);
  EXPECT_NEAR(relative_l2({1.0, 2.0}, {1.0, 1.0}), std::sqrt(0.5), 1e-15);
  EXPECT_THROW(position_rms({0.0}, {0.0}, {0.0, 1.0}, {0.0, 1.0}, 1.0), std::invalid_argument);
}

TEST(AccuracyErrors, ObservedOrderOfEulerAndMidpointOnExponentialDecay) {
  auto euler = [](int n) { return std::pow(1.0 - 1.0 / n, n); };
  auto midpoint = [](int n) {
    const double h = 1.0 / n;
    return std::pow(1.0 - h + 0.5 * h * h, n);
  };
  const double exact = std::exp(-1.0);
  const double p1 = observed_order(std::abs(euler(200) - exact), std::abs(euler(400) - exact), 2);
  const double p2 =
      observed_order(std::abs(midpoint(200) - exact), std::abs(midpoint(400) - exact), 2);
  EXPECT_NEAR(p1, 1.0, 0.01);
  EXPECT_NEAR(p2, 2.0, 0.01);
  EXPECT_TRUE(std::isnan(observed_order(0.0, 1.0, 2.0)));
}

TEST(AccuracyErrors, HistogramOfGaussianSamplesApproachesTheNormalDensity) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.3, 0.05);
  std::vector<double> v(200000);
  for (double& x : v) x = g(rng);
  const int bins = 24;
  const double width = 0.6 / bins;
  const std::vector<double> h = density_histogram(v, 0.0, 0.6, bins);
  std::vector<double> exact(bins);
  for (int k = 0; k < bins; ++k) {  // the normal distribution's mass in each bin / width
    auto cdf = [](double x) { return 0.5 * std::erfc(-(x - 0.3) / (0.05 * std::sqrt(2.0))); };
    exact[k] = (cdf((k + 1) * width) - cdf(k * width)) / width;
  }
  double integral = 0.0;
  for (double x : h) integral += x * width;
  EXPECT_NEAR(integral, 1.0, 1e-12);
  EXPECT_LT(l1_distance(h, exact, width), 0.01);
  // disjoint densities are 2 apart
  EXPECT_NEAR(l1_distance({1.0 / width, 0.0}, {0.0, 1.0 / width}, width), 2.0, 1e-12);
}

TEST(AccuracyErrors, ComparisonWithTheReferenceScatterByHand) {
  const ScatterComparison c = compare_to_reference({3.0, 3.4}, {2.9, 3.0});
  EXPECT_NEAR(c.value, 3.2, 1e-12);
  EXPECT_NEAR(c.reference, 2.95, 1e-12);
  EXPECT_NEAR(c.error, 0.25, 1e-12);
  EXPECT_NEAR(c.scatter, 0.1, 1e-12);
  EXPECT_TRUE(c.beyond_scatter());
  EXPECT_NEAR(rms_difference({1.0, 2.0}, {1.0, 0.0}), std::sqrt(2.0), 1e-15);
}
