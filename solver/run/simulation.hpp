// The CFD-DEM time loop (MODEL.md sections 2-5), one CFD step of dt_g:
//
//   for each DEM substep: dem.step(particles)     // eqs (12), (13), gas forces held
//   coupling.update_gas_sources(particles, gas)   // eq (11), eps_g, beta (7)-(8), v_p
//   gas.step(eps^n, eps^n-1, beta, v_p)           // eqs (9)-(10), SIMPLER
//   coupling.update_particle_forces(particles)    // eqs (1)-(5) drag, -V grad p
//   guards                                        // NaN, overlap, CFL, domain, SIMPLER
//
// Start: a settled bed (the packing stage) in gas at rest with the
// hydrostatic pressure and the inlet flow switched on at t = 0 (or raised
// linearly over inlet_ramp_time, not the paper's); the particle forces of
// the first step come from that state.
// The whole state between steps (particles, contact histories, gas with its
// time history, the porosity of the last step for d eps/dt, the local
// porosity) is saved by save()/load(), so that a restart continues the run
// bit for bit.
#pragma once

#include <stdexcept>
#include <string>

#include "solver/config/case.hpp"
#include "solver/config/derived.hpp"
#include "solver/coupling/coupling.hpp"
#include "solver/dem/dem.hpp"
#include "solver/dem/particles.hpp"
#include "solver/gas/gas_solver.hpp"
#include "solver/gas/grid.hpp"
#include "solver/run/module_parameters.hpp"

namespace bubblebed {

// A guard stopped the run: names the quantity, the time and the step.
struct StabilityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Wall time of a step by part, s (or a sum of steps).
struct StepTimes {
  double dem = 0.0, local_porosity = 0.0, grid_porosity = 0.0, gas = 0.0;
  StepTimes& operator+=(const StepTimes& o) {
    dem += o.dem;
    local_porosity += o.local_porosity;
    grid_porosity += o.grid_porosity;
    gas += o.gas;
    return *this;
  }
  StepTimes scaled(double f) const {
    return {dem * f, local_porosity * f, grid_porosity * f, gas * f};
  }
  double sum() const { return dem + local_porosity + grid_porosity + gas; }
};

class Simulation {
 public:
  // `packed`: the particles at rest (a packing); m = module_parameters(c).
  Simulation(const Case& c, const ModuleParameters& m, Particles packed);
  Simulation(const Case& c, Particles packed);

  // One CFD step. Throws StabilityError when a guard trips (the state is
  // then that of the failed step: do not save it).
  void step();

  double time() const { return steps_ * case_.cfd_dt; }  // s
  long steps() const { return steps_; }

  const Case& case_parameters() const { return case_; }
  const Grid& grid() const { return grid_; }
  const Particles& particles() const { return particles_; }
  const Dem& dem() const { return dem_; }
  const GasSolver& gas() const { return gas_; }
  const Coupling& coupling() const { return coupling_; }
  const GasStepReport& gas_report() const { return gas_report_; }
  const StepTimes& step_times() const { return times_; }

  // Change the superficial inlet velocity from the next step on [m/s].
  void set_inlet_velocity(double velocity) {
    case_.inlet_velocity = velocity;
    gas_.set_inlet_velocity(velocity);
  }

  // Move particle k by dx [m] in x (the accuracy study's chaos floor: the
  // same run from a state perturbed far below any discretisation error).
  void perturb_position(std::size_t k, double dx) { particles_.x.at(k) += dx; }

  // Checkpoint file of the whole state (atomic), and back. load() throws
  // std::runtime_error on a checkpoint of another case or grid.
  void save(const std::string& path) const;
  void load(const std::string& path);

 private:
  [[noreturn]] void fail(const std::string& what) const;

  Case case_;
  Derived derived_;
  Grid grid_;
  Particles particles_;
  Dem dem_;
  GasSolver gas_;
  Coupling coupling_;
  CellField eps_previous_;  // grid porosity of the last gas step (d eps/dt)
  long steps_ = 0;
  GasStepReport gas_report_;
  StepTimes times_;
};

}  // namespace bubblebed
