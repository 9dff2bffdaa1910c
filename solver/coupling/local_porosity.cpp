#include "solver/coupling/local_porosity.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "solver/laws/kernel.hpp"
#include "solver/util/parallel_for.hpp"
#include "solver/util/simd_clones.hpp"

namespace bubblebed {
namespace {

// Sum over j in [j0, j1) of shape(|r_i - r_j| / l), also added to acc[j].
// T = double, or float (single_precision: 8 lanes a vector instead of 4).
// Each is compiled for AVX2 and the baseline (util/simd_clones.hpp). The
// range is covered by whole vectors, the lanes past j1 masked to 0 (they
// read and write the arrays' padding or later particles, adding 0): no
// scalar remainder loop, which took a third of the time of the short ranges.
template <class T>
[[gnu::always_inline]] inline T pair_row_of(T xi, T yi, const T* __restrict xs,
                                            const T* __restrict ys, T* __restrict acc, int j0,
                                            int j1, T inv_l) {
  constexpr int L = LocalPorosity::kLanes;
  T lanes[L] = {};
  for (int b = j0; b < j1; b += L) {
    const int valid = j1 - b;
#pragma omp simd simdlen(L)
    for (int k = 0; k < L; ++k) {
      const T dx = xs[b + k] - xi, dy = ys[b + k] - yi;
      const T shape = quintic_shape(std::sqrt(dx * dx + dy * dy) * inv_l);
      const T w = k < valid ? shape : T(0);
      acc[b + k] += w;
      lanes[k] += w;
    }
  }
  T sum = 0;
  for (int k = 0; k < L; ++k) sum += lanes[k];
  return sum;
}

BUBBLEBED_CLONES double pair_row(double xi, double yi, const double* xs, const double* ys,
                                 double* acc, int j0, int j1, double inv_l) {
  return pair_row_of(xi, yi, xs, ys, acc, j0, j1, inv_l);
}
BUBBLEBED_CLONES float pair_row(float xi, float yi, const float* xs, const float* ys, float* acc,
                                int j0, int j1, float inv_l) {
  return pair_row_of(xi, yi, xs, ys, acc, j0, j1, inv_l);
}

}  // namespace

LocalPorosity::LocalPorosity(const LocalPorosityParameters& p, std::size_t n_reserve)
    : params_(p),
      cells_(p.width, p.height,
             (p.layer_depth > 0.0 ? kSphereCellSize : kDiscCellSize) * p.smoothing_length) {
  const double l = p.smoothing_length, support = kQuinticSupport * l;
  ncx_ = cells_.nx();
  ncy_ = cells_.ny();
  cell_x_ = p.width / ncx_;
  cell_y_ = p.height / ncy_;
  // columns to either side within the support for each row above: the
  // nearest points of two cells m rows apart are (m - 1) rows apart
  const int rows_above = static_cast<int>(std::ceil(support / cell_y_));
  reach_.assign(rows_above + 1, 0);
  for (int m = 0; m <= rows_above; ++m) {
    const double dy = std::max(0, m - 1) * cell_y_;
    const double half = std::sqrt(std::max(0.0, support * support - dy * dy));
    reach_[m] = static_cast<int>(std::ceil(half / cell_x_));
  }
  inv_l_ = 1.0 / l;
  pair_factor_ = quintic_normalisation(l) * M_PI / 6.0 * p.diameter * p.diameter;
  if (p.layer_depth > 0.0) pair_factor_ *= p.diameter / p.layer_depth;
  // the columns and rows within the support of a wall (mirror_walls)
  wall_cols_ = std::min(static_cast<int>(std::ceil(support / cell_x_)), ncx_);
  wall_rows_ = std::min(static_cast<int>(std::ceil(support / cell_y_)), ncy_);
  for (auto* v : {&total_, &solids_sum_}) v->reserve(n_reserve);
  for (auto* v : {&doubles_.xs, &doubles_.ys}) v->reserve(n_reserve + kLanes);
  for (auto* v : {&singles_.xs, &singles_.ys}) v->reserve(n_reserve + kLanes);
  for (auto& a : doubles_.acc) a.reserve(n_reserve + kLanes);
  for (auto& a : singles_.acc) a.reserve(n_reserve + kLanes);
  cells_.reserve(n_reserve);
}

// The particles in cell order (a counting sort, row by row: dem/cell_list.hpp).
void LocalPorosity::bin(const double* x, const double* y, std::size_t n) {
  cells_.build(x, y, n);
  const int* order = cells_.items();
  if (params_.single_precision) {
    fill_sorted(singles_, x, y, order, n);
  } else {
    fill_sorted(doubles_, x, y, order, n);
  }
  // strip s ends at the first row with at least (s+1) n / kStrips particles below
  int row = 0;
  for (int s = 0; s < kStrips; ++s) {
    strip_row_[s] = row;
    const long target = (s + 1) * static_cast<long>(n) / kStrips;
    while (row < ncy_ && cells_.start(ncx_ * row) < target) ++row;
  }
  strip_row_[kStrips] = ncy_;
}

template <class T>
void LocalPorosity::fill_sorted(SumArrays<T>& a, const double* x, const double* y,
                                const int* order, std::size_t n) {
  // kLanes of padding (at the origin: finite, masked out of every sum)
  a.xs.assign(n + kLanes, T(0));
  a.ys.assign(n + kLanes, T(0));
  for (std::size_t k = 0; k < n; ++k) {
    a.xs[k] = static_cast<T>(x[order[k]]);
    a.ys[k] = static_cast<T>(y[order[k]]);
  }
}

// The pairs of one strip: its particles i with the particles j after them
// in cell order (its own row to the right, the rows above) within a region
// of columns [c0, c1) and rows [0, r1), the position of i mapped by m: the
// identity over the whole bed (each pair once, W_ij added to both sums),
// or a reflection across a wall (mirror_walls): the image of j seen from i,
// W(|r_i - M r_j|), equals W(|M r_i - r_j|), the image of i seen from j, so
// each pair of particles near a wall adds one value to both sums, and a
// particle's own image W(|r_i - M r_i|) adds to its own. Returns the
// candidate pairs.
template <class T>
long LocalPorosity::sum_region(SumArrays<T>& a, int strip, const Region& g) {
  std::vector<T>& acc = a.acc[strip];
  const T* xs = a.xs.data();
  const T* ys = a.ys.data();
  const T inv_l = static_cast<T>(inv_l_);
  const int rows_above = static_cast<int>(reach_.size()) - 1;
  long candidates = 0;
  for (int cy = strip_row_[strip]; cy < std::min(strip_row_[strip + 1], g.r1); ++cy) {
    for (int cx = g.c0; cx < g.c1; ++cx) {
      const int c = cx + ncx_ * cy;
      for (int i = cells_.start(c); i < cells_.start(c + 1); ++i) {
        const T mx = static_cast<T>(g.sx * xs[i] + g.ox), my = static_cast<T>(g.sy * ys[i] + g.oy);
        T sum = 0;
        if (g.image) {  // its own image
          const T dx = mx - xs[i], dy = my - ys[i];
          sum = quintic_shape(std::sqrt(dx * dx + dy * dy) * inv_l);
        }
        const int j_end = cells_.start(std::min(cx + reach_[0], g.c1 - 1) + ncx_ * cy + 1);
        sum += pair_row(mx, my, xs, ys, acc.data(), i + 1, j_end, inv_l);
        candidates += j_end - i - 1;
        for (int m = 1; m <= rows_above && cy + m < g.r1; ++m) {
          const int r = cy + m;
          const int j0 = cells_.start(std::max(cx - reach_[m], g.c0) + ncx_ * r);
          const int j1 = cells_.start(std::min(cx + reach_[m], g.c1 - 1) + ncx_ * r + 1);
          sum += pair_row(mx, my, xs, ys, acc.data(), j0, j1, inv_l);
          candidates += j1 - j0;
        }
        acc[i] += sum;
      }
    }
  }
  return candidates;
}

// The bed, then (mirror_walls) both side walls and the distributor, and the
// two corners where the image is reflected across both; the top is open.
template <class T>
void LocalPorosity::sum_strip(SumArrays<T>& a, int strip) {
  std::fill(a.acc[strip].begin() + strip_begin(strip), a.acc[strip].begin() + strip_end(strip),
            T(0));
  long candidates = sum_region(a, strip, {0, ncx_, ncy_, 1.0, 0.0, 1.0, 0.0, false});
  if (params_.mirror_walls) {
    const double W = params_.width;
    const int left = wall_cols_, right = ncx_ - wall_cols_, bottom = wall_rows_;
    for (const Region& g : {Region{0, left, ncy_, -1.0, 0.0, 1.0, 0.0, true},
                            Region{right, ncx_, ncy_, -1.0, 2.0 * W, 1.0, 0.0, true},
                            Region{0, ncx_, bottom, 1.0, 0.0, -1.0, 0.0, true},
                            Region{0, left, bottom, -1.0, 0.0, -1.0, 0.0, true},
                            Region{right, ncx_, bottom, -1.0, 2.0 * W, -1.0, 0.0, true}})
      candidates += sum_region(a, strip, g);
  }
  strip_candidates_[strip] = candidates;
}

void LocalPorosity::prepare(const double* x, const double* y, std::size_t n) {
  bin(x, y, n);
  for (auto& a : doubles_.acc) a.resize(params_.single_precision ? 0 : n + kLanes);
  for (auto& a : singles_.acc) a.resize(params_.single_precision ? n + kLanes : 0);
  solids_sum_.resize(n);
  next_strip_.store(0);
}

void LocalPorosity::work() {
  for (int s = next_strip_.fetch_add(1); s < kStrips; s = next_strip_.fetch_add(1)) {
    if (params_.single_precision) {
      sum_strip(singles_, s);
    } else {
      sum_strip(doubles_, s);
    }
  }
}

void LocalPorosity::finish(double* eps) {
  candidates_ = 0;
  for (long c : strip_candidates_) candidates_ += c;
  // the self term W(0) and eq (3) with the floor; the strips in a fixed order
  const std::size_t n = solids_sum_.size();
  total_.assign(n, quintic_shape(0.0));
  for (int strip = 0; strip < kStrips; ++strip)
    for (int k = strip_begin(strip); k < strip_end(strip); ++k)
      total_[k] += params_.single_precision ? singles_.acc[strip][k] : doubles_.acc[strip][k];
  for (std::size_t k = 0; k < n; ++k) {
    const int i = cells_.items()[k];
    const double s = pair_factor_ * total_[k];
    solids_sum_[i] = s;
    eps[i] = std::max(1.0 - params_.lambda * s, params_.porosity_min);
  }
}

void LocalPorosity::compute(const double* x, const double* y, std::size_t n, double* eps) {
  prepare(x, y, n);
  if (one_thread_here()) {
    work();
  } else {
#pragma omp parallel num_threads(2)
    work();
  }
  finish(eps);
}

}  // namespace bubblebed
