#include "solver/dem/cell_list.hpp"

#include <algorithm>
#include <cmath>

#include "solver/util/bin_index.hpp"

namespace bubblebed {

CellList::CellList(double width, double height, double min_cell_size) {
  nx_ = std::max(1, static_cast<int>(std::floor(width / min_cell_size)));
  ny_ = std::max(1, static_cast<int>(std::floor(height / min_cell_size)));
  inv_cell_x_ = nx_ / width;
  inv_cell_y_ = ny_ / height;
  start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
}

int CellList::cell_of(double x, double y) const {
  const int i = clamped_floor(x * inv_cell_x_, 0, nx_ - 1);
  const int j = clamped_floor(y * inv_cell_y_, 0, ny_ - 1);
  return j * nx_ + i;
}

void CellList::build(const double* x, const double* y, std::size_t n) {
  cell_.resize(n);
  items_.resize(n);
  std::fill(start_.begin(), start_.end(), 0);
  for (std::size_t p = 0; p < n; ++p) {
    cell_[p] = cell_of(x[p], y[p]);
    ++start_[cell_[p] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  // Stable scatter: within a cell, particles stay in index order.
  std::vector<int>& fill = cell_;  // reuse: cell_[p] becomes p's slot
  for (std::size_t p = 0; p < n; ++p) {
    const int c = fill[p];
    fill[p] = start_[c]++;
  }
  for (std::size_t p = 0; p < n; ++p) items_[fill[p]] = static_cast<int>(p);
  // start_ now holds the ends; shift back to starts.
  for (std::size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

}  // namespace bubblebed
