#include "analysis/accuracy_errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace bubblebed {
namespace {

void require_same_size(std::size_t a, std::size_t b, const char* what) {
  if (a != b || a == 0)
    throw std::invalid_argument(std::string(what) + ": arrays of different sizes or empty");
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

double position_rms(const std::vector<double>& xa, const std::vector<double>& ya,
                    const std::vector<double>& xb, const std::vector<double>& yb, double length) {
  require_same_size(xa.size(), xb.size(), "position_rms");
  require_same_size(ya.size(), yb.size(), "position_rms");
  require_same_size(xa.size(), ya.size(), "position_rms");
  double sum = 0.0;
  for (std::size_t i = 0; i < xa.size(); ++i) {
    const double dx = xa[i] - xb[i], dy = ya[i] - yb[i];
    sum += dx * dx + dy * dy;
  }
  return std::sqrt(sum / static_cast<double>(xa.size())) / length;
}

double relative_l2(const std::vector<double>& a, const std::vector<double>& b) {
  require_same_size(a.size(), b.size(), "relative_l2");
  double diff = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff += (a[i] - b[i]) * (a[i] - b[i]);
    norm += b[i] * b[i];
  }
  return std::sqrt(diff / norm);
}

double observed_order(double e_coarse, double e_fine, double ratio) {
  if (!(e_coarse > 0.0) || !(e_fine > 0.0) || !(ratio > 1.0))
    return std::numeric_limits<double>::quiet_NaN();
  return std::log(e_coarse / e_fine) / std::log(ratio);
}

std::vector<double> density_histogram(const std::vector<double>& values, double lo, double hi,
                                      int bins) {
  if (!(hi > lo) || bins < 1) throw std::invalid_argument("density_histogram: empty range");
  std::vector<double> h(static_cast<std::size_t>(bins), 0.0);
  if (values.empty()) return h;
  const double width = (hi - lo) / bins;
  for (double v : values) {
    const double k = std::floor((v - lo) / width);
    h[static_cast<std::size_t>(std::clamp(k, 0.0, bins - 1.0))] += 1.0;
  }
  for (double& x : h) x /= static_cast<double>(values.size()) * width;
  return h;
}

double l1_distance(const std::vector<double>& p, const std::vector<double>& q, double bin_width) {
  require_same_size(p.size(), q.size(), "l1_distance");
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) sum += std::abs(p[i] - q[i]);
  return sum * bin_width;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  require_same_size(a.size(), b.size(), "rms_difference");
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

ScatterComparison compare_to_reference(const std::vector<double>& values,
                                       const std::vector<double>& reference) {
  if (values.empty() || reference.empty())
    throw std::invalid_argument("compare_to_reference: no values");
  ScatterComparison c;
  c.value = mean(values);
  c.reference = mean(reference);
  c.error = std::abs(c.value - c.reference);
  const auto [lo, hi] = std::minmax_element(reference.begin(), reference.end());
  c.scatter = *hi - *lo;
  return c;
}

}  // namespace bubblebed
