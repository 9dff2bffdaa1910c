// `bubblebed run --live`: RUN_DIR/live.html (report/live_page.hpp) and the
// state it shows (render/live_state.hpp), taken from the case: the frames
// of the run beside its bed height and the probe's pressure.
#pragma once

#include <string>

#include "render/live_state.hpp"
#include "solver/config/case.hpp"
#include "solver/run/run_driver.hpp"

namespace bubblebed {

// Why a case cannot be watched live ("" when it can): the page shows the
// run's frames, and frame_interval = 0 draws none. Refused rather than
// turned on: the case a run records is the one it was given, and a restart
// may not change frame_interval.
std::string live_refusal(const Case& c);

// The traces: bed_height_p99_m in cm and the probe's pressure in Pa.
render::LiveSetup live_setup(const Case& c);

struct LiveEnding {
  render::LiveEnd end;
  std::string message;  // for the page
};
// How the loop ended, in the page's words, at simulated time `time` [s].
LiveEnding live_ending(const RunResult& r, double time);

}  // namespace bubblebed
