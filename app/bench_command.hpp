// `bubblebed bench dem`: ns per particle-step of the settled bed.
#pragma once

#include <ostream>

#include "solver/config/case.hpp"

namespace bubblebed {

// Times `repeats` runs of `steps` DEM steps for 1 and 2 threads; prints the
// median, min and max ns per particle-step.
int bench_dem_command(const Case& c, long steps, int repeats, std::ostream& out,
                      std::ostream& err);

}  // namespace bubblebed
