#include "solver/coupling/gas_interpolation.hpp"

#include <algorithm>
#include <cmath>

#include "solver/util/bin_index.hpp"

namespace bubblebed {
namespace {

// Index of the node interval [k, k+1] holding coordinate s (in node units
// from node 0), for nodes first..last, and the weight of node k+1, clamped.
struct Interval {
  int k;
  double w;
};
inline Interval locate(double s, int first, int last) {
  const int k = clamped_floor(s, first, last - 1);
  return {k, std::clamp(s - k, 0.0, 1.0)};
}

// f(a.k + i, b.k + j) bilinear, f given by value(i, j).
template <class F>
inline double bilinear(const Interval& a, const Interval& b, F&& value) {
  return (1.0 - b.w) * ((1.0 - a.w) * value(a.k, b.k) + a.w * value(a.k + 1, b.k)) +
         b.w * ((1.0 - a.w) * value(a.k, b.k + 1) + a.w * value(a.k + 1, b.k + 1));
}

}  // namespace

void interpolate_gas(const Grid& g, const XFaceField& u, const YFaceField& v, const CellField& p,
                     const double* x, const double* y, std::size_t n, const GasAtParticles& out) {
  const int nx = g.nx, ny = g.ny;
  const double inv_dx = 1.0 / g.dx, inv_dy = 1.0 / g.dy;
  for (std::size_t q = 0; q < n; ++q) {
    const double sx = x[q] * inv_dx, sy = y[q] * inv_dy;
    // nodes in x at i dx (faces) or (i + 1/2) dx (centres); in y likewise
    const Interval fx = locate(sx, 0, nx), cx = locate(sx - 0.5, 0, nx - 1);
    const Interval fy = locate(sy, 0, ny), cy = locate(sy - 0.5, 0, ny - 1);
    out.u[q] = bilinear(fx, cy, [&](int i, int j) { return u(i, j); });
    out.v[q] = bilinear(cx, fy, [&](int i, int j) { return v(i, j); });
    // pressure gradient on the interior faces only
    const Interval gx = locate(sx, 1, nx - 1), gy = locate(sy, 1, ny - 1);
    out.dpdx[q] = bilinear(gx, cy, [&](int i, int j) { return (p(i, j) - p(i - 1, j)) * inv_dx; });
    out.dpdy[q] = bilinear(cx, gy, [&](int i, int j) { return (p(i, j) - p(i, j - 1)) * inv_dy; });
  }
}

double interpolate_cells(const Grid& g, const CellField& f, double x, double y) {
  const Interval cx = locate(x / g.dx - 0.5, 0, g.nx - 1), cy = locate(y / g.dy - 0.5, 0, g.ny - 1);
  return bilinear(cx, cy, [&](int i, int j) { return f(i, j); });
}

}  // namespace bubblebed
