// Where the gas goes through the bed: the superficial gas velocity through
// the horizontal row of y-faces nearest a height (the probe's), split by
// the porosity of each face (the mean of its two cells) into the emulsion
// (eps_g < emulsion_porosity), the intermediate region and the bubbles
// (eps_g > bubble_porosity). Each part is sum eps_f v_f dx / W over its
// faces [m/s], so the three add up to the mean superficial velocity through
// the row: U in a steady bed (mass conservation), less the change of the
// gas volume below the row while the bed expands or collapses.
#pragma once

#include "solver/gas/grid.hpp"

namespace bubblebed {

struct GasFluxByRegion {
  double emulsion = 0.0, intermediate = 0.0, bubble = 0.0;  // m/s, superficial
  double total() const { return emulsion + intermediate + bubble; }
};

GasFluxByRegion gas_flux_by_region(const Grid& g, const CellField& porosity, const YFaceField& v,
                                   double height, double emulsion_porosity,
                                   double bubble_porosity);

}  // namespace bubblebed
