// The interaction schemes on a settled bed (interaction_schemes.hpp): the classic
// coupled scheme exchanges momentum exactly (Newton's third law, to
// round-off); the decoupled scheme reports its imbalance; the packed bed
// with the gas flowing through held particles has the Ergun pressure drop
// (Ergun 1952, at the bed's mean grid porosity); a run restarts bit for
// bit and does not depend on the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/coupling/interaction_schemes.hpp"
#include "solver/measures/bed_height.hpp"
#include "solver/measures/probes.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/run/simulation.hpp"
#include "tests/solver/coupling/exchange_balance.hpp"
#include "tests/solver/run/test_bed_support.hpp"

using namespace bubblebed;

TEST(Coupling, CoupledSchemeBalancesMomentumExchangeToRoundOff) {
  Case c = bed_test::half_bed_case();
  c.coupling = "coupled";
  Simulation sim(module_parameters(c), bed_test::packed(c));
  test::expect_exchange_balanced(sim, 40);
  const MomentumExchange& e = sim.coupling().exchange();
  std::printf("  coupled, step 40: sum of drags %.6e N, gas source %.6e N, imbalance %.1e N\n",
              e.particle_drag_y, e.gas_source_y, e.imbalance_y());
}

TEST(Coupling, DecoupledSchemeReportsItsImbalance) {
  Case c = bed_test::half_bed_case();
  Simulation sim(module_parameters(c), bed_test::packed(c));
  for (int k = 0; k < 40; ++k) sim.step();
  const MomentumExchange& e = sim.coupling().exchange();
  EXPECT_TRUE(std::isfinite(e.imbalance_y()));
  // the local and the grid porosity differ, so the two forces differ
  EXPECT_GT(std::abs(e.imbalance_y()), 1e-3 * std::abs(e.particle_drag_y));
  std::printf("  decoupled, step 40: sum of drags %.6e N, gas source %.6e N, imbalance %.3e N "
              "(%.1f%%)\n",
              e.particle_drag_y, e.gas_source_y, e.imbalance_y(),
              100 * e.imbalance_y() / e.particle_drag_y);
}

namespace {
// Ergun (1952): dp/L = 150 mu U (1-e)^2 / (e^3 d^2) + 1.75 rho U^2 (1-e) / (e^3 d)
double ergun_gradient(double eps, double U, const Case& c) {
  const double d = c.particle_diameter, s = 1.0 - eps;
  return 150.0 * c.gas_viscosity * U * s * s / (eps * eps * eps * d * d) +
         1.75 * c.gas_density * U * U * s / (eps * eps * eps * d);
}
}  // namespace

TEST(Coupling, HeldPackedBedHasTheErgunPressureDrop) {
  Case c = bed_test::half_bed_case();
  const Particles packed = bed_test::packed(c);
  const double h = bed_height_percentile(packed, 0.5 * c.particle_diameter, 0.99);
  for (double U : {0.2, 0.4}) {
    c.inlet_velocity = U;
    const Grid g(c.grid_nx, c.grid_ny, c.domain_width, c.domain_height);
    GasSolver gas(g, module_parameters(c).gas);
    gas.set_hydrostatic_pressure();
    const auto scheme = make_interaction_scheme(g, module_parameters(c).coupling, packed.size());
    InteractionScheme& coupling = *scheme;
    Particles p = packed;
    coupling.update_gas_sources(p, gas);
    const CellField eps = coupling.porosity();
    for (int k = 0; k < 200; ++k) {
      coupling.update_gas_sources(p, gas);  // the slip changes with the gas
      const GasStepReport r =
          gas.step({eps, eps, coupling.beta_x(), coupling.beta_y(), coupling.particle_u(),
                    coupling.particle_v(), c.cfd_dt, (k + 1) * c.cfd_dt});
      ASSERT_TRUE(r.converged);
    }
    // the mean grid porosity of the rows below the bed surface
    double sum = 0.0;
    int cells = 0;
    for (int j = 0; (j + 1) * g.dy <= h; ++j)
      for (int i = 0; i < g.nx; ++i, ++cells) sum += eps(i, j);
    const double eps_mean = sum / cells;
    // pressure drop from the distributor (row 0 extrapolated to y = 0) to the
    // line 2 cm above the bed, less the gas column's weight
    const LineAverage row0 = line_average(g, eps, gas.p(), 0.5 * g.dy);
    const LineAverage row1 = line_average(g, eps, gas.p(), 1.5 * g.dy);
    const double p0 = row0.pressure + 0.5 * (row0.pressure - row1.pressure);
    const double y_top = h + 0.02;
    const double dp = p0 - line_average(g, eps, gas.p(), y_top).pressure -
                      c.gas_density * c.gravity * y_top;
    const double ergun = ergun_gradient(eps_mean, U, c) * h;
    std::printf("  U = %.1f m/s: bed %.4f m, mean grid porosity %.4f, dp %.1f Pa, Ergun %.1f Pa "
                "(%+.2f%%)\n",
                U, h, eps_mean, dp, ergun, 100 * (dp / ergun - 1));
    EXPECT_NEAR(dp, ergun, 0.05 * ergun);
  }
}

namespace {

// Two threads for `before` + `after` steps, saved after `before`, against
// one thread from that checkpoint: the same particles, forces and gas.
void expect_restart_and_threads_do_not_matter(const Case& c, int before, int after) {
  const std::string scheme = c.coupling + ", " + c.step_order;
  omp_set_num_threads(2);
  Simulation a(module_parameters(c), bed_test::packed(c));
  for (int k = 0; k < before; ++k) a.step();
  a.save("restart_test.bbck");
  for (int k = 0; k < after; ++k) a.step();
  omp_set_num_threads(1);
  Simulation b(module_parameters(c), bed_test::packed(c));
  b.load("restart_test.bbck");
  for (int k = 0; k < after; ++k) b.step();
  ASSERT_EQ(a.steps(), b.steps());
  const Particles &pa = a.particles(), &pb = b.particles();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.id[i], pb.id[i]);
    ASSERT_EQ(pa.x[i], pb.x[i]) << scheme << " particle " << i;
    ASSERT_EQ(pa.vy[i], pb.vy[i]) << scheme << " particle " << i;
    ASSERT_EQ(pa.fy_ext[i], pb.fy_ext[i]) << scheme << " particle " << i;
  }
  for (std::size_t k = 0; k < a.gas().v().size(); ++k)
    ASSERT_EQ(a.gas().v()[k], b.gas().v()[k]) << scheme << " face " << k;
  for (std::size_t k = 0; k < a.gas().p().size(); ++k)
    ASSERT_EQ(a.gas().p()[k], b.gas().p()[k]) << scheme << " cell " << k;
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace

TEST(Coupling, RestartContinuesBitForBitAndThreadsDoNotMatter) {
  for (const char* scheme : {"decoupled", "coupled"}) {
    Case c = bed_test::half_bed_case();
    c.coupling = scheme;
    c.local_porosity_interval = 3;  // the local porosity is state between sums
    expect_restart_and_threads_do_not_matter(c, 20, 20);
  }
}

// Overlapped steps: the two lanes on two threads, one after the other on
// one; the particles sorted at the start of the CFD step whose substeps
// reach a multiple of the sorting interval (here DEM step 500, in CFD step
// 166 of 3 substeps, after the restart).
TEST(Coupling, OverlappedStepsRestartBitForBitAndThreadsDoNotMatter) {
  for (const char* scheme : {"decoupled", "coupled"}) {
    Case c = bed_test::half_bed_case();
    c.coupling = scheme;
    c.step_order = "overlapped";
    c.local_porosity_interval = 3;
    expect_restart_and_threads_do_not_matter(c, 150, 30);
  }
}

// Discs in every cell of the gas grid, the top row and the right column
// included, crossing no cell line, one or two (the corner inside and
// outside the disc), through every consumer of the disc shares: the grid
// porosity, the coupled scheme's face shares and its gas velocity at the
// particle, the gas interpolation, the probes. The solid area is
// conserved and the coupled exchange balances; under AddressSanitizer
// (scripts/sanitize.sh) any index outside the fields stops the test (a
// share deposited into the row above the grid).
TEST(Coupling, DiscsInEveryCellStayInTheFieldsOfEveryConsumer) {
  const Case c;
  const Grid g(c.grid_nx, c.grid_ny, c.domain_width, c.domain_height);
  const double r = 0.5 * c.particle_diameter;
  Particles p;
  std::vector<double> xs, ys;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double x0 = i * g.dx, y0 = j * g.dy, x1 = x0 + g.dx, y1 = y0 + g.dy;
      const double px[] = {0.5 * (x0 + x1), x0 + 0.5 * r, x1 - 0.8 * r, x0 + 0.5 * r, x1 - 0.3 * r};
      const double py[] = {0.5 * (y0 + y1), 0.5 * (y0 + y1), y1 - 0.8 * r, y0 + 0.5 * r, y1 - 0.3 * r};
      for (int k = 0; k < 5; ++k) {
        xs.push_back(std::clamp(px[k], r, c.domain_width - r));
        ys.push_back(std::clamp(py[k], r, c.domain_height - r));
      }
    }
  p.resize(xs.size());
  p.x = xs;
  p.y = ys;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = 0.1 * std::sin(static_cast<double>(i));
    p.vy[i] = 0.2 * std::cos(static_cast<double>(i));
  }
  for (const char* scheme : {"decoupled", "coupled"}) {
    Case s = c;
    s.coupling = scheme;
    GasSolver gas(g, module_parameters(s).gas);
    gas.set_hydrostatic_pressure();
    const auto made = make_interaction_scheme(g, module_parameters(s).coupling, p.size());
    InteractionScheme& coupling = *made;
    coupling.update_gas_sources(p, gas);
    const GasStepReport rep =
        gas.step({coupling.porosity(), coupling.porosity(), coupling.beta_x(), coupling.beta_y(),
                  coupling.particle_u(), coupling.particle_v(), s.cfd_dt, s.cfd_dt});
    EXPECT_TRUE(rep.converged) << scheme;
    coupling.update_gas_sources(p, gas);
    coupling.update_particle_forces(p, gas, 1);
    double solid = 0.0;
    for (int k = 0; k < g.cell_count(); ++k) solid += coupling.grid_porosity().solid_area()[k];
    EXPECT_NEAR(solid / (p.size() * M_PI * r * r), 1.0, 1e-12) << scheme;
    for (std::size_t i = 0; i < p.size(); ++i)
      ASSERT_TRUE(std::isfinite(p.fx_ext[i] + p.fy_ext[i])) << scheme << " particle " << i;
    const MomentumExchange& e = coupling.exchange();
    if (s.coupling == "coupled") {
      EXPECT_LT(std::abs(e.imbalance_y()), 1e-12 * std::abs(e.particle_drag_y)) << scheme;
    }
    const LineAverage top = line_average(g, coupling.porosity(), gas.p(), s.domain_height - r);
    EXPECT_TRUE(std::isfinite(top.solids_fraction + top.pressure)) << scheme;
  }
}
