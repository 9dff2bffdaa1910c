// Verlet half neighbour list of the spheres, with a skin, built from 3D
// linked cells, holding each pair's tangential spring history (a vector):
// dem/neighbour_list.hpp's list with a third axis.
//
// Pairs (i, j), j > i, closer than d + skin, stored CSR by i and sorted by
// j; a reverse index lists for each j its pairs (i, j) sorted by i, so that
// forces are gathered per sphere in a fixed order (the same sums for any
// thread count). A rebuild carries the history of pairs present in both
// lists over; new pairs start at zero.
#pragma once

#include <cstddef>
#include <vector>

#include "solver/spheres/cell_grid.hpp"
#include "solver/spheres/slab.hpp"

namespace bubblebed {

class SphereNeighbourList {
 public:
  SphereNeighbourList(const SlabGeometry& box, double diameter, double skin);

  void reserve(std::size_t n, std::size_t pairs_per_sphere);
  void build(const double* x, const double* y, const double* z, std::size_t n);
  // The next build starts every pair from zero (after a reordering).
  void forget_history() { start_.clear(); }
  double rebuild_displacement2() const { return 0.25 * skin_ * skin_; }

  std::size_t pair_count() const { return j_.size(); }
  std::size_t builds() const { return builds_; }
  const int* start_array() const { return start_.data(); }
  const int* partners() const { return j_.data(); }
  const int* firsts() const { return i_.data(); }
  const int* rev_start_array() const { return rev_start_.data(); }
  const int* rev_pairs() const { return rev_pair_.data(); }

  // Tangential spring history of each pair, component c (0 x, 1 y, 2 z), m.
  double* history(int c) { return xi_[c].data(); }
  const double* history(int c) const { return xi_[c].data(); }

  const std::vector<double>& ref(int axis) const { return ref_[axis]; }
  std::size_t reference_size() const { return ref_[0].size(); }

  // Set the history of pair (i, j) if listed; false if not.
  bool set_history(int i, int j, const double xi[3]);

 private:
  int partners_of(std::size_t i, const double* x, const double* y, const double* z,
                  int* found) const;

  double skin_, cutoff2_;
  CellGrid cells_;
  std::vector<int> start_, j_, i_, rev_start_, rev_pair_;
  std::vector<double> xi_[3];
  std::vector<int> old_start_, old_j_;
  std::vector<double> old_xi_[3];
  std::vector<double> ref_[3];
  std::size_t builds_ = 0;
};

}  // namespace bubblebed
