// The bubblebed command line: `bubblebed [--case FILE] SUBCOMMAND [CASE] [--options]`.
#pragma once

#include <ostream>

namespace bubblebed {

// Parses, validates and runs a subcommand. Returns the process exit code:
// 0 success, 2 bad input (message names the option and its allowed range),
// 3 a run that failed (not settled, ...).
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace bubblebed
