// Rolling resistance of a contact, the constant directional torque model
// (J. Ai, J.-F. Chen, J. M. Rotter, J. Y. Ooi, Powder Technol. 206 (2011)
// 269, model type A; LIGGGHTS' rolling_friction cdt, Lethe's
// constant_resistance) [an option, off in the paper's model]:
//
//   M_r = -mu_r R* F_n omega_rel / |omega_rel|
//
// on the first body, the opposite on the second; omega_rel = omega_i -
// omega_j the relative rotation (in 2D a scalar about +z), R* = R_i R_j /
// (R_i + R_j) the effective rolling radius (R for a wall, which does not
// turn), F_n >= 0 the normal force (no torque for a contact in tension or
// without relative rotation). Units: mu_r [-], R* [m], F_n [N], M_r [N m].
// The torque does not fade as omega_rel -> 0, so a contact at rest
// chatters: it flips sign every step, by a spin of M_r dt / I (6.6e-3
// rad/s for the paper's particle under its own weight at the default step).
//
// Between spheres the relative rotation is a vector; its rolling part is
// what lies in the contact plane, omega_roll = omega_rel - (omega_rel.n) n
// (a twist about the normal is not rolling), and
//   M_r = -mu_r R* F_n omega_roll / |omega_roll|.
// With omega_rel along z and n in the plane z = 0 this is the 2D law.
#pragma once

#include "solver/util/vec3.hpp"

namespace bubblebed {

inline double rolling_torque(double mu_r, double r_eff, double fn, double omega_rel) {
  if (!(fn > 0.0) || omega_rel == 0.0) return 0.0;
  const double m = mu_r * r_eff * fn;
  return omega_rel > 0.0 ? -m : m;
}

// The sphere mode's torque on the first body: n the contact normal (|n| = 1).
inline Vec3 rolling_torque_3d(double mu_r, double r_eff, double fn, const Vec3& omega_rel,
                              const Vec3& n) {
  if (!(fn > 0.0)) return {};
  const Vec3 roll = omega_rel - dot(omega_rel, n) * n;
  const double length = norm(roll);
  if (length == 0.0) return {};
  return (-mu_r * r_eff * fn / length) * roll;
}

}  // namespace bubblebed
