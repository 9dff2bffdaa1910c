#include "solver/run/packing.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "solver/util/random.hpp"

namespace bubblebed {

Particles insert_random(const PackingParameters& c) {
  const double r = 0.5 * c.diameter, d = c.diameter;
  const double W = c.width;
  const int n = c.count;
  const double disc_area = n * M_PI * r * r;
  const double h_fill = std::min(c.height, disc_area / (c.fill_fraction * (W - d)) + d);

  // Occupancy grid of cells of side < d / sqrt(2): at most one centre per
  // cell, and any disc overlapping a candidate lies within 2 cells.
  const double side = d / std::sqrt(2.0) * 0.999;
  const int gx = std::max(1, static_cast<int>(std::ceil(W / side)));
  const int gy = std::max(1, static_cast<int>(std::ceil(h_fill / side)));
  std::vector<int> owner(static_cast<std::size_t>(gx) * gy, -1);

  Particles p;
  p.resize(n);
  Random rng(c.seed);
  const long max_attempts = 2000L * n + 100000L;
  long attempts = 0;
  for (int placed = 0; placed < n;) {
    if (++attempts > max_attempts) {
      std::ostringstream msg;
      msg << "packing: placed only " << placed << " of particle_count = " << n
          << " particles without overlap in the insertion region " << W << " m x " << h_fill
          << " m; lower particle_count or pack_fill_fraction";
      throw PackingError(msg.str());
    }
    const double x = rng.uniform(r, W - r), y = rng.uniform(r, h_fill - r);
    const int ci = std::min(gx - 1, static_cast<int>(x / side));
    const int cj = std::min(gy - 1, static_cast<int>(y / side));
    bool free = true;
    for (int jj = std::max(0, cj - 2); free && jj <= std::min(gy - 1, cj + 2); ++jj)
      for (int ii = std::max(0, ci - 2); ii <= std::min(gx - 1, ci + 2); ++ii) {
        const int o = owner[static_cast<std::size_t>(jj) * gx + ii];
        if (o >= 0 && std::hypot(p.x[o] - x, p.y[o] - y) < d) {
          free = false;
          break;
        }
      }
    if (!free) continue;
    owner[static_cast<std::size_t>(cj) * gx + ci] = placed;
    p.x[placed] = x;
    p.y[placed] = y;
    ++placed;
  }
  return p;
}

// Quasi-static deposition: speeds above vmax are scaled down to vmax
// (translation only), so that particles land gently.
static void cap_speed(Particles& p, double vmax) {
  const double v2max = vmax * vmax;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
    if (v2 > v2max) {
      const double scale = vmax / std::sqrt(v2);
      p.vx[i] *= scale;
      p.vy[i] *= scale;
    }
  }
}

SettleResult settle(const PackingParameters& c, Dem& dem, Particles& p,
                    const std::function<void(const SettleProgress&)>& report) {
  return settle_loop(c, dem, p, cap_speed, report);
}

}  // namespace bubblebed
