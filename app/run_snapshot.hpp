// The output instants of a run: which steps write series and frames, and
// the snapshot of the solver state they carry, holding only the fields that
// the case asks for (output_fields, and what the frames draw): a field not
// asked for is neither computed nor copied.
#pragma once

#include "render/run_output.hpp"
#include "solver/config/case.hpp"
#include "solver/run/run_driver.hpp"
#include "solver/run/simulation.hpp"

namespace bubblebed {

struct OutputPlan {
  long series_every = 0, frame_every = 0;  // CFD steps; 0 = never
  bool series_at(long step) const { return series_every > 0 && step % series_every == 0; }
  bool frame_at(long step) const { return frame_every > 0 && step % frame_every == 0; }
};

OutputPlan output_plan(const Case& c);
// The render options of the case (frame_scenes, frame_colour and
// output_fields by render's name tables); throws UnknownNameError naming
// the option and listing the valid names.
render::OutputOptions output_options(const Case& c);
render::Snapshot take_snapshot(const Simulation& s, const Case& c,
                               const render::OutputOptions& options, bool series, bool frame,
                               long frame_index);

}  // namespace bubblebed
