// Linear spring-dashpot contact with a Cundall-Strack tangential spring
// (docs/model.md#the-contact-law; eq. (12) of the paper uses its force F_c).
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
  double m_eff;     // kg, reduced mass of the contact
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

// The deepest overlap of a linear spring-dashpot contact struck at normal
// speed v [m/s]: the damped oscillation m d'' + eta d' + k d = 0 from
// d = 0, d' = v is d = (v / w_d) exp(-zeta w0 t) sin(w_d t), deepest where
// tan(w_d t) = sqrt(1 - zeta^2) / zeta:
//   d_max = (v / w0) exp(-zeta / sqrt(1 - zeta^2) atan(sqrt(1 - zeta^2) / zeta)),
// w0 = sqrt(k / m), zeta = eta / (2 sqrt(k m)); v / w0 undamped. m, m.
inline double peak_overlap(double kn, double eta_n, double m_eff, double v) {
  const double zeta = eta_n / (2.0 * std::sqrt(m_eff * kn)), s = std::sqrt(1.0 - zeta * zeta);
  return v * std::sqrt(m_eff / kn) * std::exp(-zeta / s * std::atan2(s, zeta));
}

inline SpringDashpot make_spring_dashpot(double kn, double e, double m_eff, double kt_ratio,
                                         double eta_t_ratio, double friction) {
  const double eta_n = normal_damping(kn, e, m_eff);
  return {m_eff, kn, eta_n, kt_ratio * kn, eta_t_ratio * eta_n, friction};
}

// Force of one contact at the end of a velocity-Verlet step, whose kicks
// apply it over the interval [t - dt/2, t + dt/2]. overlap = delta (may be
// slightly negative: see below); approach = d delta/dt (> 0 closing) from
// the half-step velocity; vt = slip velocity of the contact point; xi =
// tangential spring history, updated in place. Returns F_n (along -n on
// the first body) and F_t (along +t on the first body).
//
// Two first-order errors of the plain scheme are removed:
//  - the dashpot uses the end-of-step approach rate, predicted from this
//    contact alone (semi-implicit: rate = (approach - h k delta) / (1 + h eta),
//    h = dt / (2 m_eff)), not the half-step one;
//  - the damping force jumps where a contact starts or ends (0 <-> eta v).
//    It is weighted by the fraction of the interval spent in contact,
//    estimated from delta and its rate, so a contact that ends just after t
//    (or starts just before t + dt/2, delta < 0) gets its true impulse.
// Both vanish as dt -> 0: the model is the plain linear spring-dashpot.
struct ContactForce {
  double fn;
  double ft;
};

// Over [t - dt/2, t + dt/2], with delta linear in time at rate `approach`:
// the mean of max(delta, 0) (the spring's kink where a contact starts or
// ends, averaged over the step) and the fraction of the time with delta > 0.
struct ContactShare {
  double overlap;   // m, mean of max(delta, 0)
  double fraction;  // -, of the interval in contact
};

inline ContactShare contact_share(double overlap, double approach, double dt) {
  const double edge = 0.5 * std::fabs(approach) * dt;  // |change of delta| in half a step
  if (overlap >= edge) return {overlap, 1.0};
  if (overlap <= -edge) return {0.0, 0.0};
  const double a = overlap + edge;
  return {a * a / (4.0 * edge), a / (2.0 * edge)};
}

// The law with the constants of one step size, computed once per step.
// With h = dt / (2 m_eff) and c = 1 / (1 + h eta_n), the semi-implicit
// normal force k d + eta (v - h k d) c is k (1 - eta h c) d + eta c v.
struct SteppedContactLaw {
  SpringDashpot law;
  double dt;          // s
  double half_dt;     // s
  double kn_eff;      // N/m, k_n (1 - eta_n h c)
  double eta_eff;     // kg/s, eta_n c
  double inv_kt;      // m/N
};

inline SteppedContactLaw at_step(const SpringDashpot& law, double dt) {
  const double h = 0.5 * dt / law.m_eff;
  const double c = 1.0 / (1.0 + h * law.eta_n);
  return {law, dt, 0.5 * dt, law.kn * (1.0 - law.eta_n * h * c), law.eta_n * c, 1.0 / law.kt};
}

// The normal part alone: F_n over the interval, for 2D and 3D contacts.
inline double normal_contact_force(const SteppedContactLaw& s, double overlap, double approach) {
  if (overlap >= s.half_dt * std::fabs(approach))  // in contact for the whole interval
    return s.kn_eff * overlap + s.eta_eff * approach;
  const ContactShare share = contact_share(overlap, approach, s.dt);
  return s.kn_eff * share.overlap + s.eta_eff * approach * share.fraction;
}

inline ContactForce contact_force(const SteppedContactLaw& s, double overlap, double approach,
                                  double vt, double& xi) {
  const SpringDashpot& law = s.law;
  const double fn = normal_contact_force(s, overlap, approach);
  if (overlap <= 0.0) {
    xi = 0.0;  // not yet (or no longer) touching: no tangential spring
    return {fn, 0.0};
  }
  xi += vt * s.dt;
  double ft = -law.kt * xi - law.eta_t * vt;
  const double limit = law.friction * std::fabs(fn);
  if (std::fabs(ft) > limit) {
    ft = std::copysign(limit, ft);
    xi = -(ft + law.eta_t * vt) * s.inv_kt;
  }
  return {fn, ft};
}

// The same for a single call (tests, diagnostics).
inline ContactForce contact_force(const SpringDashpot& law, double overlap, double approach,
                                  double vt, double dt, double& xi) {
  return contact_force(at_step(law, dt), overlap, approach, vt, xi);
}

}  // namespace bubblebed
