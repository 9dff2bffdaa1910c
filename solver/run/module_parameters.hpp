// The one map from a Case to what each module is given: the numbers derived
// from it (derive(), once) and the parameter structs of the DEM, the gas,
// the coupling and the packing. Below run/ no module includes the Case.
#pragma once

#include "solver/config/case.hpp"
#include "solver/config/derived.hpp"
#include "solver/coupling/coupling.hpp"
#include "solver/dem/dem.hpp"
#include "solver/gas/gas_parameters.hpp"
#include "solver/gas/grid.hpp"
#include "solver/run/packing.hpp"

namespace bubblebed {

struct ModuleParameters {
  Derived derived;               // masses, contact laws and times, the DEM substep
  DemParameters dem;
  GasParameters gas;
  CouplingParameters coupling;
  PackingParameters packing;
  int grid_nx, grid_ny;          // gas cells
  double width, height;          // m, the bed
  Grid grid() const { return Grid(grid_nx, grid_ny, width, height); }
};

// For a validated Case (Case::validate()).
ModuleParameters module_parameters(const Case& c);

}  // namespace bubblebed
