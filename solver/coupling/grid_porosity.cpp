#include "solver/coupling/grid_porosity.hpp"

#include <algorithm>
#include <cmath>

#include "solver/coupling/sphere_overlap.hpp"
#include "solver/util/parallel_for.hpp"

namespace bubblebed {
namespace {

// The sphere mode's porosity is the slab's own: no transform.
double slab_porosity(double eps) { return eps; }

}  // namespace

GridPorosity::GridPorosity(const Grid& g, double diameter, double porosity_min,
                           PorosityTransform to_3d, double slab_depth)
    : grid_(g),
      radius_(0.5 * diameter),
      porosity_min_(porosity_min),
      slab_depth_(slab_depth),
      to_3d_(slab_depth > 0.0 ? &slab_porosity : to_3d),
      ax_{0.0, g.dx, g.nx},
      ay_{0.0, g.dy, g.ny},
      solid_(g),
      eps_2d_(g),
      eps_(g),
      up_(g),
      vp_(g) {
  if (diameter > std::min(g.dx, g.dy))
    throw std::invalid_argument("GridPorosity: cells must be at least one particle diameter");
}

void GridPorosity::compute(const Particles& p) {
  const long n = static_cast<long>(p.size());
  const double *x = p.x.data(), *y = p.y.data(), *vx = p.vx.data(), *vy = p.vy.data();
  shares_.resize(p.size());
  const bool spheres = slab_depth_ > 0.0;
  // the shares of each particle (independent per particle)
  parallel_for(n, [&](long begin, long end) {
    for (long i = begin; i < end; ++i)
      shares_[i] = spheres ? sphere_shares(radius_, x[i], y[i], ax_, ay_)
                           : disc_shares(radius_, x[i], y[i], ax_, ay_);
  });
  // deposit area (volume) and the velocity weighted by it, in particle order
  const double whole = spheres ? 4.0 / 3.0 * M_PI * radius_ * radius_ * radius_
                               : M_PI * radius_ * radius_;
  solid_.fill(0.0);
  up_.fill(0.0);
  vp_.fill(0.0);
  const int nx = grid_.nx;
  for (long i = 0; i < n; ++i) {
    const DiscShares& s = shares_[i];
    for (int q = 0; q < 4; ++q) {
      if (s.w[q] == 0.0) continue;
      const int k = (s.i0 + (q & 1)) + nx * (s.j0 + (q >> 1));
      const double a = s.w[q] * whole;
      solid_[k] += a;
      up_[k] += a * vx[i];
      vp_[k] += a * vy[i];
    }
  }
  const double cell = spheres ? grid_.cell_volume() * slab_depth_ : grid_.cell_volume();
  for (std::size_t k = 0; k < solid_.size(); ++k) {
    const double a = solid_[k];
    // (the shares are >= 0, disc_overlap.cpp, so eps_2D <= 1; the floor at 0
    // covers discs overlapping each other by more than the cell's void)
    eps_2d_[k] = std::max(1.0 - a / cell, 0.0);
    // eq (11) (or the transform chosen), floored at eps_min
    eps_[k] = std::max(to_3d_(eps_2d_[k]), porosity_min_);
    if (a > 0.0) {
      up_[k] /= a;
      vp_[k] /= a;
    }
  }
}

}  // namespace bubblebed
