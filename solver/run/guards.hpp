// The numerical-stability guards of a run, checked after every CFD step:
// SIMPLER not converged, a non-finite gas velocity or pressure, a gas CFL
// number above 1, a non-finite particle velocity or gas force, a particle
// outside the domain, an overlap above kMaxOverlapFraction of d_p. The
// run then stops (Simulation::step() throws StabilityError with the time
// and the step) and keeps its last checkpoint.
#pragma once

#include <string>

#include "solver/dem/particles.hpp"
#include "solver/gas/gas_solver.hpp"

namespace bubblebed {

// Largest overlap a guard allows, in d_p.
constexpr double kMaxOverlapFraction = 0.1;

// What the guards check against, and what their messages need for a remedy.
struct GuardLimits {
  double cfd_dt;              // s, for the CFL number
  double width, height;       // m, the domain
  double particle_diameter;   // m, the overlap's unit
  double mass_tolerance;      // -, SIMPLER's (said when it did not converge)
  double spring_stiffness;    // N/m, k_n (the overlap's remedy)
  double contact_time;        // s, the shorter of pair and wall (the remedy's dem_dt)
};

// What tripped, naming the quantity and where ("" if nothing did; no
// allocation then). max_overlap: the largest overlap of pairs and walls, m.
std::string guard_failure(const GuardLimits& limits, const Particles& p, double max_overlap,
                          const GasSolver& gas, const GasStepReport& report);

}  // namespace bubblebed
