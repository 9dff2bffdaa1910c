// One sphere between the plates of the experiment's 8 mm gap, released from
// rest in still gas (the decoupled drag): its terminal velocity is the root
// of m g - V rho_g g - F_d(U_t) = 0 with the drag of eqs (4)-(5) at its
// local porosity, the own kernel term spread over the gap,
// eps = 1 - lambda W(0) (pi/6) d^3 / D = 0.9950, solved here by bisection
// from the paper's formula typed out again. Once it falls steadily it is
// pushed across the gap: the gas there is at rest, so the sideways speed
// decays as exp(-K t / m) with K = (m g - V rho_g g) / U_t, the drag over
// the slip at the terminal velocity. The gas is held still (hydrostatic
// pressure: the buoyancy comes through -V grad p).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/config/derived.hpp"
#include "solver/coupling/decoupled_scheme.hpp"
#include "solver/coupling/sphere_projection.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/spheres/sphere_dem.hpp"

using namespace bubblebed;

namespace {
// eqs (4)-(5): F = (pi/8) d^2 C_d rho |w| w eps^2
double paper_drag_force(double eps, double w, const Case& c) {
  const double d = c.particle_diameter, mu = c.gas_viscosity, rho = c.gas_density;
  const double re = rho * w * d / mu;
  const double cd =
      24.0 * std::pow(eps, -3.7) / re + 3.6 * std::pow(eps, -4.387) / std::pow(re, 0.313);
  return M_PI / 8.0 * d * d * cd * rho * w * w * eps * eps;
}
}  // namespace

TEST(SphereTerminalVelocity, ALoneSphereBetweenThePlatesFallsAtTheRootOfTheForceBalance) {
  Case c;
  // 3 cm wide: farther from both side walls than the kernel's support,
  // 3 l = 11.6 mm; in the middle of the gap, clear of both plates
  c.domain_width = 0.03;
  c.domain_height = 20.0;  // it falls 17 m in 3.3 s
  c.particle_count = 1;
  c.grid_nx = 2;
  c.grid_ny = 100;
  // a lone sphere has no partners: a wide skin only spares the tall
  // column's cell grid most rebuilds (its cells d + skin on a side)
  c.neighbour_skin = 2.0;
  const Derived dv = derive(c);
  const double d = c.particle_diameter, V = M_PI / 6.0 * d * d * d, D = c.plate_gap;
  const double l = c.kernel_length * d;
  const double eps = 1.0 - c.kernel_lambda * 66.0 * 7.0 / (478.0 * M_PI * l * l) * V / D;
  const double net = dv.mass * c.gravity - V * c.gas_density * c.gravity;
  double lo = 0.0, hi = 30.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (paper_drag_force(eps, mid, c) < net ? lo : hi) = mid;
  }
  const double expected = 0.5 * (lo + hi);

  const ModuleParameters m = module_parameters(c);
  const Grid g(c.grid_nx, c.grid_ny, c.domain_width, c.domain_height);
  GasSolver gas(g, m.gas);
  gas.set_hydrostatic_pressure();  // still gas, never stepped
  CouplingParameters cp = m.coupling;
  cp.slab_depth = cp.depth = D;
  DecoupledScheme coupling(g, cp, 1);
  Spheres s;
  s.resize(1);
  s.x[0] = 0.5 * c.domain_width;
  s.y[0] = c.domain_height - 0.1;
  s.z[0] = 0.5 * D;
  SphereDem dem(sphere_dem_parameters(c), 1);
  Particles plane;
  long step = 0;
  const auto forces = [&] {
    project_onto_plane(s, plane);
    coupling.update_particle_forces(plane, gas, step);
    take_gas_forces(plane, coupling.drag_coefficients(), s);
  };
  const auto run_until = [&](double t_end) {
    while (step * c.cfd_dt < t_end) {
      for (int k = 0; k < dv.dem_substeps; ++k) dem.step(s, dv.dem_substep);
      ++step;
      forces();
    }
  };
  forces();
  run_until(3.0);
  EXPECT_NEAR(plane.local_porosity[0], eps, 1e-12);
  const double v = -s.vy[0];
  std::printf(
      "  eps %.4f: fell %.2f m in 3 s at %.4f m/s; root of the force balance %.4f m/s "
      "(%+.3f%%)\n",
      eps, c.domain_height - 0.1 - s.y[0], v, expected, 100 * (v / expected - 1));
  EXPECT_NEAR(v, expected, 0.005 * expected);

  // across the gap: exp(-K t / m) over 0.3 s
  const double w0 = 0.002, K = net / expected, t0 = step * c.cfd_dt;
  s.vz[0] = w0;
  forces();
  run_until(t0 + 0.3);
  const double decay = std::exp(-K * (step * c.cfd_dt - t0) / dv.mass);
  std::printf("  across the gap: w/w0 = %.5f, exp(-K t/m) = %.5f\n", s.vz[0] / w0, decay);
  EXPECT_NEAR(s.vz[0] / w0, decay, 0.002 * decay);
  EXPECT_GT(s.z[0] - 0.5 * D, 0.0);
  EXPECT_LT(s.z[0] + 0.5 * d, D);  // it never reached the front plate
}
