#include "run_analysis.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace bubblebed {

namespace {

// The paper's windows (MODEL.md section 6).
constexpr double kBedWindowStart = 2.0, kBedWindowEnd = 4.0;             // s
constexpr double kPressureWindowStart = 3.0, kPressureWindowEnd = 6.0;   // s
// The experiment's digitized points are resampled at this step for the FFT.
constexpr double kExperimentStep = 1e-3;   // s
// A window is complete if the data reach each end within this fraction of it.
constexpr double kCoverageTolerance = 0.01;

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

std::string format(const char* fmt, double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, decimals, v);
  return buf;
}

std::string fixed(double v, int decimals) { return format("%.*f", v, decimals); }

// The paper's figures for one signal: cases/reference/vanwachem2001/README.md.
SignalComparison make_signal(const std::string& name, const std::string& label,
                             const std::string& unit, double start_s, double end_s) {
  SignalComparison c;
  c.name = name;
  c.label = label;
  c.unit = unit;
  c.start_s = start_s;
  c.end_s = end_s;
  return c;
}

SignalComparison solids_fraction_signal() {
  SignalComparison c = make_signal("solids_fraction_45mm", "solids fraction at 45 mm", "-",
                                   kBedWindowStart, kBedWindowEnd);
  c.paper_simulation = {"slightly below 0.125", "0.525 (= 1 - eps_mf)", "", "a bit over 4 in 2 s"};
  c.paper_experiment = {"about 0.15", "just over 0.5", "", "about 5.5 in 2 s"};
  return c;
}

SignalComparison pressure_signal() {
  SignalComparison c = make_signal("relative_pressure_45mm", "relative pressure at 45 mm", "Pa",
                                   kPressureWindowStart, kPressureWindowEnd);
  c.paper_simulation = {"", "", "amplitude very close to experiment", "about 6.5 in 3 s"};
  c.paper_experiment = {"", "", "", "about 7 in 3 s"};
  return c;
}

SignalComparison bed_height_signal(const std::string& measure) {
  SignalComparison c = make_signal("bed_height_" + measure, "bed height (" + measure + ")", "m",
                                   kBedWindowStart, kBedWindowEnd);
  c.paper_simulation = {"slightly above 0.10 m", "slightly above 0.16 m", "", "about 4.5 in 2-4 s"};
  c.paper_experiment = {"slightly below 0.10 m", "slightly below 0.16 m", "", "about 5.5 in 2-4 s"};
  return c;
}

// Decimals for printing values of a signal with this unit.
int decimals_for(const std::string& unit) {
  if (unit == "Pa") return 1;
  if (unit == "m") return 4;
  return 3;
}

std::string window_note(const std::string& label, const SignalComparison& c,
                        const SignalAnalysis& a) {
  std::ostringstream note;
  note << label << ": " << c.label << ", window " << fixed(c.start_s, 0) << "-"
       << fixed(c.end_s, 0) << " s ";
  if (a.coverage == Coverage::missing)
    note << "missing (no data in it)";
  else
    note << "incomplete: data cover " << fixed(a.stats.start_s, 3) << "-"
         << fixed(a.stats.end_s, 3) << " s only; figures are over that part";
  return note.str();
}

void add_notes(const SignalComparison& c, std::vector<std::string>& notes) {
  if (c.run.coverage != Coverage::complete) notes.push_back(window_note("run", c, c.run));
  if (c.has_experiment && c.experiment.coverage != Coverage::complete)
    notes.push_back(window_note("experiment", c, c.experiment));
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

std::string number(double v) { return format("%.*g", v, 9); }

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

const std::vector<double>* CsvTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return &columns[i];
  return nullptr;
}

CsvTable read_csv(std::istream& in, const std::string& file_name) {
  CsvTable table;
  std::string line;
  int line_number = 0;
  auto fail = [&](const std::string& what) {
    throw AnalysisError(file_name + ":" + std::to_string(line_number) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    const std::vector<std::string> fields = split_fields(line);
    if (table.names.empty()) {
      for (const auto& f : fields)
        if (f.empty()) fail("empty column name in the header");
      table.names = fields;
      table.columns.resize(fields.size());
      continue;
    }
    if (fields.size() != table.names.size())
      fail(std::to_string(fields.size()) + " fields, the header has " +
           std::to_string(table.names.size()));
    for (std::size_t i = 0; i < fields.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(fields[i].c_str(), &end);
      if (fields[i].empty() || *end != '\0')
        fail("column " + table.names[i] + ": '" + fields[i] + "' is not a number");
      table.columns[i].push_back(v);
    }
  }
  if (table.names.empty()) throw AnalysisError(file_name + ": empty file (no header line)");
  if (table.columns[0].empty()) throw AnalysisError(file_name + ": no data rows");
  return table;
}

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

RunAnalysis analyze_run(const RunSeries& raw, const ExperimentSeries& experiment) {
  RunAnalysis a;
  RunSeries run = raw;
  for (Series* s : {&run.solids_fraction, &run.pressure, &run.bed_height_p99, &run.bed_height_top,
                    &run.bed_height_profile})
    if (!s->t_s.empty()) *s = moving_average(*s, kRunSmoothing);
  std::ostringstream line;
  line << "run signals low-passed by a centred " << 1e3 * kRunSmoothing
       << " ms moving average before analysis";
  const Series raw_pressure = clip_to_window(raw.pressure, 3.0, 6.0);
  if (raw_pressure.t_s.size() >= 2)
    line << "; the raw pressure at 45 mm spans " << window_stats(raw_pressure).range
         << " Pa in 3-6 s";
  a.smoothing = line.str();
  SignalComparison solids = solids_fraction_signal();
  solids.run = analyze_signal(run.solids_fraction, solids.start_s, solids.end_s, run.step_s, false);
  solids.experiment = analyze_signal(experiment.solids_fraction, solids.start_s, solids.end_s,
                                     kExperimentStep, false);
  SignalComparison pressure = pressure_signal();
  pressure.run = analyze_signal(run.pressure, pressure.start_s, pressure.end_s, run.step_s, true);
  pressure.experiment = analyze_signal(experiment.relative_pressure, pressure.start_s,
                                       pressure.end_s, kExperimentStep, false);
  a.signals = {solids, pressure};
  const std::pair<std::string, const Series*> heights[] = {
      {"p99", &run.bed_height_p99}, {"top", &run.bed_height_top},
      {"profile", &run.bed_height_profile}};
  for (const auto& [measure, series] : heights) {
    if (series->t_s.empty()) continue;
    SignalComparison h = bed_height_signal(measure);
    h.run = analyze_signal(*series, h.start_s, h.end_s, run.step_s, false);
    // The experiment is compared once, with the default measure.
    h.has_experiment = measure == "p99";
    if (h.has_experiment)
      h.experiment = analyze_signal(experiment.bed_height, h.start_s, h.end_s, kExperimentStep,
                                    false);
    (h.has_experiment ? a.signals : a.other_bed_heights).push_back(h);
  }
  for (const auto& c : a.signals) add_notes(c, a.notes);
  for (const auto& c : a.other_bed_heights) add_notes(c, a.notes);
  return a;
}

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
