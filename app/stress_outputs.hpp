// The files of `bubblebed stress` (app/stress_map.hpp): a point's outcome
// (STRESS_DIR/runs/NAME/outcome.csv), and the map's tables and pictures.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "app/stress_map.hpp"

namespace bubblebed {

// outcomes.csv and .md, stable_cfd_dt.md, map_SCHEME.png; the exit code:
// 0, or 5 when a point ended in a defect (crash, hang, unexplained).
int write_stress_outputs(const Case& c, const StressOptions& o,
                         const std::vector<StressPoint>& points, std::ostream& out,
                         std::ostream& err);

}  // namespace bubblebed
