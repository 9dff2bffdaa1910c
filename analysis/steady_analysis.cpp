#include "analysis/steady_analysis.hpp"

#include <cmath>

namespace bubblebed {
namespace {

// The series from `start_s` on, resampled at the run's step.
std::vector<double> steady_values(const Series& s, double start_s, double step_s) {
  const Series clipped = clip_to_window(s, start_s, s.t_s.back());
  if (clipped.t_s.size() < 2) return {};
  return resample_uniform(clipped, step_s).value;
}

// The passages per second of every complete window [t0, t0 + L) of the
// chord, each passage counted in the window of its rising crossing.
FigureStats passages_per_second(const Series& chord, double start_s, double window_s) {
  const std::vector<double> times = passage_times(chord, kPassageOn, kPassageOff);
  std::vector<double> rates;
  for (double t0 = start_s; t0 + window_s <= chord.t_s.back() + 1e-9; t0 += window_s) {
    int n = 0;
    for (double t : times) n += t >= t0 && t < t0 + window_s;
    rates.push_back(n / window_s);
  }
  return figure_stats(rates);
}

FigureStats window_means(const Series& s, double start_s, double window_s, double step_s) {
  return window_statistics(s, start_s, window_s, step_s, false).mean;
}

}  // namespace

std::vector<double> passage_times(const Series& chord, double on, double off) {
  std::vector<double> times;
  bool armed = true;  // below `off` since the last passage
  for (std::size_t i = 0; i < chord.value.size(); ++i) {
    const double c = chord.value[i];
    if (armed && c > on) {
      times.push_back(chord.t_s[i]);
      armed = false;
    } else if (!armed && c < off) {
      armed = true;
    }
  }
  return times;
}

int count_passages(const Series& chord, double on, double off) {
  return static_cast<int>(passage_times(chord, on, off).size());
}

SteadyAnalysis analyze_steady(const RunSeries& run, const std::vector<SteadyInput>& compared) {
  SteadyAnalysis a;
  if (run.solids_fraction.t_s.empty()) return a;
  a.end_s = run.solids_fraction.t_s.back();
  const auto segment = static_cast<std::size_t>(std::lround(kWelchSegment / run.step_s));
  for (const SteadyInput& in : compared) {
    SteadySignal s = in.signal;
    if (in.series->t_s.empty()) continue;
    s.windows = window_statistics(*in.series, a.start_s, in.window_s, run.step_s, in.subtract_mean);
    const std::vector<double> v = steady_values(*in.series, a.start_s, run.step_s);
    if (v.size() >= segment) s.welch = welch_spectrum(v, run.step_s, segment);
    s.band = welch_band(s.welch);
    a.signals.push_back(s);
  }
  FlowStatistics& f = a.flow;
  f.present = !run.bubble_chord.t_s.empty();
  if (!f.present) return a;
  f.chord = window_statistics(run.bubble_chord, a.start_s, a.window_s, run.step_s, false);
  f.passages_per_s = passages_per_second(run.bubble_chord, a.start_s, a.window_s);
  f.flux_emulsion = window_means(run.flux_emulsion, a.start_s, a.window_s, run.step_s);
  f.flux_intermediate = window_means(run.flux_intermediate, a.start_s, a.window_s, run.step_s);
  f.flux_bubble = window_means(run.flux_bubble, a.start_s, a.window_s, run.step_s);
  f.circulation = window_means(run.circulation, a.start_s, a.window_s, run.step_s);
  return a;
}

}  // namespace bubblebed
