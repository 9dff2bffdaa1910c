#include "solver/measures/bubbles.hpp"

#include "solver/measures/probes.hpp"

namespace bubblebed {

double bubble_area(const Grid& g, const CellField& porosity, double threshold,
                   double below_height) {
  double cells = 0.0;
  for (int j = 0; j < g.ny && g.y_centre(j) < below_height; ++j)
    for (int i = 0; i < g.nx; ++i) cells += porosity(i, j) > threshold;
  return cells * g.cell_volume();
}

double bubble_chord_fraction(const Grid& g, const CellField& porosity, double height,
                             double threshold) {
  const RowPair r = row_pair(g, height);
  int columns = 0;
  for (int i = 0; i < g.nx; ++i)
    columns += (1.0 - r.w) * porosity(i, r.j) + r.w * porosity(i, r.j + 1) > threshold;
  return static_cast<double>(columns) / g.nx;
}

}  // namespace bubblebed
