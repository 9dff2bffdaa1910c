// The bubble area (MODEL.md section 6): cells with eps_g above the
// threshold (bubble_porosity), below a height (the bed surface), m^2 of
// bed area.
#pragma once

#include "solver/gas/grid.hpp"

namespace bubblebed {

double bubble_area(const Grid& g, const CellField& porosity, double threshold, double below_height);

}  // namespace bubblebed
