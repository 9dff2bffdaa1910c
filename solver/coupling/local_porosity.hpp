// The local porosity at each particle, eqs (1) and (3) of the paper
// (docs/model.md#the-local-porosity):
//
//   f_ij = W(|r_i - r_j|, l) (pi/6) d^2                                   (1)
//   eps_i = 1 - lambda sum_j f_ij   (j = i included)                      (3)
//
// with the quintic kernel W of eq (2) (kernel.hpp), floored at eps_min.
// (pi/6) d^2 is a sphere's volume over a layer d thick, so sum_j f_ij is a
// 3D-like solids fraction. Without a wall correction (the paper's reading,
// mirror_walls = false) a kernel cut by a wall sees fewer neighbours; the
// coupling's default is mirror images (kernel_wall_correction = mirror).
//
// Method: the particles are binned by a counting sort into square cells,
// so that the cells of one row are contiguous in memory; a particle meets
// its neighbours in one contiguous index range per row: its own row to the
// right and each of the rows above over the columns the support 3 l can
// reach. The cells' side trades candidate pairs against the length of the
// ranges: the discs' cells of at least 1.5 l hold about 15 particles of the
// packed bed (finer cells, l/4 x l/2, cut the candidate pairs by 36% but
// made the sum slower: the loops over shorter ranges cost more per pair);
// the spheres' projected density is about 5x the discs', and cells of
// 0.6 l, holding about 13, sum the 3D bed in 17-19% less time than 1.5 l
// (26-27% fewer candidates; docs/performance.md#the-sphere-mode).
// Every pair is evaluated once (symmetric: W_ij adds to both sums). The
// pair loop has no branch (the kernel is zero beyond 3 l) and vectorises.
//
// Threads: the cell rows are split into kStrips strips of about n/kStrips
// particles, each summed into its own array by whichever thread claims it
// and added in a fixed order at the end: the result is the same for any
// thread count and any claiming order. prepare() / work() / finish() let a
// caller run the sum beside other work (the gas step, run/simulation.cpp): any
// number of threads may call work() between prepare() and finish(). No
// allocation after the first call.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <vector>

#include "solver/dem/cell_list.hpp"

namespace bubblebed {

struct LocalPorosityParameters {
  double width, height;      // m, the bed (particles slightly outside are binned at the edge)
  double diameter;           // m, d_p
  double smoothing_length;   // m, l
  double lambda;             // -, the multiplier of eq (3)
  double porosity_min;       // -, floor eps_min
  // Mirror images [choice, an option: docs/model.md#the-kernel]: every
  // particle within the support 3 l of a side wall or of the distributor is
  // reflected across it (and across both at a corner), and the images count
  // in the sums of the real particles: a kernel cut by a wall sees the bed
  // continued symmetrically beyond it instead of nothing. The top is open
  // (no images). Summed as pairs of real particles near a wall, without
  // placing the images (local_porosity.cpp).
  bool mirror_walls = false;
  // Single precision [choice, an option; the accuracy study]: the pair sums in float
  // (8 lanes a vector), the positions rounded to float (about 3e-8 m at
  // 0.5 m), the strips' sums added in double: eps_i changes by about 1e-6.
  bool single_precision = false;
  // The depth over which each particle's volume is spread, m; 0 = d_p, the
  // discs' layer of eq (1). The sphere mode's spheres fill the gap D between
  // the plates, and their kernel is this one over their (x, y) with
  // f_ij = W (pi/6) d^3 / D: the depth average of the slab's solids
  // fraction, as the gas's cells, dx dy D, average it
  // (docs/model.md#the-sphere-mode).
  double layer_depth = 0.0;
};

class LocalPorosity {
 public:
  explicit LocalPorosity(const LocalPorosityParameters& p, std::size_t n_reserve = 0);

  // eps_i of eq (3), floored at eps_min, for particles (x[i], y[i]), i < n.
  void compute(const double* x, const double* y, std::size_t n, double* eps);

  // compute() in three parts: bin the particles; sum the strips (claimed
  // one at a time; call from one or more threads); eq (3) into eps.
  void prepare(const double* x, const double* y, std::size_t n);
  void work();
  void finish(double* eps);
  static constexpr int kStrips = 8;
  // Padding of the position and sum arrays: the pair loop's widest step
  // (8 floats, one AVX2 vector).
  static constexpr int kLanes = 8;

  // sum_j f_ij of the last compute() (before lambda and the floor), per particle.
  const std::vector<double>& solids_sum() const { return solids_sum_; }
  const LocalPorosityParameters& parameters() const { return params_; }
  // Pair distances evaluated by the last compute() (candidates, within 2 cells).
  long candidate_pairs() const { return candidates_; }

 private:
  void bin(const double* x, const double* y, std::size_t n);
  // The positions in cell order and the strips' sums, in double or float.
  template <class T>
  struct SumArrays {
    std::vector<T> xs, ys;
    std::vector<T> acc[kStrips];
  };
  // Columns [c0, c1) and rows [0, r1), i's position mapped x -> sx x + ox,
  // y -> sy y + oy; image: a reflection (i's own image counts).
  struct Region {
    int c0, c1, r1;
    double sx, ox, sy, oy;
    bool image;
  };
  template <class T>
  void fill_sorted(SumArrays<T>& a, const double* x, const double* y, const int* order,
                   std::size_t n);
  template <class T>
  void sum_strip(SumArrays<T>& a, int strip);
  template <class T>
  long sum_region(SumArrays<T>& a, int strip, const Region& g);
  // Sorted indices a strip's pairs touch: its own rows and the rows above
  // within the support.
  int strip_begin(int strip) const { return cells_.start(ncx_ * strip_row_[strip]); }
  int strip_end(int strip) const {
    const int rows_above = static_cast<int>(reach_.size()) - 1;
    return cells_.start(ncx_ * std::min(strip_row_[strip + 1] + rows_above, ncy_));
  }

  LocalPorosityParameters params_;
  // The cells' side over l: discs (layer_depth 0), spheres (layer_depth > 0).
  static constexpr double kDiscCellSize = 1.5, kSphereCellSize = 0.6;
  int ncx_, ncy_;
  std::vector<int> reach_;     // columns to either side, per row offset 0, 1, ...
  double cell_x_, cell_y_;     // m
  double inv_l_;               // 1/m
  double pair_factor_;         // alpha (pi/6) d^2: f_ij = pair_factor_ * shape(q)
  CellList cells_;                 // the particles in cell order
  SumArrays<double> doubles_;
  SumArrays<float> singles_;
  int wall_cols_ = 0, wall_rows_ = 0;  // columns / rows within the support of a wall
  std::vector<double> solids_sum_;
  std::vector<double> total_;         // the strips' sums added, cell order
  int strip_row_[kStrips + 1] = {};   // strip s: rows strip_row_[s] .. strip_row_[s+1]-1
  std::atomic<int> next_strip_{0};
  long candidates_ = 0;
  long strip_candidates_[kStrips] = {};
};

}  // namespace bubblebed
