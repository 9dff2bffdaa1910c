#include "analysis/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/FFT>

namespace bubblebed {

namespace {

// Padding of the spectrum searched for the peak: at least 8 N points, so
// that the parabola spans 1/4 of the main lobe.
constexpr std::size_t kPeakPadFactor = 8;
// Samples a resampling may make (1e8 doubles: 800 MB): more means a time
// column gone wrong, not a run.
constexpr double kMaxResampledSamples = 1e8;

// Linear interpolation of s at t, t inside [first t, last t].
double interpolate(const Series& s, double t) {
  const auto hi = std::upper_bound(s.t_s.begin(), s.t_s.end(), t);
  if (hi == s.t_s.begin()) return s.value.front();
  if (hi == s.t_s.end()) return s.value.back();
  const std::size_t i = static_cast<std::size_t>(hi - s.t_s.begin()) - 1;
  const double w = (t - s.t_s[i]) / (s.t_s[i + 1] - s.t_s[i]);
  return s.value[i] + w * (s.value[i + 1] - s.value[i]);
}

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// Hann taper w_i = sin^2(pi i/(n-1)), or 1.
double taper_weight(Taper taper, std::size_t i, std::size_t n) {
  if (taper == Taper::rectangular) return 1.0;
  const double s = std::sin(M_PI * static_cast<double>(i) / static_cast<double>(n - 1));
  return s * s;
}

// One-sided periodogram of the de-meaned, tapered values zero-padded to m
// points, normalised as in the header.
PowerSpectrum periodogram(const std::vector<double>& values, double step_s, std::size_t m,
                          Taper taper) {
  const std::size_t n = values.size();
  if (n < 2) throw std::invalid_argument("spectrum: need at least 2 samples");
  const double mean = mean_of(values);
  std::vector<double> padded(m, 0.0);
  double taper_power = 0.0;   // S = sum w^2
  for (std::size_t i = 0; i < n; ++i) {
    const double w = taper_weight(taper, i, n);
    padded[i] = w * (values[i] - mean);
    taper_power += w * w;
  }
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> x;
  fft.fwd(x, padded);
  PowerSpectrum s;
  s.bin_width_hz = 1.0 / (static_cast<double>(m) * step_s);
  const double scale = 1.0 / (taper_power * static_cast<double>(m));
  for (std::size_t k = 0; k <= m / 2; ++k) {
    // Bins k and m - k are the same frequency: count them once, doubled.
    const bool unpaired = (k == 0) || (2 * k == m);
    s.frequency_hz.push_back(static_cast<double>(k) * s.bin_width_hz);
    s.power.push_back((unpaired ? 1.0 : 2.0) * scale * std::norm(x[k]));
  }
  return s;
}

std::size_t next_power_of_two(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p *= 2;
  return p;
}

}  // namespace

void check_series(const Series& s) {
  if (s.t_s.size() != s.value.size())
    throw std::invalid_argument("series: time and value columns differ in length");
  for (std::size_t i = 0; i < s.t_s.size(); ++i) {
    if (!std::isfinite(s.t_s[i]) || !std::isfinite(s.value[i]))
      throw std::invalid_argument("series: non-finite sample");
    if (i > 0 && !(s.t_s[i] > s.t_s[i - 1]))
      throw std::invalid_argument("series: times not strictly increasing");
  }
}

Series clip_to_window(const Series& s, double start_s, double end_s) {
  Series out;
  if (s.t_s.empty()) return out;
  const double a = std::max(start_s, s.t_s.front());
  const double b = std::min(end_s, s.t_s.back());
  if (!(a < b)) return out;
  out.t_s.push_back(a);
  out.value.push_back(interpolate(s, a));
  for (std::size_t i = 0; i < s.t_s.size(); ++i) {
    if (s.t_s[i] > a && s.t_s[i] < b) {
      out.t_s.push_back(s.t_s[i]);
      out.value.push_back(s.value[i]);
    }
  }
  out.t_s.push_back(b);
  out.value.push_back(interpolate(s, b));
  return out;
}

WindowStats window_stats(const Series& clipped) {
  if (clipped.t_s.size() < 2) throw std::invalid_argument("window_stats: empty window");
  WindowStats w;
  w.start_s = clipped.t_s.front();
  w.end_s = clipped.t_s.back();
  const auto [lo, hi] = std::minmax_element(clipped.value.begin(), clipped.value.end());
  w.min = *lo;
  w.max = *hi;
  w.range = w.max - w.min;
  // Time mean of the interpolant: trapezoid rule, exact for it.
  double integral = 0.0;
  for (std::size_t i = 0; i + 1 < clipped.t_s.size(); ++i)
    integral += 0.5 * (clipped.value[i] + clipped.value[i + 1]) *
                (clipped.t_s[i + 1] - clipped.t_s[i]);
  w.mean = integral / (w.end_s - w.start_s);
  return w;
}

Series moving_average(const Series& s, double window_s) {
  Series out = s;
  const std::size_t n = s.t_s.size();
  std::size_t lo = 0, hi = 0;  // samples [lo, hi) within the window of sample k
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    // +-window/2, with a slack of 1e-9 window against round-off in the times
    const double half = 0.5 * window_s * (1.0 + 1e-9);
    while (hi < n && s.t_s[hi] <= s.t_s[k] + half) sum += s.value[hi++];
    while (s.t_s[lo] < s.t_s[k] - half) sum -= s.value[lo++];
    out.value[k] = sum / static_cast<double>(hi - lo);
  }
  return out;
}

UniformSeries resample_uniform(const Series& s, double step_s) {
  if (s.t_s.empty() || !(step_s > 0.0)) throw std::invalid_argument("resample: empty series or step");
  UniformSeries u;
  u.start_s = s.t_s.front();
  u.step_s = step_s;
  const double duration = s.t_s.back() - s.t_s.front();
  // 1e-9 absorbs round-off in duration/step for windows of whole steps.
  const double samples = std::floor(duration / step_s + 1e-9) + 1.0;
  if (!(samples <= kMaxResampledSamples))
    throw std::invalid_argument("resample: the series spans " + std::to_string(duration) +
                                " s, more than 1e8 steps of " + std::to_string(step_s) + " s");
  const std::size_t n = static_cast<std::size_t>(samples);
  u.value.reserve(n);
  std::size_t j = 0;   // segment [t_j, t_(j+1)] holding the sample
  for (std::size_t i = 0; i < n; ++i) {
    const double t = std::min(u.start_s + static_cast<double>(i) * step_s, s.t_s.back());
    while (j + 2 < s.t_s.size() && s.t_s[j + 1] < t) ++j;
    if (s.t_s.size() == 1) { u.value.push_back(s.value[0]); continue; }
    const double w = (t - s.t_s[j]) / (s.t_s[j + 1] - s.t_s[j]);
    u.value.push_back(s.value[j] + w * (s.value[j + 1] - s.value[j]));
  }
  return u;
}

PowerSpectrum power_spectrum(const std::vector<double>& values, double step_s,
                             std::size_t pad_factor, Taper taper) {
  return periodogram(values, step_s, values.size() * std::max<std::size_t>(pad_factor, 1), taper);
}

namespace {

// The largest peak of s at bins k >= k_min, refined by the vertex of the
// parabola through its bin and the two beside it [Hz]; 0 if none.
double peak_frequency(const PowerSpectrum& s, std::size_t k_min) {
  const std::size_t k_last = s.power.size() - 1;
  if (k_min > k_last) return 0.0;
  std::size_t k = k_min;
  for (std::size_t i = k_min; i <= k_last; ++i)
    if (s.power[i] > s.power[k]) k = i;
  double offset = 0.0;
  if (k > 0 && k < k_last) {
    const double a = s.power[k - 1], b = s.power[k], c = s.power[k + 1];
    const double curvature = a - 2.0 * b + c;
    if (b >= a && b >= c && curvature < 0.0) offset = 0.5 * (a - c) / curvature;
  }
  return (static_cast<double>(k) + offset) * s.bin_width_hz;
}

bool is_constant(const std::vector<double>& values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return *lo == *hi;
}

}  // namespace

DominantFrequency dominant_frequency(const std::vector<double>& values, double step_s) {
  const std::size_t n = values.size();
  const std::size_t m = next_power_of_two(kPeakPadFactor * n);
  const PowerSpectrum s = periodogram(values, step_s, m, Taper::hann);
  DominantFrequency d;
  d.resolution_hz = 1.0 / (static_cast<double>(n) * step_s);
  d.grid_step_hz = s.bin_width_hz;
  // A constant signal has no dominant frequency: report 0. Search f >= 1/T:
  // below one cycle per window nothing is resolved.
  if (!is_constant(values)) d.frequency_hz = peak_frequency(s, (m + n - 1) / n);
  return d;
}

WelchSpectrum welch_spectrum(const std::vector<double>& values, double step_s,
                             std::size_t segment) {
  const std::size_t n = values.size();
  if (segment < 2 || segment > n)
    throw std::invalid_argument("welch_spectrum: the segment must hold 2 to " +
                                std::to_string(n) + " samples");
  const std::size_t m = next_power_of_two(kPeakPadFactor * segment);
  const std::size_t hop = std::max<std::size_t>(1, segment / 2);
  WelchSpectrum w;
  std::vector<double> piece(segment);
  for (std::size_t start = 0; start + segment <= n; start += hop) {
    std::copy(values.begin() + static_cast<std::ptrdiff_t>(start),
              values.begin() + static_cast<std::ptrdiff_t>(start + segment), piece.begin());
    const PowerSpectrum p = periodogram(piece, step_s, m, Taper::hann);
    if (w.segments == 0)
      w.spectrum = p;
    else
      for (std::size_t k = 0; k < p.power.size(); ++k) w.spectrum.power[k] += p.power[k];
    ++w.segments;
  }
  for (double& p : w.spectrum.power) p /= static_cast<double>(w.segments);
  w.dominant.resolution_hz = 1.0 / (static_cast<double>(segment) * step_s);
  w.dominant.grid_step_hz = w.spectrum.bin_width_hz;
  if (!is_constant(values))
    w.dominant.frequency_hz = peak_frequency(w.spectrum, (m + segment - 1) / segment);
  return w;
}

CycleCount count_cycles(const Series& clipped, double level, double band) {
  enum class Side { unknown, low, high };
  Side side = Side::unknown;
  std::vector<double> up_t, down_t;   // crossing times by direction
  double last_level_t = clipped.t_s.empty() ? 0.0 : clipped.t_s.front();
  for (std::size_t i = 0; i < clipped.t_s.size(); ++i) {
    const double y = clipped.value[i];
    if (i > 0) {
      // Where the interpolant passes the level on segment [i-1, i].
      const double y0 = clipped.value[i - 1];
      if ((y0 - level) * (y - level) < 0.0 || (y == level && y0 != level))
        last_level_t = clipped.t_s[i - 1] +
                       (level - y0) / (y - y0) * (clipped.t_s[i] - clipped.t_s[i - 1]);
    }
    const Side now = y > level + band ? Side::high : (y < level - band ? Side::low : side);
    if (now != side && side != Side::unknown)
      (now == Side::high ? up_t : down_t).push_back(last_level_t);
    side = now;
  }
  CycleCount c;
  c.crossings = static_cast<int>(up_t.size() + down_t.size());
  c.cycles = 0.5 * c.crossings;
  double full_cycles = 0.0, span = 0.0;
  for (const auto* times : {&up_t, &down_t}) {
    if (times->size() < 2) continue;
    full_cycles += static_cast<double>(times->size() - 1);
    span += times->back() - times->front();
  }
  if (full_cycles > 0.0) c.cycles = full_cycles * (clipped.t_s.back() - clipped.t_s.front()) / span;
  return c;
}

}  // namespace bubblebed
