// The sphere mode's contact laws as pure functions (laws/tangential_spring_3d.hpp,
// laws/rolling_resistance.hpp's rolling_torque_3d) against their formulas:
// the turned history keeps its length and leaves the normal; in a plane the
// 3D spring is the 2D law of contact_law.hpp; the rolling torque ignores a
// twist about the normal.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/laws/contact_law.hpp"
#include "solver/laws/rolling_resistance.hpp"
#include "solver/laws/tangential_spring_3d.hpp"

using namespace bubblebed;

namespace {

// The default pair (k_n = 200 N/m, e = 0.9, m_eff = m / 2 of the paper's
// particle, k_t = 2/7 k_n, eta_t = eta_n / 2, f = 0.3) at its default step.
SteppedContactLaw default_pair() {
  return at_step(make_spring_dashpot(200.0, 0.9, 0.5 * 2.2207e-6, 2.0 / 7.0, 0.5, 0.3), 1.6667e-5);
}

}  // namespace

// xi = (3, 4, 12) um against n = (0, 0, 1): turned to (3, 4, 0) scaled to
// |xi| = 13 um, i.e. (7.8, 10.4, 0) um.
TEST(TangentialSpring3d, TheTurnedHistoryKeepsItsLengthInTheTangentPlane) {
  const Vec3 t = turned_into_plane({3e-6, 4e-6, 12e-6}, {0.0, 0.0, 1.0});
  EXPECT_NEAR(t.x, 7.8e-6, 1e-18);
  EXPECT_NEAR(t.y, 10.4e-6, 1e-18);
  EXPECT_EQ(t.z, 0.0);
  const Vec3 n = {2.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0};  // a slanted normal
  const Vec3 xi = {1e-6, -2e-6, 5e-7};
  const Vec3 turned = turned_into_plane(xi, n);
  EXPECT_NEAR(dot(turned, n), 0.0, 1e-21);
  EXPECT_NEAR(norm(turned), norm(xi), 1e-20);
  const Vec3 already = {1e-6, 0.0, -1e-6};  // normal to (2/3, 1/3, 2/3): unchanged
  EXPECT_EQ(turned_into_plane(already, n).x, already.x);
}

// In the plane z = 0, with n = (0.6, 0.8, 0) and t = (-n_y, n_x, 0) the 2D
// tangent, the 3D spring gives the 2D law's F_t along t, in stick and in
// slip, and the same history.
TEST(TangentialSpring3d, InAPlaneItIsTheTwoDimensionalLaw) {
  const SteppedContactLaw law = default_pair();
  const Vec3 n = {0.6, 0.8, 0.0}, t = {-0.8, 0.6, 0.0};
  for (double vt : {0.01, -0.3, 2.0}) {  // sticking to sliding
    double xi2 = 4e-6;
    Vec3 xi3 = xi2 * t;
    const double overlap = 2e-5, approach = 0.05;
    const ContactForce f2 = contact_force(law, overlap, approach, vt, xi2);
    const Vec3 f3 = tangential_spring_force(law, f2.fn, n, vt * t, xi3);
    EXPECT_NEAR(dot(f3, t), f2.ft, 1e-15 * std::fabs(f2.ft) + 1e-22) << "v_t " << vt;
    EXPECT_NEAR(f3.z, 0.0, 1e-22);
    EXPECT_NEAR(dot(xi3, t), xi2, 1e-18) << "v_t " << vt;
  }
}

// Sliding: |F_t| = f F_n exactly, along the trial force -k_t xi - eta_t v_t
// (here a history along the slip: against the slip), and the reset spring
// then gives it.
TEST(TangentialSpring3d, SlidingGivesTheCoulombForceAgainstTheSlip) {
  const SteppedContactLaw law = default_pair();
  const Vec3 n = {0.0, 1.0, 0.0}, vt = {0.3, 0.0, -0.4};
  Vec3 xi = {1.5e-5, 0.0, -2e-5};
  const double fn = 1e-3;
  const Vec3 ft = tangential_spring_force(law, fn, n, vt, xi);
  EXPECT_NEAR(norm(ft), 0.3 * fn, 1e-18);
  EXPECT_NEAR(ft.x / norm(ft), -0.6, 1e-12);
  EXPECT_NEAR(ft.z / norm(ft), 0.8, 1e-12);
  const Vec3 back = -law.law.kt * xi - law.law.eta_t * vt;
  EXPECT_NEAR(back.x, ft.x, 1e-18);
  EXPECT_NEAR(back.z, ft.z, 1e-18);
}

// M_r = -mu_r R* F_n omega_roll / |omega_roll|: a twist about n gives none;
// a roll about x gives mu_r R* F_n against it; a mixed rotation its rolling
// part's direction.
TEST(RollingTorque3d, OpposesTheRollingPartAndIgnoresTheTwist) {
  const double mu = 0.025, r = 0.38625e-3, fn = 2e-5, m = mu * r * fn;
  const Vec3 n = {0.0, 1.0, 0.0};
  const Vec3 twist = rolling_torque_3d(mu, r, fn, {0.0, 40.0, 0.0}, n);
  EXPECT_EQ(norm(twist), 0.0);
  const Vec3 roll = rolling_torque_3d(mu, r, fn, {30.0, 0.0, 0.0}, n);
  EXPECT_DOUBLE_EQ(roll.x, -m);
  const Vec3 mixed = rolling_torque_3d(mu, r, fn, {3.0, 50.0, -4.0}, n);
  EXPECT_NEAR(mixed.x, -0.6 * m, 1e-12 * m);
  EXPECT_NEAR(mixed.y, 0.0, 1e-12 * m);
  EXPECT_NEAR(mixed.z, 0.8 * m, 1e-12 * m);
  EXPECT_EQ(norm(rolling_torque_3d(mu, r, -fn, {30.0, 0.0, 0.0}, n)), 0.0);  // tension
  // the 2D law: rotation about z, n in the plane
  EXPECT_DOUBLE_EQ(rolling_torque_3d(mu, r, fn, {0.0, 0.0, 5.0}, {0.6, 0.8, 0.0}).z,
                   rolling_torque(mu, r, fn, 5.0));
}
