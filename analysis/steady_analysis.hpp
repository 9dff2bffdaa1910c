// The steady part of a long run (t >= 2 s to its end), beside the paper's
// one-window comparison (run_analysis.hpp):
//  - each compared signal's figures over every window (window_statistics.hpp:
//    2 s, the pressure 3 s), with the experiment's one window next to them;
//  - each signal's Welch spectrum over the whole steady part (segments of
//    kWelchSegment, half overlapping) and its peak;
//  - the flow: the bubble chord on the probe line (window means and maxima),
//    the bubble passages (kPassageOn, kPassageOff below), the gas flux
//    through the emulsion, the intermediate region and the bubbles, and the
//    circulation index, each as the statistics of its window means.
#pragma once

#include <string>
#include <vector>

#include "analysis/experiment.hpp"
#include "analysis/run_series.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/spectrum_band.hpp"
#include "analysis/window_statistics.hpp"

namespace bubblebed {

// The steady part starts here (the paper's windows start at 2 s).
inline constexpr double kSteadyStart = 2.0;  // s
// The paper's window lengths: 2 s for the solids fraction and the bed
// height, 3 s for the pressure (docs/model.md#what-is-measured).
inline constexpr double kSolidsWindow = 2.0, kBedWindow = 2.0, kPressureWindow = 3.0;  // s
// Welch segments [choice]: 4 s, a resolution of 0.25 Hz, some 10 bubble
// cycles each.
inline constexpr double kWelchSegment = 4.0;  // s
// A bubble passage [choice]: the chord fraction rises above kPassageOn (a
// bubble across a tenth of the bed, two gas cells) after it has fallen
// below kPassageOff since the last passage.
inline constexpr double kPassageOn = 0.1, kPassageOff = 0.05;

// The passages of a chord series (times strictly increasing): the times
// of their rising crossings, and their number.
std::vector<double> passage_times(const Series& chord, double on, double off);
int count_passages(const Series& chord, double on, double off);

struct SteadySignal {
  std::string name, label, unit;
  WindowStatistics windows;
  WelchSpectrum welch;         // segments = 0: the steady part is too short
  SpectrumBand band;           // the Welch spectrum's peak and half-maximum band
  SpectrumBand measured_band;  // the experiment's measured spectrum's, if it has one
  SignalAnalysis experiment;   // the experiment's window (the paper's)
  bool has_experiment = false;
};

struct FlowStatistics {
  bool present = false;              // the diagnostics hold the flow columns
  WindowStatistics chord;            // chord fraction [-]: window means and maxima
  FigureStats passages_per_s;        // 1/s, over the windows
  FigureStats flux_emulsion, flux_intermediate, flux_bubble;  // m/s, window means
  FigureStats circulation;           // m/s, window means
};

struct SteadyAnalysis {
  double start_s = kSteadyStart, end_s = 0.0;
  double window_s = 2.0;             // the flow's windows
  std::vector<SteadySignal> signals;
  FlowStatistics flow;
};

// One compared signal: its name, label, unit and experiment (the windows
// and the spectrum are analyze_steady's), the run's series, the windows'
// length and whether the signal is made relative to each window's mean.
struct SteadyInput {
  SteadySignal signal;
  const Series* series = nullptr;
  double window_s = 2.0;
  bool subtract_mean = false;
};

// For the run's series as analysed (low-passed).
SteadyAnalysis analyze_steady(const RunSeries& run, const std::vector<SteadyInput>& compared);

}  // namespace bubblebed
