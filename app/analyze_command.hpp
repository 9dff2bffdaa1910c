// `bubblebed analyze RUN_DIR`: the measures of MODEL.md section 6 for a run
// next to the experiment and the paper (analysis/run_analysis.hpp). Reads
// RUN_DIR/case.toml (shown in the header) and RUN_DIR/diagnostics.csv
// (columns by header name), and writes RUN_DIR/analysis.md (also printed to
// out), RUN_DIR/analysis.csv and RUN_DIR/analysis_spectra.csv. The
// experiment's data are embedded in the binary, so it runs from any
// directory.
#pragma once

#include <ostream>
#include <string>

namespace bubblebed {

// Returns the exit code: 0 done (incomplete windows are reported in the
// output and on err), 2 a missing or malformed input file (named on err).
int analyze_command(const std::string& run_dir, std::ostream& out, std::ostream& err);

}  // namespace bubblebed
