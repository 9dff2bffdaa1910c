#include "solver/coupling/sphere_overlap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "solver/coupling/cell_shares.hpp"

namespace bubblebed {
namespace {

// Gauss-Legendre nodes and weights on [-1, 1], 20 points (the positive half;
// the rule is symmetric).
constexpr std::array<double, 10> kNodes = {
    0.07652652113349734, 0.2277858511416451, 0.37370608871541955, 0.5108670019508271,
    0.636053680726515,   0.7463319064601508, 0.8391169718222188,  0.9122344282513258,
    0.9639719272779138,  0.9931285991850949};
constexpr std::array<double, 10> kWeights = {
    0.15275338713072578, 0.14917298647260366, 0.14209610931838187, 0.13168863844917653,
    0.11819453196151825, 0.10193011981724026, 0.08327674157670467, 0.06267204833410944,
    0.04060142980038622, 0.017614007139153273};

// integral of pi (r^2 - x^2) dx over [x0, x1]
double slice_volume(double r, double x0, double x1) {
  const auto f = [r](double x) { return M_PI * (r * r * x - x * x * x / 3.0); };
  return x1 > x0 ? f(x1) - f(x0) : 0.0;
}

// integral over x in [-c, x1] of the area of the slice disc (radius
// sqrt(r^2 - x^2)) below y = b, with x = c sin(theta)
double cut_slices_volume(double r, double b, double c, double x1) {
  const double t0 = -0.5 * M_PI, t1 = std::asin(std::clamp(x1 / c, -1.0, 1.0));
  const double mid = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
  double sum = 0.0;
  for (std::size_t k = 0; k < kNodes.size(); ++k)
    for (double side : {-1.0, 1.0}) {
      const double theta = mid + side * half * kNodes[k], x = c * std::sin(theta);
      const double rho = std::sqrt(std::max(r * r - x * x, 0.0));
      sum += kWeights[k] * disc_area_left_of(rho, b) * c * std::cos(theta);
    }
  return half * sum;
}

}  // namespace

double sphere_volume_left_of(double r, double a) {
  const double h = r + std::clamp(a, -r, r);
  return M_PI * h * h * (3.0 * r - h) / 3.0;
}

double sphere_volume_quadrant(double r, double a, double b) {
  if (a <= -r || b <= -r) return 0.0;
  a = std::min(a, r);
  if (b >= r) return sphere_volume_left_of(r, a);
  const double c = std::sqrt(r * r - b * b);
  double v = c > 0.0 && a > -c ? cut_slices_volume(r, b, c, std::min(a, c)) : 0.0;
  if (b > 0.0)  // |x| > c: the slices lie wholly below y = b
    v += slice_volume(r, -r, std::min(a, -c)) + slice_volume(r, c, a);
  return v;
}

DiscShares sphere_shares(double r, double cx, double cy, const BinAxis& ax, const BinAxis& ay) {
  return cell_shares(r, cx, cy, ax, ay, 4.0 / 3.0 * M_PI * r * r * r, sphere_volume_left_of,
                     sphere_volume_quadrant);
}

}  // namespace bubblebed
