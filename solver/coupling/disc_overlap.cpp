#include "solver/coupling/disc_overlap.hpp"

#include <algorithm>
#include <cmath>

#include "solver/coupling/cell_shares.hpp"

namespace bubblebed {
namespace {

// S(t) for t in [-r, r] (clamped).
double chord_integral(double r, double t) {
  t = std::clamp(t, -r, r);
  const double s = std::sqrt(std::max(r * r - t * t, 0.0));
  return 0.5 * (t * s + r * r * std::asin(t / r)) + 0.25 * M_PI * r * r;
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
  return cell_shares(r, cx, cy, ax, ay, M_PI * r * r, disc_area_left_of, disc_area_quadrant);
}

}  // namespace bubblebed
