// What --restart may change (issue 13). A checkpoint holds the case it was
// written with (run/checkpoint.hpp); a restart compares the case given now
// with it, key by key. The keys that change no result may differ and take
// effect (kRestartChangeable); any other difference refuses the restart,
// naming every key with both values, because the run would silently become
// another run.
#pragma once

#include <string>
#include <vector>

#include "solver/config/case.hpp"

namespace bubblebed {

// end_time (to extend a run), threads (results are the same for any
// count), checkpoint_interval, run_dir (a moved directory) and pack_file
// (a restart starts from its checkpoint, not the packing).
extern const char* const kRestartChangeable[5];

struct RestartDifference {
  std::string key, run_value, given_value;
  bool takes_effect;  // a key of kRestartChangeable
};

// The keys whose values differ between the run's case (its to_toml text)
// and the case given, in the order of the case's keys.
std::vector<RestartDifference> restart_differences(const std::string& run_case_toml,
                                                   const Case& given);

}  // namespace bubblebed
