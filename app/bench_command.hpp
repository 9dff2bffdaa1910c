// `bubblebed bench dem`: ns per particle-step of the settled bed.
#pragma once

#include <ostream>

#include "case.hpp"

namespace bubblebed {

int bench_dem_command(const Case& c, long steps, std::ostream& out, std::ostream& err);

}  // namespace bubblebed
