// Verlet half neighbour list with a skin, built from linked cells, holding
// the tangential spring history of each pair.
//
// Pairs (i, j), j > i, with |r_i - r_j| < d + skin, stored CSR by i and
// sorted by j. A reverse index lists, for each j, the pairs (i, j) sorted by
// i, so that forces can be gathered per particle in a fixed order (exactly
// the same sums whatever the thread count or rebuild times). On a rebuild,
// the history of pairs present in both lists is carried over; new pairs
// start at zero. The list is rebuilt when a particle has moved more than
// skin/2 since the last build.
#pragma once

#include <cstddef>
#include <vector>

#include "solver/dem/cell_list.hpp"

namespace bubblebed {

class NeighbourList {
 public:
  NeighbourList(double width, double height, double diameter, double skin);

  // Reserve room for n particles and up to pairs_per_particle pairs each, so
  // that builds within that allocate nothing.
  void reserve(std::size_t n, std::size_t pairs_per_particle);

  // Rebuild the list from positions, carrying over history.
  void build(const double* x, const double* y, std::size_t n);
  // Drop the list, so that the next build starts every pair from zero
  // (after the particles were reordered).
  void forget_history() { start_.clear(); }
  // Largest squared displacement allowed before a rebuild.
  double rebuild_displacement2() const { return 0.25 * skin_ * skin_; }

  std::size_t pair_count() const { return j_.size(); }
  std::size_t builds() const { return builds_; }
  // Pairs of i: k in [start(i), start(i+1)), partner partner(k).
  int start(std::size_t i) const { return start_[i]; }
  const int* start_array() const { return start_.data(); }
  int partner(std::size_t k) const { return j_[k]; }
  const int* partners() const { return j_.data(); }
  // Pairs (k, i) with k < i: rev_pairs()[m], m in [rev_start(i), rev_start(i+1)).
  int rev_start(std::size_t i) const { return rev_start_[i]; }
  const int* rev_pairs() const { return rev_pair_.data(); }
  const int* rev_start_array() const { return rev_start_.data(); }
  int first_of(std::size_t k) const { return i_[k]; }
  const int* firsts() const { return i_.data(); }

  // Tangential spring history of pair k, m.
  double* history() { return xi_.data(); }
  const double* history() const { return xi_.data(); }

  // Reference positions at the last build (for the displacement check).
  const std::vector<double>& x_ref() const { return x0_; }
  const std::vector<double>& y_ref() const { return y0_; }

  // Set the history of pair (i, j), i < j, if the pair is in the list.
  // Returns false if it is not (used when restoring a checkpoint).
  bool set_history(int i, int j, double xi);

 private:
  double diameter_, skin_, cutoff2_;
  CellList cells_;
  std::vector<int> start_, j_, i_, rev_start_, rev_pair_;
  std::vector<double> xi_;
  std::vector<int> old_start_, old_j_;
  std::vector<double> old_xi_;
  std::vector<double> x0_, y0_;
  std::size_t builds_ = 0;
};

}  // namespace bubblebed
