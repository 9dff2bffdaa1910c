// The Cundall-Strack tangential spring of a contact between spheres
// (docs/model.md#the-sphere-mode): contact_law.hpp's law with its history
// xi a vector in the contact's tangent plane instead of a scalar.
//
// As the pair turns, the history is turned with it before each increment:
// its component along the current normal n is removed and its length kept
// (LAMMPS pair granular, "rotate and rescale" of the tangential history):
//   xi <- (xi - (xi.n) n) |xi| / |xi - (xi.n) n|
// then, as in 2D,
//   xi += v_t dt,   F_t = -k_t xi - eta_t v_t,   |F_t| <= f |F_n|,
// and on sliding xi = -(F_t + eta_t v_t) / k_t, so that the spring-dashpot
// gives exactly the Coulomb force. v_t is the slip velocity of the contact
// point (normal component removed) [m/s]; xi [m]; F_t on the first body [N].
// In the plane z = 0 with n and v_t in it, xi stays in it and the law is the
// 2D one component by component.
#pragma once

#include <cmath>

#include "solver/laws/contact_law.hpp"
#include "solver/util/vec3.hpp"

namespace bubblebed {

// xi turned into the plane normal to n (|n| = 1), its length kept.
inline Vec3 turned_into_plane(const Vec3& xi, const Vec3& n) {
  const double along = dot(xi, n);
  if (along == 0.0) return xi;
  const Vec3 in_plane = xi - along * n;
  const double length2 = dot(in_plane, in_plane);
  if (!(length2 > 0.0)) return {};
  return std::sqrt(dot(xi, xi) / length2) * in_plane;
}

// F_t of a contact in touch (overlap > 0) with normal force fn; updates xi.
inline Vec3 tangential_spring_force(const SteppedContactLaw& s, double fn, const Vec3& n,
                                    const Vec3& vt, Vec3& xi) {
  const SpringDashpot& law = s.law;
  xi = turned_into_plane(xi, n) + s.dt * vt;
  Vec3 ft = -law.kt * xi - law.eta_t * vt;
  const double limit = law.friction * std::fabs(fn);
  const double ft2 = dot(ft, ft);
  if (ft2 > limit * limit) {
    ft = (limit / std::sqrt(ft2)) * ft;
    xi = -s.inv_kt * (ft + law.eta_t * vt);
  }
  return ft;
}

}  // namespace bubblebed
