// The CFD-DEM time loop (docs/model.md#one-step), one CFD step of dt_g:
//
//   for each DEM substep: dem.step(particles)     // eqs (12), (13), gas forces held
//   coupling.update_gas_sources(particles, gas)   // eq (11), eps_g, beta (7)-(8), v_p
//   gas.step(eps^n, eps^n-1, beta, v_p, t^n)      // eqs (9)-(10), SIMPLER, the inlet at t^n
//   coupling.update_particle_forces(particles)    // eqs (1)-(5) drag, -V grad p
//   guards                                        // NaN, overlap, CFL, domain, SIMPLER
//
// With step_order = "overlapped" (config/step_order.hpp) the substeps and
// the gas step run side by side, the gas with the sources of the particles
// at the step's start: docs/model.md#one-step.
// `coupling` is the interaction scheme of the case (interaction_schemes.hpp).
// Start: a settled bed (the packing stage) in gas at rest with the
// hydrostatic pressure and the inlet flow switched on at t = 0 (or raised
// linearly over inlet_ramp_time, not the paper's: the gas's inlet schedule);
// the particle forces of the first step come from that state. The
// Simulation is given its modules' parameters (run/module_parameters.hpp),
// never the Case.
// The whole state between steps (particles, contact histories, gas with its
// time history, the porosity of the last step for d eps/dt, the local
// porosity) is saved by save()/load(), so that a restart continues the run
// bit for bit.
// The sphere mode (docs/model.md#the-sphere-mode): made from spheres, the
// Simulation steps them by their own DEM and gives the gas, the interaction
// and the measures their projection onto the plane, particles(); the gas's
// forces go back to the spheres (coupling/sphere_projection.hpp). Its steps
// are sequential whatever step_order says.
#pragma once

#include <exception>
#include <memory>
#include <string>

#include "solver/coupling/interaction_scheme.hpp"
#include "solver/dem/dem.hpp"
#include "solver/dem/particles.hpp"
#include "solver/gas/gas_solver.hpp"
#include "solver/gas/grid.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/spheres/sphere_dem.hpp"
#include "solver/spheres/spheres.hpp"

namespace bubblebed {

// A guard stopped the run: names the quantity, the time and the step.
struct StabilityError : RunFailed {
  using RunFailed::RunFailed;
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
  // `packed`: the particles at rest (a packing).
  Simulation(const ModuleParameters& m, Particles packed);
  // `packed`: the spheres at rest between the plates (the sphere mode).
  Simulation(const ModuleParameters& m, Spheres packed);

  // One CFD step. Throws StabilityError when a guard trips (the state is
  // then that of the failed step: do not save it).
  void step();

  double time() const { return steps_ * cfd_dt_; }  // s
  long steps() const { return steps_; }
  double cfd_dt() const { return cfd_dt_; }  // s

  const Grid& grid() const { return grid_; }
  // The discs, or the spheres' projection onto the plane.
  const Particles& particles() const { return particles_; }
  // The spheres of the sphere mode; nullptr for discs.
  const Spheres* spheres() const { return sphere_dem_ ? &spheres_ : nullptr; }
  double kinetic_energy() const;  // J, translation + rotation
  double max_overlap() const;     // m, of pairs and walls
  const Dem& dem() const { return dem_; }
  const GasSolver& gas() const { return gas_; }
  const InteractionScheme& coupling() const { return *coupling_; }
  const GasStepReport& gas_report() const { return gas_report_; }
  const StepTimes& step_times() const { return times_; }

  // Change the inlet's U from the next step on [m/s] (its ramp kept; a
  // jet's background, its slot kept).
  void set_inlet_velocity(double velocity) {
    InletSchedule inlet = gas_.parameters().inlet;
    inlet.velocity = velocity;
    gas_.set_inlet(inlet);
  }

  // Move particle k by dx [m] in x (the accuracy study's chaos floor: the
  // same run from a state perturbed far below any discretisation error).
  void perturb_position(std::size_t k, double dx) { particles_.x.at(k) += dx; }

  // Checkpoint file of the whole state (atomic), and back. load() throws
  // CheckpointError on a checkpoint of another case or grid. The file keeps
  // the case of the module parameters (ModuleParameters::checkpoint).
  void save(const std::string& path) const;
  void load(const std::string& path);

 private:
  [[noreturn]] void fail(const std::string& what) const;
  void start(const ModuleParameters& m);
  void move_particles();  // the DEM substeps of one CFD step
  void update_particle_forces(long step);
  void step_sequential();
  void step_overlapped();
  GasStepInput gas_input() const;
  // What the two lanes of an overlapped step took, s.
  struct OverlappedLanes {
    double seconds[2] = {0.0, 0.0};  // the DEM lane, the gas lane (until the kernel sum)
    double sources_s = 0.0;          // of the gas lane: the grid porosity and the sources
    double region_s = 0.0;           // the copy, the binning, the lanes and the kernel sum
    bool beside = false;             // the lanes ran on two threads
    std::exception_ptr failure[2];
  };
  void set_overlapped_times(const OverlappedLanes& lanes, double sort_s, double forces_s);

  double cfd_dt_;       // s
  StepOrder step_order_;
  int dem_substeps_;    // per CFD step
  double dem_substep_;  // s
  GuardLimits guards_;
  CheckpointCase checkpoint_;
  Grid grid_;
  Spheres spheres_;                         // the sphere mode's, else empty
  std::unique_ptr<SphereDem> sphere_dem_;  // the sphere mode's, else null
  Particles particles_;
  Dem dem_;
  GasSolver gas_;
  std::unique_ptr<InteractionScheme> coupling_;
  // overlapped steps: x, y, vx, vy at the step's start (the other arrays
  // empty), what the gas lane and the kernel sum read
  Particles at_start_;
  CellField eps_previous_;  // grid porosity of the last gas step (d eps/dt)
  long steps_ = 0;
  GasStepReport gas_report_;
  StepTimes times_;
};

}  // namespace bubblebed
