// A five-point linear system on an ni x nj index grid, in Patankar's form
// (Numerical Heat Transfer and Fluid Flow, 1980, ch. 5):
//
//   a_P phi_P = a_E phi_E + a_W phi_W + a_N phi_N + a_S phi_S + b
//
// stored as one array per coefficient, index i + ni j (i fastest). E/W are
// i +- 1, N/S are j +- 1. A coefficient that points out of the index grid
// must be zero; an unknown held fixed has a_P = 1, no neighbours, b = value.
// The momentum equations (on faces) and the pressure equations (on cells)
// of the gas solver both use it.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace bubblebed {

struct FivePointSystem {
  int ni = 0, nj = 0;
  std::vector<double> ap, ae, aw, an, as, b;

  void resize(int ni_, int nj_) {
    ni = ni_;
    nj = nj_;
    const std::size_t n = static_cast<std::size_t>(ni_) * nj_;
    for (auto* a : {&ap, &ae, &aw, &an, &as, &b}) a->assign(n, 0.0);
  }
  std::size_t size() const { return ap.size(); }

  // b + sum a_nb phi_nb - a_P phi_P at k = (i, j).
  double residual_at(const double* phi, int i, int j) const {
    const int k = i + ni * j;
    double r = b[k] - ap[k] * phi[k];
    if (i + 1 < ni) r += ae[k] * phi[k + 1];
    if (i > 0) r += aw[k] * phi[k - 1];
    if (j + 1 < nj) r += an[k] * phi[k + ni];
    if (j > 0) r += as[k] * phi[k - ni];
    return r;
  }

  // sum |residual| over all unknowns.
  double residual_l1(const double* phi) const {
    double s = 0.0;
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) s += std::fabs(residual_at(phi, i, j));
    return s;
  }
};

}  // namespace bubblebed
