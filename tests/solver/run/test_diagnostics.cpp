// The diagnostics (run/diagnostics.hpp): one column table, the probe's
// columns named after its height; the interval mean keeps a fast signal
// from aliasing into the band of the bubbles, where a point sample folds
// it there.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/run/diagnostics.hpp"

using namespace bubblebed;

TEST(Diagnostics, ColumnsAreNamedAfterTheProbe) {
  std::string header;
  for (const DiagnosticsColumn& c : diagnostics_columns(0.045))
    header += (header.empty() ? "" : ",") + c.name;
  // the first fifteen columns are those of the files written before the
  // table existed (analyze reads old runs by the same names)
  EXPECT_EQ(header.rfind(
                "t_s,solids_fraction_45mm,pressure_45mm_Pa,bed_height_top_m,bed_height_p99_m,"
                "bed_height_profile_m,kinetic_energy_J,max_overlap_dp,gas_mass_residual,"
                "gas_outer_iterations,imbalance_x_N,imbalance_y_N,particle_drag_y_N,"
                "gas_drag_y_N,bubble_area_m2,",
                0),
            0u)
      << header;
  EXPECT_NE(header.find(",bubble_chord_45mm,gas_flux_emulsion_45mm_m_s,"), std::string::npos);
  EXPECT_EQ(diagnostics_column_name("solids_fraction_probe", 0.06), "solids_fraction_60mm");
  EXPECT_EQ(diagnostics_column_name("pressure_probe", 0.0125), "pressure_12.5mm_Pa");
  EXPECT_THROW(diagnostics_column_name("no_such_column", 0.045), std::invalid_argument);
}

// A pressure of 3 Hz (the bubbles) plus 1007 Hz (the gas's fast response)
// seen every CFD step of 5e-5 s, one row per 1 ms: the point samples fold
// 1007 Hz onto 7 Hz with its full amplitude; the interval means (a box
// filter of 1 ms, zero at 1000 Hz) keep |sin(pi 1.007) / (pi 1.007)| =
// 0.70% of it, and the 3 Hz signal unchanged but for the box's gain there
// (0.999985).
TEST(Diagnostics, IntervalMeansDoNotAliasTheFastPressure) {
  const double dt = 5e-5, a = 100.0, b = 100.0;
  const int steps_per_row = 20, rows = 4000;  // 4 s
  IntervalReduction interval(diagnostics_columns(0.045));
  std::vector<double> means, points;
  for (int k = 1; k <= rows * steps_per_row; ++k) {
    const double t = k * dt;
    DiagnosticsRow step;
    step.pressure_probe = a * std::sin(2 * M_PI * 3.0 * t) + b * std::sin(2 * M_PI * 1007.0 * t);
    interval.add(step);
    if (k % steps_per_row == 0) {
      means.push_back(interval.take().pressure_probe);
      points.push_back(step.pressure_probe);
    }
  }
  // amplitude at frequency f of a series sampled every 1 ms, by projection
  const auto amplitude = [](const std::vector<double>& v, double f) {
    double c = 0.0, s = 0.0;
    for (std::size_t n = 0; n < v.size(); ++n) {
      c += v[n] * std::cos(2 * M_PI * f * 1e-3 * (n + 1));
      s += v[n] * std::sin(2 * M_PI * f * 1e-3 * (n + 1));
    }
    return 2.0 * std::hypot(c, s) / v.size();
  };
  const double alias_point = amplitude(points, 7.0), alias_mean = amplitude(means, 7.0);
  const double signal_mean = amplitude(means, 3.0);
  std::printf("  7 Hz alias: point samples %.2f Pa, interval means %.3f Pa (of %.0f Pa at 1007 "
              "Hz); 3 Hz: %.3f Pa (of %.0f)\n",
              alias_point, alias_mean, b, signal_mean, a);
  EXPECT_NEAR(alias_point, b, 0.01 * b);                        // folded whole
  const double box = std::sin(M_PI * 1.007) / (M_PI * 1.007);  // the box's gain at 1007 Hz
  EXPECT_NEAR(alias_mean, std::fabs(box) * b, 1e-3 * b);
  EXPECT_NEAR(signal_mean, a * std::sin(M_PI * 3e-3) / (M_PI * 3e-3), 1e-3 * a);
}

// The largest of the steps for the residual, the mean for the iterations.
TEST(Diagnostics, IntervalReductionsAreMeanAndLargest) {
  IntervalReduction interval(diagnostics_columns(0.045));
  for (double r : {1e-6, 5e-6, 2e-6}) {
    DiagnosticsRow step;
    step.gas_mass_residual = r;
    step.gas_outer_iterations = r > 4e-6 ? 3.0 : 1.0;
    interval.add(step);
  }
  const DiagnosticsRow row = interval.take();
  EXPECT_EQ(row.gas_mass_residual, 5e-6);
  EXPECT_DOUBLE_EQ(row.gas_outer_iterations, 5.0 / 3.0);
  EXPECT_EQ(interval.steps(), 0);
}
