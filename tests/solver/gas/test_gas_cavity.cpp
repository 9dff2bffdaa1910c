// Lid-driven cavity (eps = 1, no gravity, no drag) against
//   U. Ghia, K. N. Ghia, C. T. Shin, "High-Re solutions for incompressible
//   flow using the Navier-Stokes equations and a multigrid method",
//   J. Comput. Phys. 48 (1982) 387-411:
//   Table I  (u along the vertical line through the centre, x = 0.5),
//   Table II (v along the horizontal line through the centre, y = 0.5),
// columns Re = 100 and Re = 1000, computed there on a 129 x 129 grid.
// Unit square, lid speed 1 (moving wall at the top), rho = 1, mu = 1/Re.
// Marched to steady state with a large pseudo time step (one outer
// iteration per step). The computed profile (u on the x-faces at x = 0.5,
// v on the y-faces at y = 0.5, with the wall values at the ends) is
// interpolated linearly to Ghia's points; the largest deviation is
// measured in units of the lid speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/solver/gas/test_gas_support.hpp"

using namespace bubblebed;
using namespace bubblebed::gas_test;

namespace {

// Table I: y and u(0.5, y); Table II: x and v(x, 0.5). From the top/right wall down.
const double kGhiaY[17] = {1.0000, 0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5000,
                           0.4531, 0.2813, 0.1719, 0.1016, 0.0703, 0.0625, 0.0547, 0.0000};
const double kGhiaU100[17] = {1.00000,  0.84123,  0.78871,  0.73722,  0.68717,  0.23151,
                              0.00332,  -0.13641, -0.20581, -0.21090, -0.15662, -0.10150,
                              -0.06434, -0.04775, -0.04192, -0.03717, 0.00000};
const double kGhiaU1000[17] = {1.00000,  0.65928,  0.57492,  0.51117,  0.46604,  0.33304,
                               0.18719,  0.05702,  -0.06080, -0.10648, -0.27805, -0.38289,
                               -0.29730, -0.22220, -0.20196, -0.18109, 0.00000};
const double kGhiaX[17] = {1.0000, 0.9688, 0.9609, 0.9531, 0.9453, 0.9063, 0.8594, 0.8047, 0.5000,
                           0.2344, 0.2266, 0.1563, 0.0938, 0.0781, 0.0703, 0.0625, 0.0000};
const double kGhiaV100[17] = {0.00000,  -0.05906, -0.07391, -0.08864, -0.10313, -0.16914,
                              -0.22445, -0.24533, 0.05454,  0.17527,  0.17507,  0.16077,
                              0.12317,  0.10890,  0.10091,  0.09233,  0.00000};
const double kGhiaV1000[17] = {0.00000,  -0.21388, -0.27669, -0.33714, -0.39188, -0.51550,
                               -0.42665, -0.31966, 0.02526,  0.32235,  0.33075,  0.37095,
                               0.32627,  0.30353,  0.29012,  0.27485,  0.00000};

double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  for (std::size_t k = 0; k + 1 < xs.size(); ++k)
    if (x >= xs[k] && x <= xs[k + 1])
      return ys[k] + (x - xs[k]) / (xs[k + 1] - xs[k]) * (ys[k + 1] - ys[k]);
  return NAN;
}

struct CavityResult {
  double u_deviation, v_deviation;  // largest |computed - Ghia| / lid speed
  int steps;
  double mass_residual;
};

CavityResult run_cavity(int n, double re, ConvectionScheme scheme, double dt, int max_steps) {
  const Grid g(n, n, 1.0, 1.0);
  GasParameters prm;
  prm.density = 1.0;
  prm.viscosity = 1.0 / re;
  prm.gravity = 0.0;
  prm.boundaries.bottom = {BoundaryType::NoSlipWall, 0.0};
  prm.boundaries.top = {BoundaryType::MovingWall, 1.0};
  prm.convection = scheme;
  prm.mass_tolerance = 1e-8;
  // pseudo-time marching: one SIMPLER iteration per step, each step
  // starting where the last ended (an extrapolated start would act as a
  // momentum term on this iteration and destabilise it at Re = 1000)
  prm.max_outer_iterations = 1;
  prm.extrapolate_initial_guess = false;
  GasSolver gas(g, prm);
  const StepArrays a(g, 1.0);
  CavityResult r{};
  r.steps = march_to_steady(gas, a, dt, 1e-6, max_steps);
  r.mass_residual = gas.step(a.input(dt)).mass_residual;

  std::vector<double> ys{0.0}, us{0.0};  // u on x = 0.5 (x-faces i = n/2), walls at the ends
  for (int j = 0; j < n; ++j) {
    ys.push_back(g.y_centre(j));
    us.push_back(gas.u()(n / 2, j));
  }
  ys.push_back(1.0);
  us.push_back(1.0);
  std::vector<double> xs{0.0}, vs{0.0};  // v on y = 0.5 (y-faces j = n/2)
  for (int i = 0; i < n; ++i) {
    xs.push_back(g.x_centre(i));
    vs.push_back(gas.v()(i, n / 2));
  }
  xs.push_back(1.0);
  vs.push_back(0.0);
  const double* gu = re > 500 ? kGhiaU1000 : kGhiaU100;
  const double* gv = re > 500 ? kGhiaV1000 : kGhiaV100;
  for (int k = 0; k < 17; ++k) {
    r.u_deviation = nan_max(r.u_deviation, std::fabs(interpolate(ys, us, kGhiaY[k]) - gu[k]));
    r.v_deviation = nan_max(r.v_deviation, std::fabs(interpolate(xs, vs, kGhiaX[k]) - gv[k]));
  }
  std::printf(
      "cavity Re = %g, %d x %d, %s: steady after %d steps; largest deviation from Ghia "
      "u %.4f, v %.4f (of the lid speed); mass residual %.1e\n",
      re, n, n, scheme == ConvectionScheme::VanLeer ? "van Leer" : "power law", r.steps,
      r.u_deviation, r.v_deviation, r.mass_residual);
  return r;
}

}  // namespace

TEST(Cavity, Re100Grid64PowerLawMatchesGhia) {
  const CavityResult r = run_cavity(64, 100.0, ConvectionScheme::PowerLaw, 0.05, 20000);
  ASSERT_LE(r.steps, 20000) << "not steady";
  EXPECT_LT(r.u_deviation, 0.02);
  EXPECT_LT(r.v_deviation, 0.02);
  EXPECT_LT(r.mass_residual, 1e-6);
}

TEST(Cavity, Re100Grid64VanLeerMatchesGhia) {
  const CavityResult r = run_cavity(64, 100.0, ConvectionScheme::VanLeer, 0.05, 20000);
  ASSERT_LE(r.steps, 20000) << "not steady";
  EXPECT_LT(r.u_deviation, 0.02);
  EXPECT_LT(r.v_deviation, 0.02);
  EXPECT_LT(r.mass_residual, 1e-6);
}

// Re = 1000 on 128 x 128 takes about 40 s (van Leer) and as long with the
// power law on this machine, so it is not in the default suite. Run with
//   bubblebed_tests --gtest_also_run_disabled_tests --gtest_filter='Cavity.DISABLED_*'
// Measured: van Leer 0.0053 (u) and 0.0087 (v) of the lid speed; the
// power law, which leans to upwinding (numerical diffusion) at cell Peclet
// numbers of a few (up to 1000/128 = 7.8 at the lid speed), 0.028 and
// 0.026. The bound asserted for van Leer is the one of Re = 100; the power
// law's figure is recorded only.
TEST(Cavity, DISABLED_Re1000Grid128VanLeerMatchesGhia) {
  const CavityResult r = run_cavity(128, 1000.0, ConvectionScheme::VanLeer, 0.1, 20000);
  ASSERT_LE(r.steps, 20000) << "not steady";
  EXPECT_LT(r.u_deviation, 0.02);
  EXPECT_LT(r.v_deviation, 0.02);
}

TEST(Cavity, DISABLED_Re1000Grid128PowerLawRecorded) {
  const CavityResult r = run_cavity(128, 1000.0, ConvectionScheme::PowerLaw, 0.1, 20000);
  ASSERT_LE(r.steps, 20000) << "not steady";
  RecordProperty("u_deviation", std::to_string(r.u_deviation));
  RecordProperty("v_deviation", std::to_string(r.v_deviation));
}
