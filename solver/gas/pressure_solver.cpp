#include "solver/gas/pressure_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bubblebed {

PressureSolver::PressureSolver(int nx, int ny) : nx_(nx), ny_(ny), transposed_(nx > ny) {
  const int n = nx * ny;
  factor_.resize(std::min(nx, ny), std::max(nx, ny));
  for (auto* v : {&r_, &z_, &d_, &q_, &diag_, &off_, &coupling_}) v->assign(n, 0.0);
  perm_.assign(transposed_ ? n : 0, 0.0);
}

void PressureSolver::factorize(const FivePointSystem& s) {
  // block order: rows (r = i, block j) or, transposed, columns (r = j, block i)
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const int k = i + nx_ * j;
      const int kb = transposed_ ? j + ny_ * i : k;
      diag_[kb] = s.ap[k];
      off_[kb] = transposed_ ? s.an[k] : s.ae[k];
      coupling_[kb] = transposed_ ? s.aw[k] : s.as[k];
    }
  if (!factor_.factorize(diag_.data(), off_.data(), coupling_.data()))
    throw std::runtime_error(
        "PressureSolver: the pressure matrix is not positive definite (or not finite: the "
        "solution has diverged)");
  ++factorizations_;
  stale_ = false;
}

PressureSolver::Snapshot PressureSolver::snapshot() const {
  Snapshot s;
  if (factorizations_ > 0) {
    s.diag = diag_;
    s.off = off_;
    s.coupling = coupling_;
  }
  s.stale = stale_;
  return s;
}

void PressureSolver::restore(const Snapshot& s) {
  if (!s.diag.empty()) {
    if (s.diag.size() != diag_.size() || s.off.size() != off_.size() ||
        s.coupling.size() != coupling_.size())
      throw std::invalid_argument("PressureSolver::restore: snapshot of another grid");
    diag_ = s.diag;
    off_ = s.off;
    coupling_ = s.coupling;
    if (!factor_.factorize(diag_.data(), off_.data(), coupling_.data()))
      throw std::runtime_error("PressureSolver::restore: operator not positive definite");
    ++factorizations_;
  }
  stale_ = s.stale || s.diag.empty();
}

void PressureSolver::apply(const FivePointSystem& s, const double* x, double* y) const {
  const int nx = nx_, ny = ny_;
  const double *ap = s.ap.data(), *ae = s.ae.data(), *aw = s.aw.data(), *an = s.an.data(),
               *as = s.as.data();
  // the coefficients out of the grid are zero, so only the first and the
  // last row and column need care with the neighbour indices
  for (int j = 0; j < ny; ++j) {
    const int row = nx * j;
    const bool has_s = j > 0, has_n = j + 1 < ny;
    for (int i = 0; i < nx; ++i) {
      const int k = row + i;
      double v = ap[k] * x[k];
      if (i + 1 < nx) v -= ae[k] * x[k + 1];
      if (i > 0) v -= aw[k] * x[k - 1];
      if (has_n) v -= an[k] * x[k + nx];
      if (has_s) v -= as[k] * x[k - nx];
      y[k] = v;
    }
  }
}

void PressureSolver::precondition(double* r) const {
  if (!transposed_) {
    factor_.solve(r);
    return;
  }
  double* t = perm_.data();
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) t[j + ny_ * i] = r[i + nx_ * j];
  factor_.solve(t);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) r[i + nx_ * j] = t[j + ny_ * i];
}

PressureSolveResult PressureSolver::solve(const FivePointSystem& s, double* p,
                                          double tolerance_l1) {
  const int n = nx_ * ny_;
  PressureSolveResult res;
  double* r = r_.data();
  double* z = z_.data();
  double* d = d_.data();
  double* q = q_.data();

  // r = b - A p. The residual cannot be computed more accurately than the
  // round-off of its terms (about 1e-16 of sum |b| + a_P |p| each, a few
  // per cell); the tolerance is floored there.
  apply(s, p, q);
  double scale = 0.0, rnorm = 0.0;
  for (int k = 0; k < n; ++k) {
    r[k] = s.b[k] - q[k];
    scale += std::fabs(s.b[k]) + s.ap[k] * std::fabs(p[k]);
    rnorm += std::fabs(r[k]);
  }
  const double tol = std::max(tolerance_l1, 1e-15 * scale);
  if (rnorm <= tol) {
    res.converged = true;
    res.residual_l1 = rnorm;
    return res;
  }

  int since_factor = 0;  // iterations with the current factor
  for (int attempt = 0; attempt < 2 && !res.converged; ++attempt) {
    if (stale_ || attempt > 0) {
      factorize(s);
      res.refactored = true;
      since_factor = 0;
    }
    // z = M^-1 r, d = z
    std::copy(r, r + n, z);
    precondition(z);
    std::copy(z, z + n, d);
    double rz = 0.0;
    for (int k = 0; k < n; ++k) rz += r[k] * z[k];
    for (int it = 0; it < max_iterations; ++it) {
      apply(s, d, q);
      double dq = 0.0;
      for (int k = 0; k < n; ++k) dq += d[k] * q[k];
      const double alpha = rz / dq;
      rnorm = 0.0;
      for (int k = 0; k < n; ++k) {
        p[k] += alpha * d[k];
        r[k] -= alpha * q[k];
        rnorm += std::fabs(r[k]);
      }
      ++res.iterations;
      ++since_factor;
      if (rnorm <= tol) {
        res.converged = true;
        break;
      }
      std::copy(r, r + n, z);
      precondition(z);
      double rz_new = 0.0;
      for (int k = 0; k < n; ++k) rz_new += r[k] * z[k];
      const double beta = rz_new / rz;
      rz = rz_new;
      for (int k = 0; k < n; ++k) d[k] = z[k] + beta * d[k];
    }
  }
  res.residual_l1 = rnorm;
  if (since_factor > refactor_after) stale_ = true;
  return res;
}

}  // namespace bubblebed
