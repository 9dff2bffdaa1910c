// The one map from a Case to what each module is given: the numbers derived
// from it (derive(), once), the parameter structs of the DEM, the gas (with
// its inlet schedule), the coupling, the packing, the measures and the
// guards, and the case a checkpoint keeps. The Case stops here: nothing in
// solver/ past this file, the Simulation included, sees it.
#pragma once

#include "solver/config/case.hpp"
#include "solver/config/derived.hpp"
#include "solver/config/particle_kind.hpp"
#include "solver/config/step_order.hpp"
#include "solver/coupling/interaction_scheme.hpp"
#include "solver/dem/dem.hpp"
#include "solver/gas/gas_parameters.hpp"
#include "solver/gas/grid.hpp"
#include "solver/measures/measure_parameters.hpp"
#include "solver/run/checkpoint.hpp"
#include "solver/run/guards.hpp"
#include "solver/run/packing.hpp"
#include "solver/spheres/sphere_dem.hpp"

namespace bubblebed {

// The bed as the studies of a run see it (the buoyant weight, the grid).
struct BedParameters {
  double width, height;       // m
  double depth;               // d_p, of the 2D bed
  int particle_count;         // -
  double particle_diameter;   // m
  double particle_density;    // kg/m3
  double gravity;             // m/s2
  int grid_nx, grid_ny;       // gas cells
};

struct ModuleParameters {
  Derived derived;               // masses, contact laws and times, the DEM substep
  BedParameters bed;
  double cfd_dt;                 // s, the CFD step
  StepOrder step_order;          // the DEM and the gas: one after the other, or side by side
  DemParameters dem;
  GasParameters gas;             // the inlet schedule included (gas.inlet)
  CouplingParameters coupling;
  PackingParameters packing;
  MeasureParameters measures;
  GuardLimits guards;
  CheckpointCase checkpoint;     // the case's text and fingerprint
  ParticleKind particles;        // discs or spheres
  SphereDemParameters spheres;   // the sphere mode's DEM (docs/model.md#the-sphere-mode)
  Grid grid() const { return Grid(bed.grid_nx, bed.grid_ny, bed.width, bed.height); }
};

// For a validated Case (Case::validate()).
ModuleParameters module_parameters(const Case& c);

// The sphere mode's DEM: the slab W x H x plate_gap, the contact laws of
// derive() (a sphere's mass, as the discs').
SphereDemParameters sphere_dem_parameters(const Case& c);

}  // namespace bubblebed
