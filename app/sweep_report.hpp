// SWEEP_DIR/report.html (issue 14), written by `bubblebed summarize`: the
// swept keys and their values, the case keys that every point shares and
// that differ from the paper's default, the summary table (summary.md),
// its plots (summary_*.png), the wall time of each run (sweep.md, the local
// engine's) and a link to each run's own report. Relative links only.
#pragma once

#include <string>
#include <vector>

namespace bubblebed {

// names: the runs of points.csv in order; keys: the swept keys. Returns the
// path; throws std::runtime_error when the page cannot be written.
std::string write_sweep_report(const std::string& sweep_dir, const std::vector<std::string>& keys,
                               const std::vector<std::string>& names);

}  // namespace bubblebed
