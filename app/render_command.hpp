// `bubblebed render RUN_DIR`: frames and animations from a run's saved series.
#pragma once

#include <ostream>
#include <string>

#include "solver/config/case.hpp"

namespace bubblebed {

// Returns the exit code: 0 done, 2 no series in run_dir, 3 a failure.
int render_command(const Case& c, const std::string& run_dir, std::ostream& out, std::ostream& err);

}  // namespace bubblebed
