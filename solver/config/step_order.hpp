// The order of the two solvers within a CFD step, by name (step_order):
//   sequential, the paper's: the DEM substeps, then the gas step with the
//     particles where the substeps left them;
//   overlapped: the gas step beside the DEM substeps, one on each core,
//     the gas seeing the particles of the step's start (a lag of one CFD
//     step in the gas's porosity and sources, and in the local porosity
//     the drag sees). It changes results within the scheme's first-order
//     error in dt_g; docs/performance.md "Overlapped steps" gives its cost
//     and its error.
#pragma once

#include "solver/util/name_table.hpp"

namespace bubblebed {

enum class StepOrder { sequential, overlapped };
inline constexpr Named<StepOrder> kStepOrders[] = {{"sequential", StepOrder::sequential},
                                                   {"overlapped", StepOrder::overlapped}};

}  // namespace bubblebed
