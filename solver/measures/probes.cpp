#include "solver/measures/probes.hpp"

#include <algorithm>
#include <cmath>

#include "solver/util/bin_index.hpp"

namespace bubblebed {
namespace {

// Rows j, j+1 and the weight of j+1 for height y (row centres (j+1/2) dy).
void row_pair(const Grid& g, double y, int& j, double& w) {
  const double s = y / g.dy - 0.5;
  j = clamped_floor(s, 0, g.ny - 2);
  w = std::clamp(s - j, 0.0, 1.0);
}

}  // namespace

LineAverage line_average(const Grid& g, const CellField& porosity, const CellField& pressure,
                         double height) {
  int j;
  double w;
  row_pair(g, height, j, w);
  double eps = 0.0, p = 0.0;
  for (int i = 0; i < g.nx; ++i) {
    eps += (1.0 - w) * porosity(i, j) + w * porosity(i, j + 1);
    p += (1.0 - w) * pressure(i, j) + w * pressure(i, j + 1);
  }
  return {1.0 - eps / g.nx, p / g.nx};
}

double bed_height_profile(const Grid& g, const CellField& area_porosity, double surface_fraction) {
  const auto row_solids = [&](int j) {
    double s = 0.0;
    for (int i = 0; i < g.nx; ++i) s += 1.0 - area_porosity(i, j);
    return s / g.nx;
  };
  double above = row_solids(g.ny - 1);
  if (above >= surface_fraction) return g.height;
  for (int j = g.ny - 2; j >= 0; --j) {
    const double here = row_solids(j);
    if (here >= surface_fraction) {
      // linear between the centres of rows j and j+1
      const double t = (here - surface_fraction) / (here - above);
      return g.y_centre(j) + t * g.dy;
    }
    above = here;
  }
  return 0.0;
}

double bubble_area(const Grid& g, const CellField& porosity, double threshold,
                   double below_height) {
  double cells = 0.0;
  for (int j = 0; j < g.ny && g.y_centre(j) < below_height; ++j)
    for (int i = 0; i < g.nx; ++i) cells += porosity(i, j) > threshold;
  return cells * g.cell_volume();
}

}  // namespace bubblebed
