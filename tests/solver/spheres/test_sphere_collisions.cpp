// The sphere mode's DEM (spheres/sphere_dem.cpp) against analytic contact
// mechanics, along slanted directions so that every component is used:
//  - a sphere-sphere collision: restitution e and contact time
//    t_c = sqrt(pi^2 + ln^2 e) sqrt(m_eff / k_n), m_eff = m / 2;
//  - a sphere striking the front plate: rebound ratio e, t_c with m_eff = m;
//  - a sphere sliding on the floor and on the back plate: it rolls from
//    t = 2 v0 / (7 f g) at 5 v0 / 7 (I = 2/5 m r^2);
//  - a sphere rolling on the floor under the constant rolling torque
//    mu_r r m g: it decelerates at mu_r g / 1.4;
//  - an elastic frictionless gas of spheres: energy conserved.
// The step is the case's DEM substep (1.6667e-5 s, some 14 steps per pair
// contact); each collision test sweeps where in a step the contact starts
// and asserts the worst phase, as the disc tests do.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "solver/config/derived.hpp"
#include "solver/spheres/sphere_dem.hpp"
#include "solver/util/vec3.hpp"
#include "tests/solver/spheres/sphere_beds.hpp"

using namespace bubblebed;

namespace {

constexpr int kPhases = 32;
const Vec3 kSlant = {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0};

double default_step() { return derive(Case{}).dem_substep; }

double analytic_contact_time(double k, double e, double m_eff) {
  return std::sqrt(M_PI * M_PI + std::log(e) * std::log(e)) * std::sqrt(m_eff / k);
}

double crossing(double t, double dt, double prev, double now) {
  return t - dt * now / (now - prev);
}

struct Impact {
  double restitution, duration;
};

// Follows an overlap signal through one contact: the times its sign changes,
// interpolated between steps; stops three steps after the contact ends.
template <class Step, class Overlap>
double contact_duration(double dt, Step step, Overlap overlap) {
  double t = 0.0, prev = overlap(), t_in = -1.0, t_out = -1.0;
  for (int after = 0, s = 0; after < 3 && s < 100000; ++s) {
    step();
    t += dt;
    const double now = overlap();
    if (now > 0.0 && prev <= 0.0 && t_in < 0.0) t_in = crossing(t, dt, prev, now);
    if (now <= 0.0 && prev > 0.0) t_out = crossing(t, dt, prev, now);
    if (t_out > 0.0) ++after;
    prev = now;
  }
  return t_out - t_in;
}

int index_of(const Spheres& s, int id) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.id[i] == id) return static_cast<int>(i);
  return -1;
}

// Two spheres at +-v along kSlant; contact starts `phase` into step 21.
Impact head_on(double e, double dt, double phase) {
  Case c = test::sphere_box(0.05);
  c.restitution = e;
  const double d = c.particle_diameter, v = 0.5, gap = 2.0 * v * dt * (20.0 + phase);
  SphereDem dem(sphere_dem_parameters(c), 2);
  Spheres s;
  s.resize(2);
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? -0.5 : 0.5;
    s.x[k] = 0.025 + side * (d + gap) * kSlant.x;
    s.y[k] = 0.025 + side * (d + gap) * kSlant.y;
    s.z[k] = 0.025 + side * (d + gap) * kSlant.z;
    s.vx[k] = -2.0 * side * v * kSlant.x;
    s.vy[k] = -2.0 * side * v * kSlant.y;
    s.vz[k] = -2.0 * side * v * kSlant.z;
  }
  const auto relative = [&](auto Spheres::*a) {
    return (s.*a)[index_of(s, 1)] - (s.*a)[index_of(s, 0)];
  };
  const double duration = contact_duration(
      dt, [&] { dem.step(s, dt); },
      [&] {
        return d - std::sqrt(relative(&Spheres::x) * relative(&Spheres::x) +
                             relative(&Spheres::y) * relative(&Spheres::y) +
                             relative(&Spheres::z) * relative(&Spheres::z));
      });
  const double separating = relative(&Spheres::vx) * kSlant.x + relative(&Spheres::vy) * kSlant.y +
                            relative(&Spheres::vz) * kSlant.z;
  return {separating / (2.0 * v), duration};
}

// One sphere moving at v along +z into the front plate (z = D).
Impact plate_impact(double e, double dt, double phase) {
  Case c = test::sphere_box(0.05);
  c.restitution = e;
  const double r = 0.5 * c.particle_diameter, v = 0.5, D = c.plate_gap;
  SphereDem dem(sphere_dem_parameters(c), 1);
  Spheres s;
  s.resize(1);
  s.x = {0.02};
  s.y = {0.03};
  s.z = {D - r - v * dt * (20.0 + phase)};
  s.vz = {v};
  const double duration = contact_duration(
      dt, [&] { dem.step(s, dt); }, [&] { return s.z[0] + r - D; });
  return {-s.vz[0] / v, duration};
}

template <class F>
double worst_over_phases(F relative_error) {
  double worst = 0.0;
  for (int k = 0; k < kPhases; ++k)
    worst = std::max(worst, std::fabs(relative_error((k + 0.5) / kPhases)));
  return worst;
}

}  // namespace

// e within 1% at the default step, as the discs (the scheme's first-order
// errors of the dashpot: test_dem_collisions.cpp); t_c within 2%.
TEST(SphereCollision, AHeadOnPairReboundsAtTheRestitutionAfterTheContactTime) {
  const Case c;
  const double e = c.restitution, dt = default_step();
  const double tc = analytic_contact_time(c.spring_stiffness, e, 0.5 * test::sphere_mass(c));
  const double e_error =
      worst_over_phases([&](double ph) { return (head_on(e, dt, ph).restitution - e) / e; });
  const double t_error =
      worst_over_phases([&](double ph) { return (head_on(e, dt, ph).duration - tc) / tc; });
  std::cout << "spheres, e = " << e << ": worst |e_meas - e| / e = " << e_error
            << ", worst |t - t_c| / t_c = " << t_error << " (t_c " << tc << " s)\n";
  EXPECT_LT(e_error, 0.01);
  EXPECT_LT(t_error, 0.02);
}

TEST(SphereCollision, ASphereStrikingThePlateReboundsAtTheRestitution) {
  const Case c;
  const double e = c.restitution, dt = default_step();
  const double tc = analytic_contact_time(c.spring_stiffness, e, test::sphere_mass(c));
  const double e_error =
      worst_over_phases([&](double ph) { return (plate_impact(e, dt, ph).restitution - e) / e; });
  const double t_error =
      worst_over_phases([&](double ph) { return (plate_impact(e, dt, ph).duration - tc) / tc; });
  std::cout << "plate, e = " << e << ": worst |v'/v - e| / e = " << e_error
            << ", worst |t - t_c| / t_c = " << t_error << " (t_c " << tc << " s)\n";
  EXPECT_LT(e_error, 0.005);
  EXPECT_LT(t_error, 0.02);
}

namespace {

struct Roll {
  double t_stick, v_final;
};

// A sphere pressed onto wall w at speed v0 along u (in the wall's plane), no
// spin: the time its contact point stops slipping, and its speed after.
Roll slip_to_roll(Case c, int w, const Vec3& u, double press, bool gravity_presses) {
  const double dt = default_step(), r = 0.5 * c.particle_diameter, v0 = 0.5;
  const double t_roll = 2.0 * v0 / (7.0 * c.friction * press / test::sphere_mass(c));
  SphereDem dem(sphere_dem_parameters(c), 1);
  Spheres s = test::sphere_on_wall(c, w, press, 0.05, 0.05, 0.05, v0 * u.x, v0 * u.y, v0 * u.z,
                                   gravity_presses);
  Vec3 n;  // the wall's outward normal
  (w == 2 ? n.y : n.z) = -1.0;
  const auto slip = [&] {
    const Vec3 v = {s.vx[0], s.vy[0], s.vz[0]}, om = {s.wx[0], s.wy[0], s.wz[0]};
    return dot(v + r * cross(om, n), u);
  };
  double t = 0.0, prev = slip(), t_stick = -1.0, v_sum = 0.0;
  int n_sum = 0;
  while (t < 2.0 * t_roll) {
    dem.step(s, dt);
    t += dt;
    const double now = slip();
    if (t_stick < 0.0 && now <= 0.0) t_stick = crossing(t, dt, prev, now);
    if (t > 1.5 * t_roll) {  // averaged over the tangential spring's wobble
      v_sum += s.vx[0] * u.x + s.vy[0] * u.y + s.vz[0] * u.z;
      ++n_sum;
    }
    prev = now;
  }
  return {t_stick, v_sum / n_sum};
}

void expect_rolling(const Roll& r, double press_accel, double friction, const char* where) {
  const double v0 = 0.5, t_roll = 2.0 * v0 / (7.0 * friction * press_accel);
  std::cout << where << ": rolls from " << r.t_stick << " s (analytic " << t_roll << ") at "
            << r.v_final << " m/s (analytic " << 5.0 * v0 / 7.0 << ")\n";
  EXPECT_NEAR(r.t_stick, t_roll, 0.01 * t_roll) << where;
  EXPECT_NEAR(r.v_final, 5.0 * v0 / 7.0, 0.01 * 5.0 * v0 / 7.0) << where;
}

}  // namespace

TEST(SphereSlipToRoll, OnTheFloorAlongASlantRollsAtTwoSeventhsTimeAndFiveSeventhsSpeed) {
  Case c;
  c.domain_width = c.domain_height = 0.2;
  c.plate_gap = 0.2;
  const Roll r = slip_to_roll(c, 2, {0.6, 0.0, 0.8}, test::sphere_mass(c) * c.gravity, true);
  expect_rolling(r, c.gravity, c.friction, "floor");
}

// The back plate, pressed onto it by an external force m g (gravity off):
// the plates' friction is the walls' Coulomb law.
TEST(SphereSlipToRoll, OnTheBackPlateRollsAtTwoSeventhsTimeAndFiveSeventhsSpeed) {
  Case c = test::sphere_box(0.2);
  const double g = 9.81;
  const Roll r = slip_to_roll(c, 4, {0.6, 0.8, 0.0}, test::sphere_mass(c) * g, false);
  expect_rolling(r, g, c.friction, "back plate");
}

namespace {

// The speed of a sphere set rolling without slip at v0 along (0.6, 0, 0.8)
// on the floor, after `duration`.
double rolling_speed_after(const Case& c, double v0, double duration) {
  const double dt = default_step(), r = 0.5 * c.particle_diameter;
  SphereDem dem(sphere_dem_parameters(c), 1);
  Spheres s = test::sphere_on_wall(c, 2, test::sphere_mass(c) * c.gravity, 0.05, 0.0, 0.05,
                                   0.6 * v0, 0.0, 0.8 * v0, true);
  s.wz = {-0.6 * v0 / r};  // v + r omega x (0, -1, 0) = 0
  s.wx = {0.8 * v0 / r};
  for (double t = 0.0; t < duration - 0.5 * dt; t += dt) dem.step(s, dt);
  return std::hypot(s.vx[0], s.vz[0]);
}

}  // namespace

TEST(SphereRolling, DeceleratesAtTheRateOfTheConstantRollingTorque) {
  Case c;
  c.domain_width = c.domain_height = c.plate_gap = 0.2;
  c.rolling_friction = 0.2;
  const double v0 = 0.5, a = c.rolling_friction * c.gravity / 1.4, duration = 0.5 * v0 / a;
  const double v = rolling_speed_after(c, v0, duration);
  std::cout << "rolling, mu_r = 0.2: v = " << v << " m/s after " << duration << " s (analytic "
            << v0 - a * duration << ")\n";
  EXPECT_NEAR(v, v0 - a * duration, 0.01 * (v0 - a * duration));
}

TEST(SphereRolling, KeepsRollingWithoutRollingResistance) {
  Case c;
  c.domain_width = c.domain_height = c.plate_gap = 0.2;
  EXPECT_NEAR(rolling_speed_after(c, 0.5, 0.1), 0.5, 1e-3);
}

namespace {

// 343 spheres on a 7^3 lattice in a 3 cm cube, random velocities, e = 1,
// f = 0: the relative change of kinetic + spring energy after `duration`.
double elastic_gas_drift(double dt, double duration) {
  Case c = test::sphere_box(0.03);
  c.restitution = 1.0;
  c.friction = 0.0;
  const int side = 7, n = side * side * side;
  const double spacing = 0.03 / side;
  SphereDem dem(sphere_dem_parameters(c), n);
  Spheres s;
  s.resize(n);
  Random rng(2024);
  for (int i = 0; i < n; ++i) {
    s.x[i] = (i % side + 0.5) * spacing;
    s.y[i] = (i / side % side + 0.5) * spacing;
    s.z[i] = (i / (side * side) + 0.5) * spacing;
    s.vx[i] = rng.uniform(-0.3, 0.3);
    s.vy[i] = rng.uniform(-0.3, 0.3);
    s.vz[i] = rng.uniform(-0.3, 0.3);
  }
  const double e0 = dem.kinetic_energy(s) + dem.potential_energy(s);
  for (long k = 0, steps = std::lround(duration / dt); k < steps; ++k) dem.step(s, dt);
  return (dem.kinetic_energy(s) + dem.potential_energy(s) - e0) / e0;
}

}  // namespace

// As the discs' gas (test_dem_collisions.cpp): with the spring's kink
// averaged over a step the drift falls with the step's third power; the
// assertion is made at a quarter of the default step.
TEST(SphereEnergy, AnElasticGasConservesEnergy) {
  const double coarse = elastic_gas_drift(default_step(), 0.1);
  const double fine = elastic_gas_drift(default_step() / 4, 0.1);
  std::cout << "elastic sphere gas, 0.1 s: drift " << coarse << " at the default step, " << fine
            << " at a quarter of it\n";
  EXPECT_LT(std::fabs(fine), 1e-4);
  EXPECT_LT(std::fabs(fine), std::fabs(coarse));
}
