// The ladder of the accuracy study: the settings it runs, one
// knob at a time around the default and a few combined, each as case
// options on top of the study's case, with the row it is compared with
// (the finest of its knob). One table, chosen by name.
#pragma once

#include <string>
#include <vector>

#include "solver/config/case.hpp"
#include "solver/util/name_table.hpp"

namespace bubblebed {

struct StudyRow {
  const char* knob;        // what the row varies ("cfd_dt", "grid", ...)
  const char* options;     // case options over the study's case, "--key value ..."
  const char* compare_to;  // the row it is measured against (itself: a reference)
  double knob_value;       // the knob's step or size, for the observed order (0: none)
  bool fresh_gas;          // start the gas from rest on its own grid (the grid rows)
  bool perturbed;          // one particle moved by 1e-9 d_p: the chaos floor
};

extern const Named<StudyRow> kStudyRows[28];

// The rows called in a comma-separated list ("all": every row); throws
// UnknownNameError naming `option` and listing the rows.
std::vector<const Named<StudyRow>*> study_rows(const std::string& option, const std::string& list);

// The study's case with the row's options (parsed as the command line
// parses them) and validated; throws BadInput.
Case row_case(const Case& base, const StudyRow& row);

// The observed order of a knob between two of its rows: ratio of their
// knob values (> 1), coarse first.
struct OrderPair {
  const char* coarse;
  const char* fine;
};
extern const OrderPair kOrderPairs[8];

}  // namespace bubblebed
