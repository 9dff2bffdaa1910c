#include "solver/spheres/sphere_neighbour_list.hpp"

#include <algorithm>
#include <stdexcept>

namespace bubblebed {

namespace {

constexpr int kMaxPartners = 64;

// Insertion sort of a short list of partners.
void sort_small(int* a, int n) {
  for (int p = 1; p < n; ++p) {
    const int v = a[p];
    int q = p - 1;
    for (; q >= 0 && a[q] > v; --q) a[q + 1] = a[q];
    a[q + 1] = v;
  }
}

}  // namespace

SphereNeighbourList::SphereNeighbourList(const SlabGeometry& box, double diameter, double skin)
    : skin_(skin), cutoff2_((diameter + skin) * (diameter + skin)), cells_(box, diameter + skin) {}

void SphereNeighbourList::reserve(std::size_t n, std::size_t pairs_per_sphere) {
  const std::size_t pairs = n * pairs_per_sphere;
  for (auto* v : {&start_, &old_start_, &rev_start_}) v->reserve(n + 1);
  for (auto* v : {&j_, &i_, &old_j_, &rev_pair_}) v->reserve(pairs);
  for (int c = 0; c < 3; ++c) {
    xi_[c].reserve(pairs);
    old_xi_[c].reserve(pairs);
    ref_[c].reserve(n);
  }
  cells_.reserve(n);
}

// Partners j > i of sphere i within the cutoff, into found (unsorted).
int SphereNeighbourList::partners_of(std::size_t i, const double* x, const double* y,
                                     const double* z, int* found) const {
  const int nx = cells_.nx(), ny = cells_.ny(), nz = cells_.nz();
  const int c = cells_.cell_of(x[i], y[i], z[i]);
  const int ci = c % nx, cj = (c / nx) % ny, ck = c / (nx * ny);
  const int* items = cells_.items();
  int count = 0;
  for (int k = std::max(ck - 1, 0); k <= std::min(ck + 1, nz - 1); ++k)
    for (int j = std::max(cj - 1, 0); j <= std::min(cj + 1, ny - 1); ++j)
      for (int l = std::max(ci - 1, 0); l <= std::min(ci + 1, nx - 1); ++l) {
        const int cell = l + nx * (j + ny * k);
        for (int s = cells_.start(cell); s < cells_.start(cell + 1); ++s) {
          const int p = items[s];
          if (p <= static_cast<int>(i)) continue;
          const double dx = x[p] - x[i], dy = y[p] - y[i], dz = z[p] - z[i];
          if (dx * dx + dy * dy + dz * dz >= cutoff2_) continue;
          if (count == kMaxPartners)
            throw std::runtime_error(
                "sphere neighbour list: more than 64 partners of one sphere "
                "(spheres far inside each other?)");
          found[count++] = p;
        }
      }
  return count;
}

void SphereNeighbourList::build(const double* x, const double* y, const double* z, std::size_t n) {
  old_start_.swap(start_);
  old_j_.swap(j_);
  for (int c = 0; c < 3; ++c) old_xi_[c].swap(xi_[c]);
  const bool have_old = old_start_.size() == n + 1;
  cells_.build(x, y, z, n);
  start_.resize(n + 1);
  j_.clear();
  i_.clear();
  for (int c = 0; c < 3; ++c) xi_[c].clear();
  int found[kMaxPartners];
  for (std::size_t i = 0; i < n; ++i) {
    start_[i] = static_cast<int>(j_.size());
    const int count = partners_of(i, x, y, z, found);
    sort_small(found, count);
    // History from the old (sorted) list of i, by merging.
    int o = have_old ? old_start_[i] : 0;
    const int o_end = have_old ? old_start_[i + 1] : 0;
    for (int p = 0; p < count; ++p) {
      while (o < o_end && old_j_[o] < found[p]) ++o;
      const bool kept = o < o_end && old_j_[o] == found[p];
      j_.push_back(found[p]);
      i_.push_back(static_cast<int>(i));
      for (int c = 0; c < 3; ++c) xi_[c].push_back(kept ? old_xi_[c][o] : 0.0);
    }
  }
  start_[n] = static_cast<int>(j_.size());
  // Reverse index by a counting sort on the partner (k ascending, so sorted
  // by first index within each partner).
  rev_start_.assign(n + 1, 0);
  for (int j : j_) ++rev_start_[j + 1];
  for (std::size_t p = 1; p <= n; ++p) rev_start_[p] += rev_start_[p - 1];
  rev_pair_.resize(j_.size());
  old_start_.assign(rev_start_.begin(), rev_start_.end());  // reused as the fill cursor
  for (std::size_t k = 0; k < j_.size(); ++k) rev_pair_[old_start_[j_[k]]++] = static_cast<int>(k);
  old_start_.clear();
  ref_[0].assign(x, x + n);
  ref_[1].assign(y, y + n);
  ref_[2].assign(z, z + n);
  ++builds_;
}

bool SphereNeighbourList::set_history(int i, int j, const double xi[3]) {
  if (i > j) std::swap(i, j);
  if (i < 0 || static_cast<std::size_t>(i) + 1 >= start_.size()) return false;
  for (int k = start_[i]; k < start_[i + 1]; ++k)
    if (j_[k] == j) {
      for (int c = 0; c < 3; ++c) xi_[c][k] = xi[c];
      return true;
    }
  return false;
}

}  // namespace bubblebed
