// Linear spring-dashpot contact with a Cundall-Strack tangential spring
// (MODEL.md section 2; eq. (12) of the paper uses its force F_c).
//
//   normal:     F_n = k_n delta + eta_n (d delta / dt)
//               eta_n = -2 ln(e) sqrt(m_eff k_n) / sqrt(pi^2 + ln^2 e)
//   tangential: xi += v_t dt,  F_t = -k_t xi - eta_t v_t,  |F_t| <= f |F_n|
//               (on sliding, xi is reset so that the spring-dashpot gives
//                exactly the Coulomb force, as LAMMPS gran/hooke/history)
//   contact time  t_c = pi / sqrt(k_n / m_eff - (eta_n / (2 m_eff))^2)
//
// In 2D the tangent is t = (-n_y, n_x), so the tangential history is one
// scalar per contact that turns with the contact by construction.
// Symbols: delta overlap [m], k [N/m], eta [kg/s], m_eff [kg], v [m/s].
// The normal force is not clipped at zero (the analytic e and t_c above
// assume it is not; LAMMPS gran/hooke does the same).
#pragma once

#include <cmath>

namespace bubblebed {

struct SpringDashpot {
  double kn;        // N/m
  double eta_n;     // kg/s
  double kt;        // N/m
  double eta_t;     // kg/s
  double friction;  // -
};

// eta_n from the restitution coefficient e for a contact of mass m_eff.
inline double normal_damping(double kn, double e, double m_eff) {
  const double ln_e = std::log(e);
  return -2.0 * ln_e * std::sqrt(m_eff * kn) / std::sqrt(M_PI * M_PI + ln_e * ln_e);
}

// Inverse of normal_damping: e = exp(-pi zeta / sqrt(1 - zeta^2)),
// zeta = eta / (2 sqrt(m_eff k_n)).
inline double restitution_from_damping(double kn, double eta_n, double m_eff) {
  const double zeta = eta_n / (2.0 * std::sqrt(m_eff * kn));
  return std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
}

// Duration of a linear spring-dashpot contact.
inline double contact_time(double kn, double eta_n, double m_eff) {
  const double w = eta_n / (2.0 * m_eff);
  return M_PI / std::sqrt(kn / m_eff - w * w);
}

inline SpringDashpot make_spring_dashpot(double kn, double e, double m_eff, double kt_ratio,
                                         double eta_t_ratio, double friction) {
  const double eta_n = normal_damping(kn, e, m_eff);
  return {kn, eta_n, kt_ratio * kn, eta_t_ratio * eta_n, friction};
}

// Force of one contact. overlap > 0; approach = d delta/dt (> 0 closing);
// vt = tangential slip velocity of the contact point; xi = tangential spring
// history, updated in place. Returns F_n (along -n on the first body) and F_t
// (along +t on the first body).
struct ContactForce {
  double fn;
  double ft;
};

inline ContactForce contact_force(const SpringDashpot& law, double overlap, double approach,
                                  double vt, double dt, double& xi) {
  const double fn = law.kn * overlap + law.eta_n * approach;
  xi += vt * dt;
  double ft = -law.kt * xi - law.eta_t * vt;
  const double limit = law.friction * std::fabs(fn);
  if (std::fabs(ft) > limit) {
    ft = std::copysign(limit, ft);
    xi = -(ft + law.eta_t * vt) / law.kt;
  }
  return {fn, ft};
}

}  // namespace bubblebed
