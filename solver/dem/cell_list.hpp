// Linked cells by counting sort: particles binned into square cells of at
// least a given size over the bed, so that all partners within that size of
// a particle are in its own or the 8 surrounding cells. O(N) build, no
// allocation after the first build with a given N and grid.
#pragma once

#include <cstddef>
#include <vector>

namespace bubblebed {

class CellList {
 public:
  // Cells of size >= min_cell_size over [0, width] x [0, height].
  CellList(double width, double height, double min_cell_size);

  // Bin n particles. Points outside the box go to the nearest edge cell
  // (binning only: the physics checks the domain itself).
  void build(const double* x, const double* y, std::size_t n);
  void reserve(std::size_t n) {
    cell_.reserve(n);
    items_.reserve(n);
  }

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int cell_of(double x, double y) const;
  // Particles in cell c: items()[start(c) .. start(c+1)).
  int start(int c) const { return start_[c]; }
  const int* items() const { return items_.data(); }

 private:
  int nx_, ny_;
  double inv_cell_x_, inv_cell_y_;
  std::vector<int> start_;   // nx*ny + 1
  std::vector<int> cell_;    // cell of each particle
  std::vector<int> items_;   // particle indices sorted by cell, then index
};

}  // namespace bubblebed
