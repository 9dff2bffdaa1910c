// `bubblebed render RUN_DIR`: frames and animations from a run's saved series,
// and the run's ParaView script (open_in_paraview.py), so that old runs get one.
#pragma once

#include <ostream>
#include <string>

#include "render/paraview_script.hpp"
#include "solver/config/case.hpp"

namespace bubblebed {

// The numbers of RUN_DIR/open_in_paraview.py from the case: the particle
// diameter, bubble_porosity, frame_speed_max, the bed width and
// frame_view_height (0: the whole bed).
render::ParaViewScene paraview_scene(const Case& c);

// Returns the exit code: 0 done, 2 no series in run_dir, 3 a failure.
int render_command(const Case& c, const std::string& run_dir, std::ostream& out, std::ostream& err);

}  // namespace bubblebed
