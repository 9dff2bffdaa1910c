#include "solver/gas/line_tdma.hpp"

#include <stdexcept>

namespace bubblebed {

void LineTdma::sweep_rows(const FivePointSystem& s, double* phi) {
  const int ni = s.ni, nj = s.nj;
  if (p_.size() < s.size()) throw std::logic_error("LineTdma: reserve() too small");
  double* P = p_.data();
  double* Q = q_.data();
  const double *ap = s.ap.data(), *ae = s.ae.data(), *aw = s.aw.data(), *an = s.an.data(),
               *as = s.as.data(), *b = s.b.data();
  for (int colour = 0; colour < 2; ++colour) {
    // forward elimination along i, all rows of this colour side by side;
    // d = b + a_N phi_N + a_S phi_S (off-line neighbours, latest values)
    for (int i = 0; i < ni; ++i)
      for (int j = colour; j < nj; j += 2) {
        const int k = i + ni * j;
        double d = b[k];
        if (j + 1 < nj) d += an[k] * phi[k + ni];
        if (j > 0) d += as[k] * phi[k - ni];
        const double c = aw[k];
        const double p_prev = i > 0 ? P[k - 1] : 0.0, q_prev = i > 0 ? Q[k - 1] : 0.0;
        const double inv = 1.0 / (ap[k] - c * p_prev);
        P[k] = ae[k] * inv;
        Q[k] = (d + c * q_prev) * inv;
      }
    // back substitution
    for (int j = colour; j < nj; j += 2) phi[ni - 1 + ni * j] = Q[ni - 1 + ni * j];
    for (int i = ni - 2; i >= 0; --i)
      for (int j = colour; j < nj; j += 2) {
        const int k = i + ni * j;
        phi[k] = P[k] * phi[k + 1] + Q[k];
      }
  }
}

void LineTdma::sweep_columns(const FivePointSystem& s, double* phi) {
  const int ni = s.ni, nj = s.nj;
  if (p_.size() < s.size()) throw std::logic_error("LineTdma: reserve() too small");
  double* P = p_.data();
  double* Q = q_.data();
  const double *ap = s.ap.data(), *ae = s.ae.data(), *aw = s.aw.data(), *an = s.an.data(),
               *as = s.as.data(), *b = s.b.data();
  for (int colour = 0; colour < 2; ++colour) {
    for (int j = 0; j < nj; ++j)
      for (int i = colour; i < ni; i += 2) {
        const int k = i + ni * j;
        double d = b[k];
        if (i + 1 < ni) d += ae[k] * phi[k + 1];
        if (i > 0) d += aw[k] * phi[k - 1];
        const double c = as[k];
        const double p_prev = j > 0 ? P[k - ni] : 0.0, q_prev = j > 0 ? Q[k - ni] : 0.0;
        const double inv = 1.0 / (ap[k] - c * p_prev);
        P[k] = an[k] * inv;
        Q[k] = (d + c * q_prev) * inv;
      }
    for (int i = colour; i < ni; i += 2) phi[i + ni * (nj - 1)] = Q[i + ni * (nj - 1)];
    for (int j = nj - 2; j >= 0; --j)
      for (int i = colour; i < ni; i += 2) {
        const int k = i + ni * j;
        phi[k] = P[k] * phi[k + ni] + Q[k];
      }
  }
}

}  // namespace bubblebed
