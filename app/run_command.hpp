// `bubblebed run`: fluidize the packed bed of a case and measure it.
#pragma once

#include <ostream>

#include "solver/config/case.hpp"

namespace bubblebed {

// Restart continues with the case the run was made with (only the keys of
// restart_case.hpp may differ); RestartWithChanges lets every key differ,
// each listed as taking effect (--restart --accept_changes).
enum class RunStart { Fresh, Overwrite, Restart, RestartWithChanges };

// Runs c to c.end_time in c.run_dir (case.toml, diagnostics.csv,
// checkpoint.bbck, summary.txt). Returns the exit code: 0 done, 2 bad
// input, 3 a stability guard stopped the run, 130 interrupted (state saved).
int run_command(const Case& c, RunStart start, std::ostream& out, std::ostream& err);

}  // namespace bubblebed
