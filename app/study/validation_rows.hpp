// The configurations of `bubblebed study validation`: the paper's model and
// one mechanism changed at a time, each with the argument for its value
// (docs/validation.md#what-was-tried). One table, chosen by name.
#pragma once

#include <string>
#include <vector>

#include "solver/util/name_table.hpp"

namespace bubblebed {

struct ValidationRow {
  const char* hypothesis;  // what the row tests ("the emulsion's permeability", ...)
  const char* options;     // case options over the study's case, "--key value ..."
  const char* argument;    // where its value comes from
};

extern const Named<ValidationRow> kValidationRows[11];

// The rows called in a comma-separated list ("all": every row); throws
// UnknownNameError naming `option` and listing the rows.
std::vector<const Named<ValidationRow>*> validation_rows(const std::string& option,
                                                         const std::string& list);

}  // namespace bubblebed
