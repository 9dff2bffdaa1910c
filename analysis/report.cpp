#include "analysis/report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include "analysis/bubble_report.hpp"
#include "analysis/text_format.hpp"

namespace bubblebed {
namespace {

// Decimals for printing values of a signal with this unit.
int decimals_for(const std::string& unit) {
  if (unit == "Pa") return 1;
  if (unit == "m") return 4;
  return 3;
}

// Markdown cells of one analysed source, in the order of kRowNames.
std::vector<std::string> cells(const SignalComparison& c, const SignalAnalysis& a) {
  if (a.coverage == Coverage::missing) return std::vector<std::string>(7, "missing");
  const int d = decimals_for(c.unit);
  std::string window = fixed(a.stats.start_s, 3) + "-" + fixed(a.stats.end_s, 3);
  if (a.coverage == Coverage::partial) window += " (incomplete)";
  return {window,
          fixed(a.stats.min, d),
          fixed(a.stats.max, d),
          fixed(a.stats.range, d),
          fixed(a.stats.mean, d),
          fixed(a.dominant.frequency_hz, 2) + " (bin " + fixed(a.dominant.resolution_hz, 2) + ")",
          fixed(a.cycles.cycles, 2) + " (" + std::to_string(a.cycles.crossings) + " crossings)"};
}

const char* const kRowNames[] = {"data in window [s]", "min", "max", "range", "mean",
                                 "dominant frequency [Hz]", "cycles in the window"};

std::vector<std::string> paper_cells(const SignalComparison& c, const PaperFigures& p) {
  const std::string window = fixed(c.start_s, 0) + "-" + fixed(c.end_s, 0);
  return {window, p.min, p.max, p.range, "", "", p.cycles};
}

std::string or_dash(const std::string& s) { return s.empty() ? "-" : s; }

void write_signal_rows(const SignalComparison& c, std::ostream& out) {
  out << "| **" << c.label << "** [" << c.unit << "] | | | | |\n";
  const auto run = cells(c, c.run);
  const auto exp = c.has_experiment ? cells(c, c.experiment) : std::vector<std::string>(7, "");
  const auto sim = paper_cells(c, c.paper_simulation);
  const auto pexp = paper_cells(c, c.paper_experiment);
  for (std::size_t i = 0; i < run.size(); ++i)
    out << "| " << kRowNames[i] << " | " << run[i] << " | " << or_dash(exp[i]) << " | "
        << or_dash(sim[i]) << " | " << or_dash(pexp[i]) << " |\n";
}

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char ch : s) quoted += (ch == '"') ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

void csv_row(std::ostream& out, const std::string& signal, const std::string& quantity,
             const std::string& source, const std::string& value, const std::string& unit) {
  out << signal << ',' << quantity << ',' << source << ',' << csv_text(value) << ',' << unit
      << '\n';
}

const char* coverage_name(Coverage c) {
  return c == Coverage::complete ? "complete" : (c == Coverage::partial ? "partial" : "missing");
}

void write_source_csv(const SignalComparison& c, const std::string& source,
                      const SignalAnalysis& a, std::ostream& out) {
  csv_row(out, c.name, "coverage", source, coverage_name(a.coverage), "");
  if (a.coverage == Coverage::missing) return;
  const std::pair<const char*, double> values[] = {
      {"window_start", a.stats.start_s}, {"window_end", a.stats.end_s}, {"min", a.stats.min},
      {"max", a.stats.max}, {"range", a.stats.range}, {"mean", a.stats.mean},
      {"dominant_frequency", a.dominant.frequency_hz},
      {"frequency_resolution", a.dominant.resolution_hz}, {"cycles", a.cycles.cycles},
      {"crossings", a.cycles.crossings}, {"hysteresis_band", a.hysteresis_band}};
  for (const auto& [quantity, value] : values) {
    const std::string q = quantity;
    const std::string unit = (q == "window_start" || q == "window_end") ? "s"
                             : (q.find("frequency") != std::string::npos) ? "Hz"
                             : (q == "cycles" || q == "crossings")        ? "-"
                                                                          : c.unit;
    csv_row(out, c.name, q, source, number(value), unit);
  }
}

void write_paper_csv(const SignalComparison& c, const std::string& source,
                     const PaperFigures& p, std::ostream& out) {
  const std::pair<const char*, std::string> texts[] = {
      {"min", p.min}, {"max", p.max}, {"range", p.range}, {"cycles", p.cycles}};
  for (const auto& [quantity, text] : texts)
    if (!text.empty()) csv_row(out, c.name, quantity, source, text, "text");
}

void write_steady_rows(const SteadySignal& s, std::ostream& out) {
  const int d = decimals_for(s.unit);
  const WindowStatistics& w = s.windows;
  const SignalAnalysis& e = s.experiment;
  const bool exp = s.has_experiment && e.coverage != Coverage::missing;
  const auto ex = [&](double v, int dd) { return exp ? fixed(v, dd) : std::string("-"); };
  out << "| **" << s.label << "** [" << s.unit << "] | " << w.windows << " windows of "
      << fixed(w.length_s, 0) << " s | |\n";
  const std::tuple<const char*, const FigureStats*, int, std::string> rows[] = {
      {"min", &w.min, d, ex(e.stats.min, d)},
      {"max", &w.max, d, ex(e.stats.max, d)},
      {"range", &w.range, d, ex(e.stats.range, d)},
      {"mean", &w.mean, d, ex(e.stats.mean, d)},
      {"dominant frequency [Hz]", &w.frequency, 2, ex(e.dominant.frequency_hz, 2)},
      {"cycles in a window", &w.cycles, 2, ex(e.cycles.cycles, 2)}};
  for (const auto& [name, f, dd, experiment] : rows)
    out << "| " << name << " | " << spread(*f, dd) << " | " << experiment << " |\n";
  if (s.welch.segments == 0) return;
  const bool measured = !std::isnan(s.measured_band.peak_hz);
  out << "| Welch peak [Hz] | " << fixed(s.welch.dominant.frequency_hz, 2) << " ("
      << s.welch.segments << " half-overlapping segments of " << fixed(kWelchSegment, 0)
      << " s, resolution " << fixed(s.welch.dominant.resolution_hz, 2) << " Hz) | "
      << (measured ? fixed(s.measured_band.peak_hz, 2) + " (its measured spectrum)" : "") << " |\n"
      << "| Welch band above half the peak [Hz] | " << band_text(s.band) << " | "
      << (measured ? band_text(s.measured_band) : "") << " |\n";
}

void write_steady(const SteadyAnalysis& st, std::ostream& out) {
  const bool any = std::any_of(st.signals.begin(), st.signals.end(),
                               [](const SteadySignal& s) { return s.windows.windows > 0; });
  if (!any) return;  // a run shorter than one window: nothing to table
  out << "\n## The steady part, t = " << fixed(st.start_s, 0) << "-" << fixed(st.end_s, 1)
      << " s: every complete window\n\n"
      << "| signal, figure | this run: mean +- std [min, max] over the windows | experiment "
         "(its window) |\n| --- | --- | --- |\n";
  for (const SteadySignal& s : st.signals) write_steady_rows(s, out);
  const FlowStatistics& f = st.flow;
  if (!f.present) return;
  out << "\nThe flow, over windows of " << fixed(st.window_s, 0)
      << " s (mean +- std [min, max] of the window values):\n\n"
      << "- bubble chord on the probe line: window mean " << spread(f.chord.mean, 3)
      << ", window maximum " << spread(f.chord.max, 3) << "\n"
      << "- bubble passages per second (chord above " << fixed(kPassageOn, 2) << " after below "
      << fixed(kPassageOff, 2) << "): " << spread(f.passages_per_s, 2) << "\n"
      << "- superficial gas through the probe line [m/s]: emulsion "
      << spread(f.flux_emulsion, 3) << ", intermediate " << spread(f.flux_intermediate, 3)
      << ", bubbles " << spread(f.flux_bubble, 3) << "\n"
      << "- circulation index (central fifth minus wall fifths, mean particle v_y at 1-8 cm) "
         "[m/s]: "
      << spread(f.circulation, 3) << "\n";
}

// The paper's windows: the run, the experiment and the paper side by side.
void write_comparison(const RunAnalysis& a, std::ostream& out) {
  out << "| quantity | this run | experiment (computed) | paper: simulation | paper: experiment |\n"
      << "| --- | --- | --- | --- | --- |\n";
  for (const auto& c : a.signals) write_signal_rows(c, out);
  out << "\nExperiment: van Wachem et al., Powder Technol. 116 (2001), digitized points, "
         "computed here by the same code; paper: the paper's text "
         "(cases/reference/vanwachem2001/README.md). Bed height: the 99% particle height "
         "(bed_height_p99_m). Relative pressure of the run: minus its mean over the window. "
         "Dominant frequency: peak of the Hann-tapered FFT of the de-meaned signal, zero-padded, "
         "parabolic refinement; bin = 1/T, the spectral resolution. Cycles: crossings of the "
         "window mean with a hysteresis band of +-"
      << fixed(100.0 * kHysteresisFraction, 0)
      << "% of the range; the mean period from successive crossings in the same direction, "
         "window length / mean period (partial cycles count as fractions).";
  if (!a.smoothing.empty()) out << " The " << a.smoothing << ".";
  out << "\n";
  if (!a.other_bed_heights.empty()) {
    out << "\nOther bed-height measures of this run:\n\n"
        << "| measure | data in window [s] | min | max | range | mean | dominant frequency [Hz] "
           "| cycles |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const auto& c : a.other_bed_heights) {
      out << "| " << c.name;
      for (const auto& cell : cells(c, c.run)) out << " | " << cell;
      out << " |\n";
    }
  }
}

}  // namespace

void write_markdown(const RunAnalysis& a, std::ostream& out) {
  out << "# Analysis: " << a.title << "\n\n";
  for (const auto& line : a.description) out << "- " << line << "\n";
  if (!a.description.empty()) out << "\n";
  if (!a.summary.empty()) {
    out << "## In short\n\n";
    for (const auto& line : a.summary) out << "- " << line.substr(line.find_first_not_of(' ')) << "\n";
    out << "\n";
  }
  const bool any_window = std::any_of(a.signals.begin(), a.signals.end(), [](const auto& c) {
    return c.run.coverage != Coverage::missing;
  });
  if (any_window) write_comparison(a, out);
  write_steady(a.steady, out);
  write_bubble_markdown(a.bubbles, out);
  if (!a.notes.empty()) {
    out << "\nNotes:\n\n";
    for (const auto& n : a.notes) out << "- " << n << "\n";
  }
}

void write_csv(const RunAnalysis& a, std::ostream& out) {
  out << "signal,quantity,source,value,unit\n";
  auto write = [&](const SignalComparison& c) {
    write_source_csv(c, "run", c.run, out);
    if (!c.has_experiment) return;
    write_source_csv(c, "experiment", c.experiment, out);
    write_paper_csv(c, "paper_simulation", c.paper_simulation, out);
    write_paper_csv(c, "paper_experiment", c.paper_experiment, out);
  };
  for (const auto& c : a.signals) write(c);
  for (const auto& c : a.other_bed_heights) write(c);
}

void write_spectra_csv(const RunAnalysis& a, std::ostream& out, double max_hz) {
  out << "signal,source,frequency_Hz,power\n";
  auto write = [&](const SignalComparison& c, const std::string& source,
                   const SignalAnalysis& s) {
    for (std::size_t k = 0; k < s.spectrum.power.size(); ++k) {
      if (s.spectrum.frequency_hz[k] > max_hz) break;
      out << c.name << ',' << source << ',' << number(s.spectrum.frequency_hz[k]) << ','
          << number(s.spectrum.power[k]) << '\n';
    }
  };
  for (const auto& c : a.signals) {
    write(c, "run", c.run);
    write(c, "experiment", c.experiment);
  }
  for (const auto& c : a.other_bed_heights) write(c, "run", c.run);
}

void write_steady_csv(const RunAnalysis& a, std::ostream& out) {
  out << "signal,figure,statistic,value,unit\n";
  const auto row = [&](const std::string& signal, const std::string& figure,
                       const FigureStats& f, const std::string& unit) {
    const std::pair<const char*, double> stats[] = {
        {"mean", f.mean}, {"std", f.std}, {"min", f.min}, {"max", f.max}, {"n", f.n}};
    for (const auto& [name, v] : stats)
      out << signal << ',' << figure << ',' << name << ',' << number(v) << ',' << unit << '\n';
  };
  for (const SteadySignal& s : a.steady.signals) {
    const WindowStatistics& w = s.windows;
    row(s.name, "min", w.min, s.unit);
    row(s.name, "max", w.max, s.unit);
    row(s.name, "range", w.range, s.unit);
    row(s.name, "mean", w.mean, s.unit);
    row(s.name, "dominant_frequency", w.frequency, "Hz");
    row(s.name, "cycles", w.cycles, "-");
    if (s.welch.segments > 0) {
      out << s.name << ",welch_peak,value," << number(s.welch.dominant.frequency_hz) << ",Hz\n"
          << s.name << ",welch_band_low,value," << number(s.band.low_hz) << ",Hz\n"
          << s.name << ",welch_band_high,value," << number(s.band.high_hz) << ",Hz\n";
      if (!std::isnan(s.measured_band.peak_hz))
        out << s.name << ",experiment_psd_peak,value," << number(s.measured_band.peak_hz) << ",Hz\n"
            << s.name << ",experiment_psd_band_low,value," << number(s.measured_band.low_hz) << ",Hz\n"
            << s.name << ",experiment_psd_band_high,value," << number(s.measured_band.high_hz) << ",Hz\n";
    }
  }
  write_bubble_steady_rows(a.bubbles, row);
  const FlowStatistics& f = a.steady.flow;
  if (!f.present) return;
  row("bubble_chord", "window_mean", f.chord.mean, "-");
  row("bubble_chord", "window_max", f.chord.max, "-");
  row("bubble_passages", "per_second", f.passages_per_s, "1/s");
  row("gas_flux_emulsion", "window_mean", f.flux_emulsion, "m/s");
  row("gas_flux_intermediate", "window_mean", f.flux_intermediate, "m/s");
  row("gas_flux_bubble", "window_mean", f.flux_bubble, "m/s");
  row("circulation", "window_mean", f.circulation, "m/s");
}

}  // namespace bubblebed
