#include "solver/measures/bed_height.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace bubblebed {

double bed_height_top(const Particles& p, double radius) {
  double top = 0.0;
  for (double y : p.y) top = std::max(top, y);
  return top + radius;
}

double bed_height_percentile(const Particles& p, double radius, double q,
                             std::vector<double>& y) {
  if (p.size() == 0) return 0.0;
  y.assign(p.y.begin(), p.y.end());
  const std::size_t k =
      std::min(y.size() - 1, static_cast<std::size_t>(std::floor(q * (y.size() - 1))));
  std::nth_element(y.begin(), y.begin() + k, y.end());
  return y[k] + radius;
}

double bed_height_percentile(const Particles& p, double radius, double q) {
  std::vector<double> y;
  return bed_height_percentile(p, radius, q, y);
}

// Area of the part of a disc of radius r centred at height yc below h.
static double disc_area_below(double yc, double r, double h) {
  const double s = std::clamp((h - yc) / r, -1.0, 1.0);  // signed chord height / r
  return r * r * (std::asin(s) + s * std::sqrt(1.0 - s * s) + 0.5 * M_PI);
}

double area_fraction_below(const Particles& p, double radius, double width, double h) {
  double area = 0.0;
  for (double y : p.y) area += disc_area_below(y, radius, h);
  return area / (width * h);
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

}  // namespace bubblebed
