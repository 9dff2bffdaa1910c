// Direct solve of a symmetric positive definite block-tridiagonal matrix
// with tridiagonal diagonal blocks and diagonal off-diagonal blocks: the
// five-point pressure operator of an nx x ny grid, one block per grid line
// along the shorter side (m = min(nx, ny) unknowns, nb = max(nx, ny) blocks).
//
//   A = | T_0  -C_1              |    T_j: tridiagonal, diagonal d, off-diagonal -e
//       | -C_1  T_1  -C_2        |    C_j = diag(c_j): coupling of lines j-1 and j
//       |       ...   ...   ...  |
//
// Block LU (block Thomas algorithm; Golub & Van Loan, Matrix Computations,
// 4th ed., section 4.5) with the Schur complements kept as explicit
// inverses:
//   S_0 = T_0,  S_j = T_j - C_j S_{j-1}^-1 C_j,  G_j = S_j^-1 (Cholesky, Eigen)
//   forward:  w_j = G_j z_j,  z_0 = b_0,  z_j = b_j + c_j o w_{j-1}
//   backward: x_{nb-1} = w_{nb-1},  x_j = w_j + G_j (c_{j+1} o x_{j+1})
// (o: elementwise product). A solve is 2 nb m^2 multiply-adds, the same
// count as a banded Cholesky solve of half bandwidth m, but as dense
// matrix-vector products without a dependency chain from row to row, which
// vectorise; factorising costs about nb m^3. Dense kernels from Eigen (in the
// .cpp only: the factorisation is done in place in this class's storage).
// No allocation after resize().
#pragma once

#include <vector>

namespace bubblebed {

class BlockTridiagonal {
 public:
  void resize(int block_size, int blocks);
  int block_size() const { return m_; }
  int blocks() const { return nb_; }

  // Arrays in block order (index r + m j): diag d, off-diagonal e (r couples
  // with r + 1 inside block j; e at r = m - 1 unused), coupling c (between
  // (j-1, r) and (j, r); c at j = 0 unused). Returns false if A is not
  // positive definite.
  bool factorize(const double* diag, const double* off, const double* coupling);
  // x <- A^-1 x, x in block order.
  void solve(double* x) const;

 private:
  int m_ = 0, nb_ = 0;
  std::vector<double> inverse_;   // nb blocks of m x m, column-major: G_j
  std::vector<double> coupling_;  // c
  std::vector<double> schur_;     // S_j, m x m, column-major (its Cholesky factor, in place)
  mutable std::vector<double> w_, t_;
};

}  // namespace bubblebed
