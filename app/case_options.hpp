// Binds every field of the Case to a command-line option of the same name
// (--particle_diameter ...), which is also its key in a TOML case file.
#pragma once

#include <CLI/CLI.hpp>

#include "solver/config/case.hpp"

namespace bubblebed {

void add_case_options(CLI::App& app, Case& c);

// A CLI11 error of reading case file `file` in words ("unknown key 'x' in
// case file F (...)" for a key no option has).
std::string describe_parse_error(const CLI::Error& e, const std::string& file);

// The default case file (cases/vanwachem2001.toml), embedded at build time.
const char* default_case_toml();

}  // namespace bubblebed
