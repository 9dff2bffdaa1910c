// The diagnostics columns (run/diagnostics.hpp): one table, the probe's
// columns named after its height. The default case's header is that of
// every diagnostics.csv written before the table existed (the analysis of
// old runs reads it).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "solver/run/diagnostics.hpp"

using namespace bubblebed;

TEST(Diagnostics, ColumnsAreNamedAfterTheProbe) {
  std::string header;
  for (const DiagnosticsColumn& c : diagnostics_columns(0.045))
    header += (header.empty() ? "" : ",") + c.name;
  EXPECT_EQ(header,
            "t_s,solids_fraction_45mm,pressure_45mm_Pa,bed_height_top_m,bed_height_p99_m,"
            "bed_height_profile_m,kinetic_energy_J,max_overlap_dp,gas_mass_residual,"
            "gas_outer_iterations,imbalance_x_N,imbalance_y_N,particle_drag_y_N,gas_drag_y_N,"
            "bubble_area_m2,wall_dem_ms,wall_local_porosity_ms,wall_grid_porosity_ms,wall_gas_ms");
  EXPECT_EQ(diagnostics_column_name("solids_fraction_probe", 0.06), "solids_fraction_60mm");
  EXPECT_EQ(diagnostics_column_name("pressure_probe", 0.0125), "pressure_12.5mm_Pa");
  EXPECT_THROW(diagnostics_column_name("no_such_column", 0.045), std::invalid_argument);
}
