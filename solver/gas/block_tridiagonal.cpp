#include "solver/gas/block_tridiagonal.hpp"

#include <algorithm>

#include <Eigen/Dense>

namespace bubblebed {

using Eigen::Map;
using Eigen::MatrixXd;
using Eigen::VectorXd;

void BlockTridiagonal::resize(int block_size, int blocks) {
  m_ = block_size;
  nb_ = blocks;
  inverse_.assign(static_cast<std::size_t>(blocks) * block_size * block_size, 0.0);
  coupling_.assign(static_cast<std::size_t>(blocks) * block_size, 0.0);
  schur_.assign(static_cast<std::size_t>(block_size) * block_size, 0.0);
  w_.assign(static_cast<std::size_t>(blocks) * block_size, 0.0);
  t_.assign(block_size, 0.0);
}

bool BlockTridiagonal::factorize(const double* diag, const double* off, const double* coupling) {
  const int m = m_;
  const std::size_t mm = static_cast<std::size_t>(m) * m;
  std::copy(coupling, coupling + static_cast<std::size_t>(nb_) * m, coupling_.begin());
  Map<MatrixXd> s(schur_.data(), m, m);
  for (int j = 0; j < nb_; ++j) {
    // S_j = T_j - C_j G_{j-1} C_j
    const double* d = diag + static_cast<std::size_t>(j) * m;
    const double* e = off + static_cast<std::size_t>(j) * m;
    if (j == 0) {
      s.setZero();
    } else {
      const Map<const MatrixXd> g_prev(inverse_.data() + (j - 1) * mm, m, m);
      const Map<const VectorXd> c(coupling_.data() + static_cast<std::size_t>(j) * m, m);
      s.noalias() = -(c.asDiagonal() * g_prev * c.asDiagonal());
    }
    for (int r = 0; r < m; ++r) {
      s(r, r) += d[r];
      if (r + 1 < m) {
        s(r, r + 1) -= e[r];
        s(r + 1, r) -= e[r];
      }
    }
    // G_j = S_j^-1 by Cholesky, factorised in place in schur_
    Eigen::Ref<MatrixXd> s_ref(s);
    const Eigen::LLT<Eigen::Ref<MatrixXd>> llt(s_ref);
    if (llt.info() != Eigen::Success) return false;
    Map<MatrixXd> g(inverse_.data() + j * mm, m, m);
    g.setIdentity();
    llt.solveInPlace(g);
  }
  return true;
}

void BlockTridiagonal::solve(double* x) const {
  const int m = m_;
  const std::size_t mm = static_cast<std::size_t>(m) * m;
  // forward: z_j = b_j + c_j o w_{j-1}, w_j = G_j z_j
  for (int j = 0; j < nb_; ++j) {
    double* z = x + static_cast<std::size_t>(j) * m;
    if (j > 0) {
      const double* c = coupling_.data() + static_cast<std::size_t>(j) * m;
      const double* wp = w_.data() + static_cast<std::size_t>(j - 1) * m;
      for (int r = 0; r < m; ++r) z[r] += c[r] * wp[r];
    }
    Map<VectorXd>(w_.data() + static_cast<std::size_t>(j) * m, m).noalias() =
        Map<const MatrixXd>(inverse_.data() + j * mm, m, m) * Map<const VectorXd>(z, m);
  }
  // backward: x_j = w_j + G_j (c_{j+1} o x_{j+1})
  const int last = nb_ - 1;
  std::copy(w_.begin() + static_cast<std::size_t>(last) * m, w_.begin() + (last + 1) * m,
            x + static_cast<std::size_t>(last) * m);
  for (int j = last - 1; j >= 0; --j) {
    const double* c = coupling_.data() + static_cast<std::size_t>(j + 1) * m;
    const double* xn = x + static_cast<std::size_t>(j + 1) * m;
    double* t = t_.data();
    for (int r = 0; r < m; ++r) t[r] = c[r] * xn[r];
    Map<VectorXd> xj(x + static_cast<std::size_t>(j) * m, m);
    xj = Map<const VectorXd>(w_.data() + static_cast<std::size_t>(j) * m, m);
    xj.noalias() +=
        Map<const MatrixXd>(inverse_.data() + j * mm, m, m) * Map<const VectorXd>(t, m);
  }
}

}  // namespace bubblebed
