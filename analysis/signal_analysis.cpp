#include "analysis/signal_analysis.hpp"

namespace bubblebed {
namespace {

// A window is complete if the data reach each end within this fraction of it.
constexpr double kCoverageTolerance = 0.01;

}  // namespace

SignalAnalysis analyze_signal(const Series& s, double start_s, double end_s, double step_s,
                              bool subtract_mean) {
  SignalAnalysis a;
  Series clipped = clip_to_window(s, start_s, end_s);
  if (clipped.t_s.size() < 2) return a;
  if (subtract_mean) {
    const double mean = window_stats(clipped).mean;
    for (double& v : clipped.value) v -= mean;
  }
  a.stats = window_stats(clipped);
  const double tolerance = kCoverageTolerance * (end_s - start_s);
  const bool reaches_both_ends =
      a.stats.start_s <= start_s + tolerance && a.stats.end_s >= end_s - tolerance;
  a.coverage = reaches_both_ends ? Coverage::complete : Coverage::partial;
  a.series = resample_uniform(clipped, step_s);
  if (a.series.value.size() >= 2) {
    a.dominant = dominant_frequency(a.series.value, step_s);
    a.spectrum = power_spectrum(a.series.value, step_s);
  }
  a.hysteresis_band = kHysteresisFraction * a.stats.range;
  a.cycles = count_cycles(clipped, a.stats.mean, a.hysteresis_band);
  return a;
}

}  // namespace bubblebed
