#include "solver/coupling/disc_overlap.hpp"

#include <algorithm>
#include <cmath>

#include "solver/util/bin_index.hpp"

namespace bubblebed {
namespace {

// S(t) for t in [-r, r] (clamped).
double chord_integral(double r, double t) {
  t = std::clamp(t, -r, r);
  const double s = std::sqrt(std::max(r * r - t * t, 0.0));
  return 0.5 * (t * s + r * r * std::asin(t / r)) + 0.25 * M_PI * r * r;
}

// The bin line a disc of radius r centred at x crosses along one axis, if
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
AxisCut axis_cut(double x, double r, const BinAxis& a) {
  const int k = clamped_floor((x - a.origin) / a.spacing, 0, a.count - 1);
  const double lo = a.origin + k * a.spacing, hi = lo + a.spacing;
  if (k > 0 && x - r < lo) return {k - 1, true, lo, 1};
  if (k < a.count - 1 && x + r > hi) return {k, true, hi, 0};
  return {k, false, 0.0, 0};
}

}  // namespace

double disc_area_left_of(double r, double a) { return 2.0 * chord_integral(r, a); }

double disc_area_quadrant(double r, double a, double b) {
  if (a <= -r || b <= -r) return 0.0;
  a = std::min(a, r);
  if (b >= r) return 2.0 * chord_integral(r, a);
  const double c = std::sqrt(r * r - b * b);
  // |x| <= c: the chord is cut at y = b, length b + s
  const double lo = -c, hi = std::min(a, c);
  const double middle =
      hi > lo ? b * (hi - lo) + chord_integral(r, hi) - chord_integral(r, lo) : 0.0;
  if (b < 0.0) return middle;  // |x| > c: the chord lies wholly above y = b
  // |x| > c: the whole chord 2 s is below y = b
  double outer = 2.0 * chord_integral(r, std::min(a, -c));
  if (a > c) outer += 2.0 * (chord_integral(r, a) - chord_integral(r, c));
  return middle + outer;
}

double disc_rectangle_overlap(double r, double cx, double cy, double x0, double x1, double y0,
                              double y1) {
  const double a0 = x0 - cx, a1 = x1 - cx, b0 = y0 - cy, b1 = y1 - cy;
  return disc_area_quadrant(r, a1, b1) - disc_area_quadrant(r, a0, b1) -
         disc_area_quadrant(r, a1, b0) + disc_area_quadrant(r, a0, b0);
}

// Shares indexed w[a + 2 b], a, b = 0 for the lower bin, 1 for the upper.
// A bin the disc does not reach gets exactly 0 (not a round-off residue of
// the other shares), so that no caller deposits into it or reads from it:
// across no line the upper bins; across both lines the bin diagonal to the
// centre's when the corner lies outside the disc.
DiscShares disc_shares(double r, double cx, double cy, const BinAxis& ax, const BinAxis& ay) {
  const AxisCut x = axis_cut(cx, r, ax), y = axis_cut(cy, r, ay);
  DiscShares s{x.low_bin, y.low_bin, {1.0, 0.0, 0.0, 0.0}};
  const double area = M_PI * r * r;
  // fractions left of the x line and below the y line
  const double left = x.cut ? disc_area_left_of(r, x.line - cx) / area : 1.0;
  const double below = y.cut ? disc_area_left_of(r, y.line - cy) / area : 1.0;
  if (x.cut && !y.cut) {
    s.w = {left, 1.0 - left, 0.0, 0.0};
  } else if (y.cut && !x.cut) {
    s.w = {below, 0.0, 1.0 - below, 0.0};
  } else if (x.cut && y.cut) {
    const double dx = x.line - cx, dy = y.line - cy;
    if (dx * dx + dy * dy < r * r) {
      // the corner inside: all four bins, by the quadrant {x < line, y < line}
      const double both = disc_area_quadrant(r, dx, dy) / area;
      s.w = {both, below - both, left - both, 1.0 - left - below + both};
      // a share of a bin the disc barely reaches can come out as -1e-17
      for (double& w : s.w) w = std::max(w, 0.0);
    } else {
      // the corner outside: the two bins across one line each hold the
      // disc's part beyond that line, the diagonal bin none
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
