// What the paper compares (MODEL.md section 6), for one run next to the
// experiment: solids fraction and pressure on the line 45 mm above the
// distributor and the bed height, each over the paper's window (2-4 s;
// pressure 3-6 s), with min, max, range, mean, dominant frequency and cycles
// from spectrum.hpp. The relative pressure of a run is its pressure minus
// the mean over the window; the experiment's file is already relative and
// is used as it is. The paper's own figures (its simulation and its
// experiment, read off its text: cases/reference/vanwachem2001/README.md)
// are carried as text. Writers: a Markdown table, a long CSV (signal,
// quantity, source, value, unit) and the spectra for plots.
#pragma once

#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "spectrum.hpp"

namespace bubblebed {

struct AnalysisError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A comma-separated table with a header line, columns read by name.
struct CsvTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  // The column called name, or nullptr.
  const std::vector<double>* find(const std::string& name) const;
};
// Throws AnalysisError "FILE:LINE: ..." on a bad header, a row of the wrong
// length, a field that is not a number, or no data rows. "nan" and "inf"
// parse (a diverged run writes them).
CsvTable read_csv(std::istream& in, const std::string& file_name);

// The experiment's series (cases/reference/vanwachem2001/*.csv).
struct ExperimentSeries {
  Series solids_fraction;     // -
  Series relative_pressure;   // Pa
  Series bed_height;          // m
};

// A run's series, from its diagnostics.csv.
struct RunSeries {
  Series solids_fraction;      // -, line average at 45 mm
  Series pressure;             // Pa, line average at 45 mm (absolute)
  Series bed_height_p99;       // m, the default measure
  Series bed_height_top;       // m, empty if not in the file
  Series bed_height_profile;   // m, empty if not in the file
  double step_s = 1e-3;        // sampling interval of the diagnostics
};

enum class Coverage { complete, partial, missing };

struct SignalAnalysis {
  Coverage coverage = Coverage::missing;
  WindowStats stats;
  DominantFrequency dominant;
  CycleCount cycles;
  double hysteresis_band = 0.0;   // half-width of the band around the mean
  UniformSeries series;           // the windowed (relative) signal, for plots
  PowerSpectrum spectrum;         // its rectangular power spectrum, for plots
};

// Window [start, end): covered part, stats, frequency, cycles (level = window
// mean, band = kHysteresisFraction of the range on each side). With
// subtract_mean the signal is made relative to its window mean first.
// Complete if the data reach each end of the window to within 1% of its
// length; missing if they do not overlap it.
inline constexpr double kHysteresisFraction = 0.1;
// The run's signals are low-passed by a centred moving average of this
// width before they are analysed [choice]: the simulated pressure carries
// fluctuations at 50-500 Hz (the incompressible gas answers each change of
// the porosity at once) that a pressure transducer and the digitized
// figures of the experiment (25-50 points per second) do not resolve.
inline constexpr double kRunSmoothing = 0.02;  // s
SignalAnalysis analyze_signal(const Series& s, double start_s, double end_s, double step_s,
                              bool subtract_mean);

// The paper's figures for one signal, as text ("" = not reported).
struct PaperFigures {
  std::string min, max, range, cycles;
};

struct SignalComparison {
  std::string name;    // CSV key, e.g. "solids_fraction_45mm"
  std::string label;   // e.g. "solids fraction at 45 mm"
  std::string unit;    // SI
  double start_s = 0.0, end_s = 0.0;   // the paper's window
  SignalAnalysis run, experiment;
  bool has_experiment = true;
  PaperFigures paper_simulation, paper_experiment;
};

struct RunAnalysis {
  std::string title;                       // e.g. the run directory
  std::vector<std::string> description;    // lines about the run (case keys)
  std::vector<SignalComparison> signals;   // solids fraction, relative pressure, bed height (p99)
  std::vector<SignalComparison> other_bed_heights;   // top, profile (run only)
  std::vector<std::string> notes;          // incomplete or missing windows, ...
  std::string smoothing;                   // how the run's signals were low-passed
};

RunAnalysis analyze_run(const RunSeries& run, const ExperimentSeries& experiment);

void write_markdown(const RunAnalysis& a, std::ostream& out);
void write_csv(const RunAnalysis& a, std::ostream& out);
// signal, source, frequency_Hz, power (unit^2 per bin), bins up to max_hz.
void write_spectra_csv(const RunAnalysis& a, std::ostream& out, double max_hz = 50.0);

}  // namespace bubblebed
