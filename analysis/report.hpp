// The analysis of a run as a report: a Markdown table (the run, the
// experiment computed by the same code, the paper's figures), a long CSV
// (signal, quantity, source, value, unit) and the spectra for plots.
#pragma once

#include <ostream>

#include "analysis/run_analysis.hpp"

namespace bubblebed {

void write_markdown(const RunAnalysis& a, std::ostream& out);
void write_csv(const RunAnalysis& a, std::ostream& out);
// signal, source, frequency_Hz, power (unit^2 per bin), bins up to max_hz.
void write_spectra_csv(const RunAnalysis& a, std::ostream& out, double max_hz = 50.0);
// The steady part's statistics (steady_analysis.hpp): signal, figure,
// statistic (mean, std, min, max, n over the windows), value, unit.
void write_steady_csv(const RunAnalysis& a, std::ostream& out);

}  // namespace bubblebed
