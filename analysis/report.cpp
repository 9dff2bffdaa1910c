#include "analysis/report.hpp"

#include <sstream>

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

std::string number(double v) { return format_number("%.*g", v, 9); }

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

}  // namespace

void write_markdown(const RunAnalysis& a, std::ostream& out) {
  out << "# Analysis: " << a.title << "\n\n";
  for (const auto& line : a.description) out << "- " << line << "\n";
  if (!a.description.empty()) out << "\n";
  out << "| quantity | this run | experiment (computed) | paper: simulation | paper: experiment |\n"
      << "| --- | --- | --- | --- | --- |\n";
  for (const auto& c : a.signals) write_signal_rows(c, out);
  out << "\nExperiment: van Wachem et al., Powder Technol. 116 (2001), digitized points, "
         "computed here by the same code; paper: the seed paper's text "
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

}  // namespace bubblebed
