#include "disc_overlap.hpp"

#include <algorithm>
#include <cmath>

namespace bubblebed {
namespace {

// S(t) for t in [-r, r] (clamped).
double chord_integral(double r, double t) {
  t = std::clamp(t, -r, r);
  const double s = std::sqrt(std::max(r * r - t * t, 0.0));
  return 0.5 * (t * s + r * r * std::asin(t / r)) + 0.25 * M_PI * r * r;
}

// The bin of coordinate x and the bin line it is near: returns the bin k
// and sets `line` to the position of the one bin line within r of x
// (or NaN): at most one exists when 2 r <= spacing.
int bin_and_line(double x, double r, const BinAxis& a, double& line, int& low_bin) {
  int k = static_cast<int>(std::floor((x - a.origin) / a.spacing));
  k = std::clamp(k, 0, a.count - 1);
  line = NAN;
  low_bin = k;
  const double lo = a.origin + k * a.spacing, hi = lo + a.spacing;
  if (k > 0 && x - r < lo) {
    line = lo;
    low_bin = k - 1;
  } else if (k < a.count - 1 && x + r > hi) {
    line = hi;
  }
  return k;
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

DiscShares disc_shares(double r, double cx, double cy, const BinAxis& ax, const BinAxis& ay) {
  double line_x, line_y;
  DiscShares s;
  bin_and_line(cx, r, ax, line_x, s.i0);
  bin_and_line(cy, r, ay, line_y, s.j0);
  const double area = M_PI * r * r;
  const bool cut_x = !std::isnan(line_x), cut_y = !std::isnan(line_y);
  // fractions left of the x line, below the y line, and in both
  const double left = cut_x ? disc_area_left_of(r, line_x - cx) / area : 1.0;
  const double below = cut_y ? disc_area_left_of(r, line_y - cy) / area : 1.0;
  double both;
  if (cut_x && cut_y)
    both = disc_area_quadrant(r, line_x - cx, line_y - cy) / area;
  else
    both = cut_x ? left : below;
  s.w = {both, below - both, left - both, 1.0 - left - below + both};
  // a share of a cell the disc only touches can come out as -1e-17
  for (double& w : s.w) w = std::max(w, 0.0);
  return s;
}

}  // namespace bubblebed
