#include "analysis/window_statistics.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/text_format.hpp"

namespace bubblebed {

FigureStats figure_stats(const std::vector<double>& v) {
  FigureStats f;
  f.n = static_cast<int>(v.size());
  if (v.empty()) return f;
  double sum = 0.0;
  for (double x : v) sum += x;
  f.mean = sum / f.n;
  double ss = 0.0;
  for (double x : v) ss += (x - f.mean) * (x - f.mean);
  f.std = f.n > 1 ? std::sqrt(ss / (f.n - 1)) : 0.0;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  f.min = *lo;
  f.max = *hi;
  return f;
}

std::string spread(const FigureStats& f, int d) {
  if (f.n == 0) return "-";
  return fixed(f.mean, d) + " +- " + fixed(f.std, d) + " [" + fixed(f.min, d) + ", " +
         fixed(f.max, d) + "]";
}

WindowStatistics window_statistics(const Series& s, double start_s, double length_s,
                                   double step_s, bool subtract_mean) {
  WindowStatistics w;
  w.start_s = start_s;
  w.length_s = length_s;
  std::vector<double> mins, maxs, ranges, means, frequencies, cycles;
  for (double t0 = start_s; !s.t_s.empty() && t0 + length_s <= s.t_s.back() + 0.5 * step_s;
       t0 += length_s) {
    const SignalAnalysis a = analyze_signal(s, t0, t0 + length_s, step_s, subtract_mean);
    if (a.coverage != Coverage::complete) continue;
    mins.push_back(a.stats.min);
    maxs.push_back(a.stats.max);
    ranges.push_back(a.stats.range);
    means.push_back(a.stats.mean);
    frequencies.push_back(a.dominant.frequency_hz);
    cycles.push_back(a.cycles.cycles);
  }
  w.windows = static_cast<int>(mins.size());
  w.min = figure_stats(mins);
  w.max = figure_stats(maxs);
  w.range = figure_stats(ranges);
  w.mean = figure_stats(means);
  w.frequency = figure_stats(frequencies);
  w.cycles = figure_stats(cycles);
  return w;
}

}  // namespace bubblebed
