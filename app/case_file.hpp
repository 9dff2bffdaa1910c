// A case file (flat TOML, the keys of solver/config/case_fields.hpp) read
// into a Case through the same CLI11 path as the command line: an unknown
// key or a bad value is an error naming the file.
#pragma once

#include <stdexcept>
#include <string>

#include "solver/config/case.hpp"

namespace bubblebed {

struct CaseFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The defaults overridden by the file's keys; not validated.
Case read_case_file(const std::string& path);

}  // namespace bubblebed
