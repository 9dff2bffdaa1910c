// `bubblebed study accuracy`: run time against error (issue 12). The ladder
// of app/accuracy_ladder.hpp, each row measured two ways:
//
//   - short horizon: every row from one state of the bubbling bed (a run's
//     checkpoint, made by the study from the packed bed after --spin_up
//     seconds if not given), stepped --horizons ahead; at each horizon the
//     particle-position RMS difference [d_p] and the gas velocity's relative
//     L2 difference (at the cell centres of a 15 x 81 grid below 0.2 m)
//     against the row it is compared with, the observed orders of the
//     knobs, and the wall time per simulated second with its split;
//   - statistics (--statistics ROWS): runs of --duration seconds from the
//     packed bed of each seed (runs/ROW_sSEED, resumed or skipped when
//     there), their steady-part statistics (app/run_statistics.hpp) against
//     the --reference row's, whose seed-to-seed scatter is the noise floor.
//
// Writes short_horizon.csv/.md, short_horizon_orders.md, statistics.csv/.md
// and the Pareto plots (error against wall time) into --study_dir.
#pragma once

#include <ostream>
#include <string>

#include "solver/config/case.hpp"

namespace bubblebed {

struct AccuracyStudyOptions {
  std::string study_dir = "out/study";
  std::string start;                   // state of the short horizons; "" = STUDY_DIR/start.bbck
  double spin_up_s = 2.0;              // s from the packed bed to the start state
  std::string horizons = "0.01,0.02,0.05";  // s
  std::string rows = "all";            // short-horizon rows; "" = none
  std::string statistics;              // rows of the long runs; "" = none
  double duration_s = 10.0;            // s, each long run
  std::string seeds = "1,2";           // pack seeds of the long runs
  std::string reference = "reference"; // the statistics' reference row
};

// Returns the exit code: 0 done, 2 bad input, 3 the start state's run stopped.
int study_accuracy_command(const Case& c, const AccuracyStudyOptions& o, std::ostream& out,
                           std::ostream& err);

}  // namespace bubblebed
