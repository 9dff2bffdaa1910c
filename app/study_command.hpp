// `bubblebed study fluidization`: the fluidization curve of a case
// (run/fluidization_curve.hpp) printed as a table, with the buoyant weight
// it should level at and the velocity where it reaches 95% of it.
#pragma once

#include <ostream>
#include <string>

#include "solver/config/case.hpp"

namespace bubblebed {

// `steps`: "U:settle:average,..." [m/s, s, s]; empty: the study's default
// steps. Returns the exit code: 0 done, 2 bad steps, 3 a guard stopped it.
int study_fluidization_command(const Case& c, const std::string& steps, std::ostream& out,
                               std::ostream& err);

}  // namespace bubblebed
