#include "solver/run/simulation.hpp"

#include <omp.h>

#include <chrono>
#include <exception>
#include <cmath>
#include <sstream>

#include "solver/run/checkpoint.hpp"
#include "solver/run/guards.hpp"
#include "solver/run/inlet_ramp.hpp"

namespace bubblebed {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

Simulation::Simulation(const Case& c, Particles packed)
    : Simulation(c, module_parameters(c), std::move(packed)) {}

Simulation::Simulation(const Case& c, const ModuleParameters& m, Particles packed)
    : case_(c),
      derived_(m.derived),
      grid_(m.grid()),
      particles_(std::move(packed)),
      dem_(m.dem, particles_.size()),
      gas_(grid_, m.gas),
      coupling_(grid_, m.width, m.height, m.coupling, particles_.size()) {
  for (auto* v : particles_.coupling_arrays()) v->assign(particles_.size(), 0.0);
  gas_.set_hydrostatic_pressure();
  // the state at t = 0: the bed's porosity and the forces of the first step
  coupling_.update_gas_sources(particles_, gas_);
  eps_previous_ = coupling_.porosity();
  coupling_.update_particle_forces(particles_, gas_, 0);
}

void Simulation::step() {
  const auto t0 = Clock::now();
  // eqs (12)-(13): the DEM substeps with the gas forces held
  for (int s = 0; s < derived_.dem_substeps; ++s) dem_.step(particles_, derived_.dem_substep);
  const auto t1 = Clock::now();
  // eqs (6)-(8), (11): grid porosity, beta and v_p on the faces
  coupling_.update_gas_sources(particles_, gas_);
  const auto t2 = Clock::now();
  // the inlet of this step's end, t_{n+1} (a ramped start, inlet_ramp_time)
  if (case_.inlet_ramp_time > 0.0)
    gas_.set_inlet_velocity(ramped_inlet_velocity(case_.inlet_velocity, case_.inlet_ramp_time,
                                                  (steps_ + 1) * case_.cfd_dt));
  // eqs (9)-(10): SIMPLER with d eps/dt from the last step's porosity, one
  // thread; beside it (the positions are final) the kernel sum of eqs
  // (1)-(3) on the other thread, joined by this one when the gas is done
  const GasStepInput gas_input{coupling_.porosity(),   eps_previous_,         coupling_.beta_x(),
                               coupling_.beta_y(),     coupling_.particle_u(), coupling_.particle_v(),
                               case_.cfd_dt};
  double gas_seconds = 0.0;
  if (omp_get_max_threads() > 1 && coupling_.prepare_local_porosity(particles_, steps_ + 1)) {
    std::exception_ptr failure;
#pragma omp parallel num_threads(2)
    {
      if (omp_get_thread_num() == 0) {
        try {
          gas_report_ = gas_.step(gas_input);
        } catch (...) {
          failure = std::current_exception();
        }
        gas_seconds = seconds(t2, Clock::now());
      }
      coupling_.local_porosity_work();
    }
    if (failure) std::rethrow_exception(failure);
  } else {
    gas_report_ = gas_.step(gas_input);
    gas_seconds = seconds(t2, Clock::now());
  }
  eps_previous_ = coupling_.porosity();
  const auto t3 = Clock::now();
  ++steps_;
  // eqs (1)-(5), (12): the forces on the particles for the next step
  coupling_.update_particle_forces(particles_, gas_, steps_);
  const auto t4 = Clock::now();
  times_.dem = seconds(t0, t1);
  times_.gas = gas_seconds;
  // the kernel sum's time not hidden behind the gas step
  times_.local_porosity = seconds(t2, t3) - gas_seconds + coupling_.local_porosity_seconds();
  times_.grid_porosity = seconds(t1, t2) + seconds(t3, t4) - coupling_.local_porosity_seconds();
  const std::string failure = guard_failure(case_, particles_, dem_, gas_, gas_report_);
  if (!failure.empty()) fail(failure);
}

void Simulation::fail(const std::string& what) const {
  std::ostringstream msg;
  msg << what << " at t = " << time() << " s (step " << steps_ << ")";
  throw StabilityError(msg.str());
}

// The checkpoint's layout is run/checkpoint.cpp's; the run state besides
// the particles goes through RunState.
void Simulation::save(const std::string& path) const {
  const RunState run{grid_.nx, grid_.ny, steps_, eps_previous_, gas_.state()};
  write_checkpoint(path, case_, particles_, dem_, {time(), dem_.step_count()}, &run);
}

void Simulation::load(const std::string& path) {
  RunState run{grid_.nx, grid_.ny, 0, eps_previous_, gas_.state()};
  read_checkpoint(path, case_, particles_, dem_, &run);
  steps_ = run.steps;
  eps_previous_ = run.eps_previous;
  gas_.restore(run.gas);  // the gas sources are recomputed by the next step from this state
}

}  // namespace bubblebed
