// `bubblebed bench pair`: a run alone, then two of it side by side, each a
// process of its own, and the ratio of their wall times. On a machine
// where two runs collapse (their threads spinning at barriers while the
// thread they wait for is descheduled) the ratio is far above 2; the
// solver's thread governor (solver/run/thread_governor.hpp) keeps it near
// 2 on two cores.
#pragma once

#include <ostream>
#include <string>

#include "app/command/command.hpp"

namespace bubblebed {

// `seconds` simulated by each run, output off, from c's pack file (packed
// first if absent); `program`: this program. Prints the wall times and the
// ratios; ok unless a run fails.
ExitCode bench_pair(const Case& c, double seconds, const std::string& program,
                    std::ostream& out, std::ostream& err);

}  // namespace bubblebed
