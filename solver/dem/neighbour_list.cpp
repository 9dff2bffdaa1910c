#include "solver/dem/neighbour_list.hpp"

#include <algorithm>
#include <stdexcept>

namespace bubblebed {

NeighbourList::NeighbourList(double width, double height, double diameter, double skin)
    : diameter_(diameter),
      skin_(skin),
      cutoff2_((diameter + skin) * (diameter + skin)),
      cells_(width, height, diameter + skin) {}

void NeighbourList::reserve(std::size_t n, std::size_t pairs_per_particle) {
  const std::size_t pairs = n * pairs_per_particle;
  for (auto* v : {&start_, &old_start_, &rev_start_}) v->reserve(n + 1);
  for (auto* v : {&j_, &i_, &old_j_, &rev_pair_}) v->reserve(pairs);
  for (auto* v : {&xi_, &old_xi_}) v->reserve(pairs);
  x0_.reserve(n);
  y0_.reserve(n);
  cells_.reserve(n);
}

namespace {

// Insertion sort of a short list of partners (a particle has few).
void sort_small(int* a, int n) {
  for (int p = 1; p < n; ++p) {
    const int v = a[p];
    int q = p - 1;
    while (q >= 0 && a[q] > v) {
      a[q + 1] = a[q];
      --q;
    }
    a[q + 1] = v;
  }
}

}  // namespace

void NeighbourList::build(const double* x, const double* y, std::size_t n) {
  // Keep the old list for the history carry-over.
  old_start_.swap(start_);
  old_j_.swap(j_);
  old_xi_.swap(xi_);
  const bool have_old = old_start_.size() == n + 1;

  cells_.build(x, y, n);
  start_.resize(n + 1);
  j_.clear();
  i_.clear();
  xi_.clear();
  const int nx = cells_.nx(), ny = cells_.ny();
  const int* items = cells_.items();
  constexpr int kMaxPartners = 64;
  int found[kMaxPartners];

  for (std::size_t i = 0; i < n; ++i) {
    start_[i] = static_cast<int>(j_.size());
    const int c = cells_.cell_of(x[i], y[i]);
    const int ci = c % nx, cj = c / nx;
    int count = 0;
    for (int dj = -1; dj <= 1; ++dj) {
      const int row = cj + dj;
      if (row < 0 || row >= ny) continue;
      for (int di = -1; di <= 1; ++di) {
        const int col = ci + di;
        if (col < 0 || col >= nx) continue;
        const int cell = row * nx + col;
        for (int s = cells_.start(cell); s < cells_.start(cell + 1); ++s) {
          const int j = items[s];
          if (j <= static_cast<int>(i)) continue;
          const double dx = x[j] - x[i], dy = y[j] - y[i];
          if (dx * dx + dy * dy >= cutoff2_) continue;
          if (count == kMaxPartners)
            throw std::runtime_error("neighbour list: more than 64 partners of one particle "
                                     "(particles far inside each other?)");
          found[count++] = j;
        }
      }
    }
    sort_small(found, count);
    // Carry over history from the old (sorted) list of i by merging.
    int o = have_old ? old_start_[i] : 0;
    const int o_end = have_old ? old_start_[i + 1] : 0;
    for (int p = 0; p < count; ++p) {
      while (o < o_end && old_j_[o] < found[p]) ++o;
      const double xi = (o < o_end && old_j_[o] == found[p]) ? old_xi_[o] : 0.0;
      j_.push_back(found[p]);
      i_.push_back(static_cast<int>(i));
      xi_.push_back(xi);
    }
  }
  start_[n] = static_cast<int>(j_.size());

  // Reverse index by counting sort on the partner; pairs are visited in
  // order of k, hence sorted by first index within each partner.
  rev_start_.assign(n + 1, 0);
  for (int j : j_) ++rev_start_[j + 1];
  for (std::size_t p = 1; p <= n; ++p) rev_start_[p] += rev_start_[p - 1];
  rev_pair_.resize(j_.size());
  old_start_.assign(rev_start_.begin(), rev_start_.end());  // reuse as fill cursor
  for (std::size_t k = 0; k < j_.size(); ++k) rev_pair_[old_start_[j_[k]]++] = static_cast<int>(k);
  old_start_.clear();  // the old list is no longer valid

  x0_.assign(x, x + n);
  y0_.assign(y, y + n);
  ++builds_;
}

bool NeighbourList::set_history(int i, int j, double xi) {
  if (i > j) std::swap(i, j);
  if (i < 0 || static_cast<std::size_t>(i) + 1 >= start_.size()) return false;
  for (int k = start_[i]; k < start_[i + 1]; ++k)
    if (j_[k] == j) {
      xi_[k] = xi;
      return true;
    }
  return false;
}

}  // namespace bubblebed
