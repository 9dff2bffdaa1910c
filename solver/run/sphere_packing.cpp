#include "solver/run/sphere_packing.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "solver/util/random.hpp"

namespace bubblebed {

namespace {

// Occupancy grid of cells of side < d / sqrt(3): at most one centre per
// cell, and any sphere overlapping a candidate lies within 2 cells of it.
struct Occupancy {
  double side;
  int n[3];
  std::vector<int> owner;

  Occupancy(double d, const double extent[3]) : side(d / std::sqrt(3.0) * 0.999) {
    for (int a = 0; a < 3; ++a) n[a] = std::max(1, static_cast<int>(std::ceil(extent[a] / side)));
    owner.assign(static_cast<std::size_t>(n[0]) * n[1] * n[2], -1);
  }
  int cell(int a, double x) const { return std::min(n[a] - 1, static_cast<int>(x / side)); }
  int& at(int i, int j, int k) {
    return owner[(static_cast<std::size_t>(k) * n[1] + j) * n[0] + i];
  }
};

bool free_site(Occupancy& g, const Spheres& s, double d, double x, double y, double z) {
  const int c[3] = {g.cell(0, x), g.cell(1, y), g.cell(2, z)};
  for (int k = std::max(0, c[2] - 2); k <= std::min(g.n[2] - 1, c[2] + 2); ++k)
    for (int j = std::max(0, c[1] - 2); j <= std::min(g.n[1] - 1, c[1] + 2); ++j)
      for (int i = std::max(0, c[0] - 2); i <= std::min(g.n[0] - 1, c[0] + 2); ++i) {
        const int o = g.at(i, j, k);
        if (o < 0) continue;
        const double dx = s.x[o] - x, dy = s.y[o] - y, dz = s.z[o] - z;
        if (dx * dx + dy * dy + dz * dz < d * d) return false;
      }
  return true;
}

}  // namespace

Spheres insert_random_spheres(const PackingParameters& c, double depth) {
  const double d = c.diameter, r = 0.5 * d, W = c.width;
  const int n = c.count;
  const double volume = n * M_PI * d * d * d / 6.0;
  const double h_fill = std::min(c.height, volume / (c.fill_fraction * (W - d) * (depth - d)) + d);
  const double extent[3] = {W, h_fill, depth};
  Occupancy grid(d, extent);
  Spheres s;
  s.resize(n);
  Random rng(c.seed);
  const long max_attempts = 2000L * n + 100000L;
  long attempts = 0;
  for (int placed = 0; placed < n;) {
    if (++attempts > max_attempts) {
      std::ostringstream msg;
      msg << "packing: placed only " << placed << " of particle_count = " << n
          << " spheres without overlap in the insertion region " << W << " m x " << h_fill
          << " m x " << depth << " m; lower particle_count or pack_fill_fraction";
      throw PackingError(msg.str());
    }
    const double x = rng.uniform(r, W - r), y = rng.uniform(r, h_fill - r);
    const double z = rng.uniform(r, depth - r);
    if (!free_site(grid, s, d, x, y, z)) continue;
    grid.at(grid.cell(0, x), grid.cell(1, y), grid.cell(2, z)) = placed;
    s.x[placed] = x;
    s.y[placed] = y;
    s.z[placed] = z;
    ++placed;
  }
  return s;
}

namespace {

// Speeds above vmax scaled down to vmax (translation only).
void cap_speed(Spheres& s, double vmax) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
    if (v2 > vmax * vmax) {
      const double scale = vmax / std::sqrt(v2);
      s.vx[i] *= scale;
      s.vy[i] *= scale;
      s.vz[i] *= scale;
    }
  }
}

}  // namespace

SettleResult settle_spheres(const PackingParameters& c, SphereDem& dem, Spheres& s,
                            const std::function<void(const SettleProgress&)>& report) {
  return settle_loop(c, dem, s, cap_speed, report);
}

}  // namespace bubblebed
