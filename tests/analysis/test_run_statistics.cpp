// The accuracy study's statistics of a long run (analysis/run_statistics.hpp)
// on sines of known mean, amplitude and frequency: every figure has its
// closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/run_statistics.hpp"

using namespace bubblebed;

namespace {

// mean + amplitude sin(2 pi f t), sampled every 1 ms over [0, end_s].
Series sine(double end_s, double mean, double amplitude, double f_hz) {
  Series s;
  for (int i = 0; i * 1e-3 <= end_s + 1e-12; ++i) {
    const double t = i * 1e-3;
    s.t_s.push_back(t);
    s.value.push_back(mean + amplitude * std::sin(2.0 * M_PI * f_hz * t));
  }
  return s;
}

RunSeries sines(double end_s) {
  RunSeries run;
  run.solids_fraction = sine(end_s, 0.4, 0.1, 2.5);
  run.pressure = sine(end_s, 1000.0, 50.0, 2.0);
  run.bed_height_p99 = sine(end_s, 0.13, 0.02, 3.0);
  return run;
}

SolidsRows two_rows() { return {{0.5, 0.1}, 0.1, 1}; }

}  // namespace

// Over 2-10 s: the mean, the RMS A / sqrt(2), the Welch peak at f, and in
// each of the paper's windows (2 s; 3 s for the pressure, about its mean)
// the minimum mean - A, the maximum mean + A and the range 2 A.
TEST(RunStatistics, SinesGiveTheirMeanRmsFrequencyAndWindowAmplitudes) {
  const RunStatistics s = run_statistics(sines(10.0), two_rows());
  const SignalFigures& solids = s.solids_fraction;
  EXPECT_NEAR(solids.mean, 0.4, 1e-4);
  EXPECT_NEAR(solids.std, 0.1 / std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(solids.frequency_hz, 2.5, 0.25);  // the 4 s segments' resolution
  EXPECT_NEAR(solids.window_min, 0.3, 1e-6);
  EXPECT_NEAR(solids.window_max, 0.5, 1e-6);
  EXPECT_NEAR(solids.window_range, 0.2, 1e-6);
  EXPECT_NEAR(s.pressure.window_range, 100.0, 1e-3);
  EXPECT_NEAR(s.pressure.window_min, -50.0, 1e-2);  // about the window's mean
  EXPECT_NEAR(s.pressure.frequency_hz, 2.0, 0.25);
  EXPECT_NEAR(s.bed_height.window_min, 0.11, 1e-6);
  EXPECT_NEAR(s.bed_height.window_max, 0.15, 1e-6);
  EXPECT_NEAR(s.bed_height.window_range, 0.04, 1e-6);
  EXPECT_NEAR(s.bed_height.frequency_hz, 3.0, 0.25);
}

// A run that ends before a whole window after 2 s has no window figures:
// NaN, not a number that looks measured.
TEST(RunStatistics, ARunShorterThanAWindowHasNoWindowFigures) {
  const RunStatistics s = run_statistics(sines(3.5), two_rows());
  EXPECT_TRUE(std::isnan(s.pressure.window_range));
  EXPECT_TRUE(std::isnan(s.bed_height.window_min));
  EXPECT_TRUE(std::isfinite(s.bed_height.mean));
}
