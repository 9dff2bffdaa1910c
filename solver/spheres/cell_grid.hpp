// Linked cells in 3D by counting sort: spheres binned into cells of at least
// a given size over the slab, so that all partners within that size of a
// sphere are in its own or the 26 surrounding cells (dem/cell_list.hpp's
// scheme with a third axis). O(N) build, no allocation after the first
// build with a given N.
#pragma once

#include <cstddef>
#include <vector>

#include "solver/spheres/slab.hpp"

namespace bubblebed {

class CellGrid {
 public:
  CellGrid(const SlabGeometry& box, double min_cell_size);

  // Bin n spheres; points outside the slab go to the nearest edge cell.
  void build(const double* x, const double* y, const double* z, std::size_t n);
  void reserve(std::size_t n) {
    cell_.reserve(n);
    items_.reserve(n);
  }

  int nx() const { return n_[0]; }
  int ny() const { return n_[1]; }
  int nz() const { return n_[2]; }
  // Cell index (i + nx (j + ny k)) of a point.
  int cell_of(double x, double y, double z) const;
  // Spheres in cell c: items()[start(c) .. start(c+1)), in index order.
  int start(int c) const { return start_[c]; }
  const int* items() const { return items_.data(); }

 private:
  int n_[3];
  double inv_cell_[3];
  std::vector<int> start_;  // nx ny nz + 1
  std::vector<int> cell_;   // cell of each sphere
  std::vector<int> items_;  // sphere indices sorted by cell, then index
};

}  // namespace bubblebed
