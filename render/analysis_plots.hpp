// render/analysis_plots.hpp: the plots of `bubblebed analyze`,
// offscreen VTK charts as PNG next to the analysis table:
//   bed_height.png         the run's bed heights against time, the experiment's overlaid
//   solids_fraction.png    solids fraction at 45 mm, the experiment's overlaid
//   relative_pressure.png  relative pressure at 45 mm, the experiment's overlaid
//   pressure_spectrum.png  power spectra of the relative pressure in the paper's window
//   pressure_psd.png       the pressure's Welch spectrum of the steady part against the
//                          experiment's measured spectrum, each over its peak
// The run's signals are drawn as analysed (low-passed, run_analysis.hpp).
#pragma once

#include <string>
#include <vector>

#include "analysis/run_analysis.hpp"

namespace bubblebed::render {

// Writes the four PNGs into dir; returns their paths.
std::vector<std::string> write_analysis_plots(const std::string& dir, const RunSeries& run,
                                              const ExperimentSeries& experiment,
                                              const RunAnalysis& analysis);

}  // namespace bubblebed::render
