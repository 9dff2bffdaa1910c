// The fluidization curve (issue 4): the pressure drop over the bed against
// the inlet velocity U, on the half-width bed (2040 particles, 0.045 m).
// Above minimum fluidization the time-averaged pressure drop of the
// classic coupled scheme must equal the bed's buoyant weight per area,
// N m g (1 - rho_g/rho_p) / (W depth) (momentum conservation: the gas
// carries the bed), within 5%. The decoupled scheme's curve is printed,
// not asserted: its gas source is not the particles' drag, so its plateau
// need not be the weight (the imbalance the classroom shows).
// The U where the curve reaches 95% of the weight is printed next to the
// Wen-Yu estimate of minimum fluidization, 0.51 m/s (issue 4). The inlet
// velocity is stepped up in one run, as in an experiment.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/config/derived.hpp"
#include "solver/measures/probes.hpp"
#include "solver/run/simulation.hpp"
#include "tests/solver/run/test_bed_support.hpp"

using namespace bubblebed;

namespace {

struct CurvePoint {
  double U, dp, dp_std;  // m/s, Pa, Pa
};

// Pressure at the distributor (row 0 extrapolated to y = 0) less the gas
// column's weight rho_g g H: the pressure drop the bed causes.
double bed_pressure_drop(const Simulation& s) {
  const Grid& g = s.grid();
  const CellField& eps = s.coupling().porosity();
  const double p0 = line_average(g, eps, s.gas().p(), 0.5 * g.dy).pressure;
  const double p1 = line_average(g, eps, s.gas().p(), 1.5 * g.dy).pressure;
  const Case& c = s.case_parameters();
  return p0 + 0.5 * (p0 - p1) - c.gas_density * c.gravity * c.domain_height;
}

// As in an experiment: one bed, the inlet velocity stepped up, each step
// given time to settle before the pressure drop is averaged (starting a
// bed from rest at 1.2 m/s throws it up as a slug whose landing trips the
// 10% overlap guard).
std::vector<CurvePoint> fluidization_curve(const char* scheme) {
  std::vector<CurvePoint> curve;
  Case c = bed_test::full_bed_case();
  c.coupling = scheme;
  c.inlet_velocity = 0.2;
  Simulation sim(c, bed_test::packed(c));
  for (double U : {0.2, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0, 1.2}) {
    sim.set_inlet_velocity(U);
    // a fixed bed is steady quickly; a bubbling bed is averaged over 0.8 s
    // (some 3-4 bubble cycles: the mean of a 0.4 s window scattered by 5%)
    // after 0.2 s to adjust
    const bool fixed = U < 0.55;
    const double t_start = sim.time() + (fixed ? 0.05 : 0.2);
    const double t_end = t_start + (fixed ? 0.05 : 0.8);
    double sum = 0.0, sum2 = 0.0;
    long n = 0;
    while (sim.time() < t_end - 1e-12) {
      sim.step();
      if (sim.time() < t_start) continue;
      const double dp = bed_pressure_drop(sim);
      sum += dp;
      sum2 += dp * dp;
      ++n;
    }
    const double mean = sum / n;
    curve.push_back({U, mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean))});
  }
  return curve;
}

double buoyant_weight_per_area(const Case& c) {
  const Derived d = derive(c);
  return c.particle_count * d.mass * c.gravity * (1.0 - c.gas_density / c.particle_density) /
         (c.domain_width * c.domain_depth * c.particle_diameter);
}

// U where dp first reaches `fraction` of the weight, interpolated.
double levelling_velocity(const std::vector<CurvePoint>& curve, double weight, double fraction) {
  for (std::size_t k = 1; k < curve.size(); ++k)
    if (curve[k].dp >= fraction * weight && curve[k - 1].dp < fraction * weight)
      return curve[k - 1].U + (fraction * weight - curve[k - 1].dp) /
                                  (curve[k].dp - curve[k - 1].dp) * (curve[k].U - curve[k - 1].U);
  return NAN;
}

void print_curve(const char* scheme, const std::vector<CurvePoint>& curve, double weight) {
  std::printf("  %s scheme, buoyant weight per area %.1f Pa:\n", scheme, weight);
  for (const CurvePoint& p : curve)
    std::printf("    U = %.2f m/s: dp = %7.1f Pa (std %5.1f) = %.3f of the weight\n", p.U, p.dp,
                p.dp_std, p.dp / weight);
  std::printf("  %s: dp reaches 95%% of the weight at U = %.3f m/s (Wen-Yu estimate 0.51 m/s)\n",
              scheme, levelling_velocity(curve, weight, 0.95));
}

}  // namespace

TEST(Fluidization, CoupledSchemePlateauIsTheBuoyantWeight) {
  const Case c = bed_test::full_bed_case();
  const double weight = buoyant_weight_per_area(c);
  const auto curve = fluidization_curve("coupled");
  print_curve("coupled", curve, weight);
  for (const CurvePoint& p : curve) {
    if (p.U < 0.75) continue;  // the plateau: well above minimum fluidization
    EXPECT_NEAR(p.dp, weight, 0.05 * weight) << "U = " << p.U;
  }
}

TEST(Fluidization, DecoupledSchemeCurveIsReported) {
  const Case c = bed_test::full_bed_case();
  const double weight = buoyant_weight_per_area(c);
  const auto curve = fluidization_curve("decoupled");
  print_curve("decoupled", curve, weight);
  for (const CurvePoint& p : curve) EXPECT_TRUE(std::isfinite(p.dp)) << "U = " << p.U;
}
