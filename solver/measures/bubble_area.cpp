#include "solver/measures/bubble_area.hpp"

namespace bubblebed {

double bubble_area(const Grid& g, const CellField& porosity, double threshold,
                   double below_height) {
  double cells = 0.0;
  for (int j = 0; j < g.ny && g.y_centre(j) < below_height; ++j)
    for (int i = 0; i < g.nx; ++i) cells += porosity(i, j) > threshold;
  return cells * g.cell_volume();
}

}  // namespace bubblebed
