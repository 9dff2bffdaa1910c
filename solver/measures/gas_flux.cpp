#include "solver/measures/gas_flux.hpp"

#include <cmath>

#include "solver/util/bin_index.hpp"

namespace bubblebed {

GasFluxByRegion gas_flux_by_region(const Grid& g, const CellField& porosity, const YFaceField& v,
                                   double height, double emulsion_porosity,
                                   double bubble_porosity) {
  // the interior face row nearest the height
  const int j = clamped_floor(height / g.dy + 0.5, 1, g.ny - 1);
  GasFluxByRegion f;
  for (int i = 0; i < g.nx; ++i) {
    const double eps = 0.5 * (porosity(i, j - 1) + porosity(i, j));
    const double q = eps * v(i, j) / g.nx;  // eps v dx / W
    if (eps > bubble_porosity)
      f.bubble += q;
    else if (eps < emulsion_porosity)
      f.emulsion += q;
    else
      f.intermediate += q;
  }
  return f;
}

}  // namespace bubblebed
