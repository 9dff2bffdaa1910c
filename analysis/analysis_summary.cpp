#include "analysis/analysis_summary.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "analysis/text_format.hpp"

namespace bubblebed {
namespace {

// "min 0.216, max 0.525, 2.67 Hz": the figures the paper compares.
std::string figures(const SignalAnalysis& s, const std::string& unit, int decimals) {
  return "min " + fixed(s.stats.min, decimals) + ", max " + fixed(s.stats.max, decimals) +
         (unit.empty() || unit == "-" ? "" : " " + unit) + ", " +
         fixed(s.dominant.frequency_hz, 2) + " Hz";
}

int decimals_of(const SignalComparison& s) { return s.unit == "Pa" ? 0 : 3; }

std::string window_text(const SignalComparison& s) {
  return fixed(s.start_s, 0) + "-" + fixed(s.end_s, 0) + " s";
}

// The mean of a series over its last `span_s` [s].
double tail_mean(const Series& s, double span_s) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < s.t_s.size(); ++k)
    if (s.t_s[k] >= s.t_s.back() - span_s) {
      sum += s.value[k];
      ++n;
    }
  return n > 0 ? sum / n : NAN;
}

// What a short run shows: its start-up, the pressure at the probe, bubbles.
void short_run_lines(const RunSeries& run, const RunExtent& e, std::vector<std::string>& lines) {
  const Series& h = run.bed_height_p99;
  if (!h.t_s.empty())
    lines.push_back("  bed height (p99): " + fixed(h.value.front(), 4) + " m at t = 0, " +
                    fixed(h.value.back(), 4) + " m at t = " + fixed(h.t_s.back(), 2) +
                    " s (the start-up: the bed expanding as the gas lifts it)");
  if (!run.pressure.t_s.empty()) {
    const double span = std::min(0.1, run.pressure.t_s.back());  // s
    lines.push_back("  pressure at " + fixed(1e3 * run.probe_height, 0) + " mm: " +
                    fixed(tail_mean(run.pressure, span), 0) + " Pa over the last " +
                    fixed(span, 2) + " s (the drop across what lies above the probe)");
  }
  if (e.bubbles_seen > 0)
    lines.push_back("  bubbles so far: " + std::to_string(e.bubbles_seen) + " seen, " +
                    std::to_string(e.bubbles_erupted) + " erupted at the surface");
}

// "+17%", "-4%".
std::string signed_percent(double fraction) {
  return (fraction >= 0.0 ? "+" : "") + fixed(100.0 * fraction, 0) + "%";
}

}  // namespace

RunExtent run_extent(const RunSeries& run, const std::vector<BubbleRow>& bubbles) {
  RunExtent e;
  const Series& s = run.solids_fraction.t_s.empty() ? run.bed_height_p99 : run.solids_fraction;
  e.end_s = s.t_s.empty() ? 0.0 : s.t_s.back();
  std::set<long> seen, erupted;
  for (const BubbleRow& b : bubbles) {
    seen.insert(b.id);
    if (b.event == "erupted") erupted.insert(b.id);
  }
  e.bubbles_seen = static_cast<long>(seen.size());
  e.bubbles_erupted = static_cast<long>(erupted.size());
  return e;
}

double windows_end(const RunAnalysis& a) {
  double end = 0.0;
  for (const SignalComparison& s : a.signals) end = std::max(end, s.end_s);
  return end;
}

std::vector<std::string> summary_lines(const RunAnalysis& a, const RunSeries& run,
                                       const RunExtent& extent) {
  std::vector<std::string> lines;
  int shown = 0;
  for (const SignalComparison& s : a.signals) {
    if (s.run.coverage != Coverage::complete) continue;
    ++shown;
    std::string line = "  " + s.label + ", " + window_text(s) + ": " +
                       figures(s.run, s.unit, decimals_of(s));
    if (s.has_experiment && s.experiment.coverage != Coverage::missing)
      line += "; experiment " + figures(s.experiment, s.unit, decimals_of(s));
    lines.push_back(line);
  }
  for (const SteadySignal& s : a.steady.signals) {
    if (s.name.rfind("relative_pressure", 0) != 0 || s.welch.segments == 0) continue;
    std::string line = "  pressure spectrum, " + fixed(a.steady.start_s, 0) + "-" +
                       fixed(a.steady.end_s, 1) + " s (Welch): peak " +
                       fixed(s.band.peak_hz, 2) + " Hz, band above half its power " +
                       band_text(s.band) + " Hz";
    const SpectrumBand& m = s.measured_band;
    if (!std::isnan(m.peak_hz))
      line += "; the experiment's measured spectrum: peak " + fixed(m.peak_hz, 2) + " Hz, band " +
              band_text(m) + " Hz (the run's peak " +
              (s.band.peak_hz >= m.low_hz && s.band.peak_hz <= m.high_hz ? "inside" : "outside") +
              " it, " + signed_percent(s.band.peak_hz / m.peak_hz - 1.0) + ")";
    lines.push_back(line);
  }
  if (a.bubbles.present && a.bubbles.windows > 0)
    lines.push_back("  bubbles, " + fixed(a.bubbles.start_s, 0) + "-" +
                    fixed(a.bubbles.end_s, 1) + " s: " +
                    fixed(a.bubbles.eruptions_per_s.mean, 1) + " eruptions per second, mean " +
                    "diameter " + fixed(1e3 * a.bubbles.diameter_m.mean, 1) + " mm");
  if (shown == static_cast<int>(a.signals.size())) return lines;
  std::string windows;
  for (const SignalComparison& s : a.signals)
    windows += (windows.empty() ? "" : ", ") + s.label + " " + window_text(s);
  lines.push_back("  the paper's windows (" + windows + ") need a run of at least " +
                  fixed(windows_end(a), 0) + " s; this run is " + fixed(extent.end_s, 2) + " s" +
                  (shown > 0 ? " (above: the windows it covers)" : "") + ". What it shows:");
  short_run_lines(run, extent, lines);
  return lines;
}

}  // namespace bubblebed
