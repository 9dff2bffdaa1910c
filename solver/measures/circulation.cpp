#include "solver/measures/circulation.hpp"

namespace bubblebed {

double circulation_index(const Particles& p, double width) {
  double centre = 0.0, walls = 0.0;
  long n_centre = 0, n_walls = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.y[i] > kCirculationBottom && p.y[i] < kCirculationTop)) continue;
    const double s = p.x[i] / width;  // 0 .. 1 across the bed
    if (s > 0.4 && s < 0.6) {
      centre += p.vy[i];
      ++n_centre;
    } else if (s < 0.2 || s > 0.8) {
      walls += p.vy[i];
      ++n_walls;
    }
  }
  if (n_centre == 0 || n_walls == 0) return 0.0;
  return centre / n_centre - walls / n_walls;
}

}  // namespace bubblebed
