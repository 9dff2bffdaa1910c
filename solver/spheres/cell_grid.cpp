#include "solver/spheres/cell_grid.hpp"

#include <algorithm>
#include <cmath>

#include "solver/util/bin_index.hpp"

namespace bubblebed {

CellGrid::CellGrid(const SlabGeometry& box, double min_cell_size) {
  const double extent[3] = {box.width, box.height, box.depth};
  for (int a = 0; a < 3; ++a) {
    n_[a] = std::max(1, static_cast<int>(std::floor(extent[a] / min_cell_size)));
    inv_cell_[a] = n_[a] / extent[a];
  }
  start_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2] + 1, 0);
}

int CellGrid::cell_of(double x, double y, double z) const {
  const int i = clamped_floor(x * inv_cell_[0], 0, n_[0] - 1);
  const int j = clamped_floor(y * inv_cell_[1], 0, n_[1] - 1);
  const int k = clamped_floor(z * inv_cell_[2], 0, n_[2] - 1);
  return i + n_[0] * (j + n_[1] * k);
}

void CellGrid::build(const double* x, const double* y, const double* z, std::size_t n) {
  cell_.resize(n);
  items_.resize(n);
  std::fill(start_.begin(), start_.end(), 0);
  for (std::size_t p = 0; p < n; ++p) {
    cell_[p] = cell_of(x[p], y[p], z[p]);
    ++start_[cell_[p] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  // Stable scatter (cell_[p] becomes p's slot), then start_ back from ends.
  for (std::size_t p = 0; p < n; ++p) cell_[p] = start_[cell_[p]]++;
  for (std::size_t p = 0; p < n; ++p) items_[cell_[p]] = static_cast<int>(p);
  for (std::size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

}  // namespace bubblebed
