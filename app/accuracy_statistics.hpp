// The long runs of `bubblebed study accuracy` (app/accuracy_study.hpp):
// each row's runs of --duration seconds from the packed bed of each seed
// (STUDY_DIR/runs/ROW_sSEED: a finished run kept, an interrupted one
// resumed), their steady-part statistics (app/run_statistics.hpp) against
// the --reference row's, whose seed-to-seed scatter is the noise floor;
// statistics.csv/.md and statistics_pareto.png.
#pragma once

#include <ostream>

#include "app/accuracy_study.hpp"
#include "solver/config/case.hpp"

namespace bubblebed {

// Returns the exit code: 0 done, 3 the reference lacks two finished seeds,
// 130 a run was interrupted.
int statistics_study(const Case& c, const AccuracyStudyOptions& o, std::ostream& out,
                     std::ostream& err);

}  // namespace bubblebed
