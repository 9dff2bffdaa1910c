// A particle's shares of up to 2 x 2 bins of a 2D binning, for any round
// shape whose measure left of a line and in a quadrant is known in closed
// form: a disc's area (disc_overlap.hpp), a sphere's volume in the columns
// of a grid (sphere_overlap.hpp). The shape is as wide as 2 r, at most one
// bin wide, so it crosses at most one bin line along each axis.
#pragma once

#include <algorithm>
#include <cmath>

#include "solver/coupling/disc_overlap.hpp"
#include "solver/util/bin_index.hpp"

namespace bubblebed {

// The bin line a shape of radius r centred at x crosses along one axis, if
// any (at most one when 2 r <= spacing): the bin k of x, the lower of the
// two bins either side of the line (k itself without a line) and the side
// of the line the centre is on (0 below, 1 above). Both bins exist: the
// line is never the end of the first or the last bin, which extend to
// infinity.
struct AxisCut {
  int low_bin;
  bool cut;
  double line;  // m
  int centre_side;
};
inline AxisCut axis_cut(double x, double r, const BinAxis& a) {
  const int k = clamped_floor((x - a.origin) / a.spacing, 0, a.count - 1);
  const double lo = a.origin + k * a.spacing, hi = lo + a.spacing;
  if (k > 0 && x - r < lo) return {k - 1, true, lo, 1};
  if (k < a.count - 1 && x + r > hi) return {k, true, hi, 0};
  return {k, false, 0.0, 0};
}

// Shares indexed w[a + 2 b], a, b = 0 for the lower bin, 1 for the upper,
// as fractions of `whole` (the shape's area or volume): left_of(r, a) is
// the measure with x < a of the shape centred at the origin, quadrant(r, a,
// b) with x < a and y < b. A bin the shape does not reach gets exactly 0
// (not a round-off residue of the other shares), so that no caller deposits
// into it or reads from it: across no line the upper bins; across both
// lines the bin diagonal to the centre's when the corner lies outside.
template <class LeftOf, class Quadrant>
DiscShares cell_shares(double r, double cx, double cy, const BinAxis& ax, const BinAxis& ay,
                       double whole, LeftOf left_of, Quadrant quadrant) {
  const AxisCut x = axis_cut(cx, r, ax), y = axis_cut(cy, r, ay);
  DiscShares s{x.low_bin, y.low_bin, {1.0, 0.0, 0.0, 0.0}};
  // fractions left of the x line and below the y line
  const double left = x.cut ? left_of(r, x.line - cx) / whole : 1.0;
  const double below = y.cut ? left_of(r, y.line - cy) / whole : 1.0;
  if (x.cut && !y.cut) {
    s.w = {left, 1.0 - left, 0.0, 0.0};
  } else if (y.cut && !x.cut) {
    s.w = {below, 0.0, 1.0 - below, 0.0};
  } else if (x.cut && y.cut) {
    const double dx = x.line - cx, dy = y.line - cy;
    if (dx * dx + dy * dy < r * r) {
      // the corner inside: all four bins, by the quadrant {x < line, y < line}
      const double both = quadrant(r, dx, dy) / whole;
      s.w = {both, below - both, left - both, 1.0 - left - below + both};
      // a share of a bin the shape barely reaches can come out as -1e-17
      for (double& w : s.w) w = std::max(w, 0.0);
    } else {
      // the corner outside: the two bins across one line each hold the
      // shape's part beyond that line, the diagonal bin none
      const double across_x = x.centre_side == 0 ? 1.0 - left : left;
      const double across_y = y.centre_side == 0 ? 1.0 - below : below;
      const int a = x.centre_side, b = y.centre_side;
      s.w = {0.0, 0.0, 0.0, 0.0};
      s.w[(1 - a) + 2 * b] = across_x;
      s.w[a + 2 * (1 - b)] = across_y;
      s.w[a + 2 * b] = 1.0 - across_x - across_y;
    }
  }
  return s;
}

}  // namespace bubblebed
