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

double bed_height_percentile(const Particles& p, double radius, double q) {
  if (p.size() == 0) return 0.0;
  std::vector<double> y(p.y);
  const std::size_t k =
      std::min(y.size() - 1, static_cast<std::size_t>(std::floor(q * (y.size() - 1))));
  std::nth_element(y.begin(), y.begin() + k, y.end());
  return y[k] + radius;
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

}  // namespace bubblebed
