// Solver for the pressure and pressure-correction equations of SIMPLER: a
// symmetric positive definite five-point system on the cells (the discrete
// div(eps^2 rho A^2/a_P grad p) = mass source), solved by the preconditioned
// conjugate gradient method (Saad, Iterative Methods for Sparse Linear
// Systems, 2nd ed., algorithm 9.1) with an exact block-tridiagonal
// factorisation of the same operator (block_tridiagonal.hpp) as the
// preconditioner.
//
// The factor is kept between solves and refreshed only when it has gone
// stale: the coefficients change a little from one outer iteration or time
// step to the next, and the factor of a nearby matrix still makes the
// preconditioned operator close to the identity, so CG needs one to a few
// iterations. The factor is recomputed before a solve when the previous
// solve needed more than `refactor_after` iterations, when asked to
// (invalidate()), or when CG fails to converge (then the solve restarts).
//
// The blocks are the grid lines along the shorter side (min(nx, ny) cells
// each). No allocation after construction.
#pragma once

#include <vector>

#include "solver/gas/block_tridiagonal.hpp"
#include "solver/gas/five_point_system.hpp"

namespace bubblebed {

struct PressureSolveResult {
  int iterations = 0;      // CG iterations
  double residual_l1 = 0;  // sum |b + sum a_nb p_nb - a_P p_P| at the end
  bool converged = false;
  bool refactored = false;
};

class PressureSolver {
 public:
  PressureSolver() = default;
  PressureSolver(int nx, int ny);

  // Solve s for p (initial guess in p) until sum |residual| <= tolerance_l1
  // (floored at round-off). s must be symmetric (a_E(P) = a_W(E), a_N(P) = a_S(N))
  // and positive definite.
  PressureSolveResult solve(const FivePointSystem& s, double* p, double tolerance_l1);

  void invalidate() { stale_ = true; }

  // What the solve depends on besides its input: the operator the cached
  // factor was computed from (block order) and whether it is stale. A
  // restored solver refactorises that operator and iterates exactly as the
  // original would (restart bit for bit).
  struct Snapshot {
    std::vector<double> diag, off, coupling;  // empty: no factor yet
    bool stale = true;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& s);
  long factorizations() const { return factorizations_; }
  int refactor_after = 3;  // CG iterations above which the factor is refreshed
  int max_iterations = 50;

 private:
  void factorize(const FivePointSystem& s);
  void apply(const FivePointSystem& s, const double* x, double* y) const;  // y = A x
  void precondition(double* r_to_z) const;                                 // z = M^-1 r

  int nx_ = 0, ny_ = 0;
  bool transposed_ = false;  // blocks are columns, block order j + ny i (when nx > ny)
  BlockTridiagonal factor_;
  std::vector<double> diag_, off_, coupling_;  // the operator in block order
  bool stale_ = true;
  long factorizations_ = 0;
  std::vector<double> r_, z_, d_, q_;
  mutable std::vector<double> perm_;
};

}  // namespace bubblebed
