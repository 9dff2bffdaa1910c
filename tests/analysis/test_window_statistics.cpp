// The steady part's tools (analysis/window_statistics.hpp, spectrum.hpp's
// Welch spectrum, steady_analysis.hpp's passages) on signals with known
// answers.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/spectrum.hpp"
#include "analysis/steady_analysis.hpp"
#include "analysis/window_statistics.hpp"

using namespace bubblebed;

namespace {

Series sampled(double end_s, double step_s, double (*f)(double)) {
  Series s;
  for (int i = 0; i * step_s <= end_s + 1e-12; ++i) {
    s.t_s.push_back(i * step_s);
    s.value.push_back(f(i * step_s));
  }
  return s;
}

}  // namespace

// A sine of 2.5 Hz and amplitude 1 over 2-12 s: five complete windows of
// 2 s, each with range 2, mean 0, 5 cycles and a peak at 2.5 Hz.
TEST(WindowStatistics, EveryCompleteWindowOfASine) {
  const Series s = sampled(12.5, 1e-3, [](double t) { return std::sin(2 * M_PI * 2.5 * t); });
  const WindowStatistics w = window_statistics(s, 2.0, 2.0, 1e-3, false);
  EXPECT_EQ(w.windows, 5);
  EXPECT_NEAR(w.range.mean, 2.0, 1e-5);
  EXPECT_NEAR(w.mean.mean, 0.0, 1e-6);
  EXPECT_NEAR(w.frequency.mean, 2.5, 0.01 * 2.5);
  EXPECT_LT(w.frequency.std, 1e-3);
  EXPECT_NEAR(w.cycles.mean, 5.0, 0.05);
  // the statistics of given values: mean, sample std, range
  const FigureStats f = figure_stats({1.0, 2.0, 4.0});
  EXPECT_DOUBLE_EQ(f.mean, 7.0 / 3.0);
  EXPECT_NEAR(f.std, std::sqrt((16.0 / 9 + 1.0 / 9 + 25.0 / 9) / 2), 1e-15);
  EXPECT_EQ(f.min, 1.0);
  EXPECT_EQ(f.max, 4.0);
}

// Welch over 16 s of a 3.07 Hz sine plus a 1.3 Hz one of a third of its
// amplitude: the peak at 3.07 Hz within a tenth of the 0.25 Hz resolution,
// 7 half-overlapping segments of 4 s.
TEST(WindowStatistics, WelchPeakOfTheStrongerTone) {
  const Series s = sampled(16.0 - 1e-3, 1e-3, [](double t) {
    return std::sin(2 * M_PI * 3.07 * t) + std::sin(2 * M_PI * 1.3 * t) / 3.0;
  });
  const WelchSpectrum w = welch_spectrum(s.value, 1e-3, 4000);
  EXPECT_EQ(w.segments, 7);
  EXPECT_DOUBLE_EQ(w.dominant.resolution_hz, 0.25);
  EXPECT_NEAR(w.dominant.frequency_hz, 3.07, 0.025);
  EXPECT_THROW(welch_spectrum(s.value, 1e-3, 1), std::invalid_argument);
}

// Passages: the chord rises above 0.1 and must fall below 0.05 before the
// next counts (a bubble whose chord wobbles at 0.12-0.08 is one passage).
TEST(WindowStatistics, BubblePassagesNeedTheChordToFallBack) {
  Series chord;
  const double v[] = {0.0, 0.2, 0.08, 0.12, 0.3, 0.04, 0.0, 0.15, 0.02, 0.11};
  for (int i = 0; i < 10; ++i) {
    chord.t_s.push_back(0.1 * i);
    chord.value.push_back(v[i]);
  }
  EXPECT_EQ(count_passages(chord, kPassageOn, kPassageOff), 3);
}
