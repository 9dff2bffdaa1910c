#include "solver/run/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

#include "solver/coupling/interaction_schemes.hpp"
#include "solver/coupling/sphere_projection.hpp"
#include "solver/run/checkpoint.hpp"
#include "solver/run/fluidization_curve.hpp"
#include "solver/run/guards.hpp"
#include "solver/util/stopwatch.hpp"

namespace bubblebed {

Simulation::Simulation(const ModuleParameters& m, Particles packed)
    : cfd_dt_(m.cfd_dt),
      step_order_(m.step_order),
      dem_substeps_(m.derived.dem_substeps),
      dem_substep_(m.derived.dem_substep),
      guards_(m.guards),
      checkpoint_(m.checkpoint),
      grid_(m.grid()),
      particles_(std::move(packed)),
      dem_(m.dem, particles_.size()),
      gas_(grid_, m.gas),
      coupling_(make_interaction_scheme(grid_, m.coupling, particles_.size())) {
  start(m);
}

namespace {
// The coupling of the spheres between plates D apart: cells dx dy D.
CouplingParameters in_slab(CouplingParameters p, double plate_gap) {
  p.slab_depth = p.depth = plate_gap;
  return p;
}
}  // namespace

Simulation::Simulation(const ModuleParameters& m, Spheres packed)
    : cfd_dt_(m.cfd_dt),
      step_order_(StepOrder::sequential),
      dem_substeps_(m.derived.dem_substeps),
      dem_substep_(m.derived.dem_substep),
      guards_(m.guards),
      checkpoint_(m.checkpoint),
      grid_(m.grid()),
      spheres_(std::move(packed)),
      sphere_dem_(std::make_unique<SphereDem>(m.spheres, spheres_.size())),
      dem_(m.dem, 0),
      gas_(grid_, m.gas),
      coupling_(make_interaction_scheme(grid_, in_slab(m.coupling, m.spheres.box.depth),
                                        spheres_.size())) {
  project_onto_plane(spheres_, particles_);
  start(m);
}

// The gas at rest over the bed, the forces of the first step.
void Simulation::start(const ModuleParameters& m) {
  for (auto* v : particles_.coupling_arrays()) v->assign(particles_.size(), 0.0);
  gas_.set_hydrostatic_pressure();
  // a plenum starts settled under the bed: its weight and the plate's drop
  if (m.gas.plenum_length > 0.0)
    gas_.set_plenum_pressure(gas_.distributor_pressure() + buoyant_weight_per_area(m) +
                             m.gas.distributor_resistance * m.gas.inlet.at(0.0));
  // the state at t = 0: the bed's porosity and the forces of the first step
  coupling_->update_gas_sources(particles_, gas_);
  eps_previous_ = coupling_->porosity();
  update_particle_forces(0);
  if (step_order_ == StepOrder::overlapped) {
    dem_.sort_by_caller();
    for (auto* v : {&at_start_.x, &at_start_.y, &at_start_.vx, &at_start_.vy})
      v->reserve(particles_.size());
  }
}

void Simulation::move_particles() {
  if (!sphere_dem_) {
    for (int s = 0; s < dem_substeps_; ++s) dem_.step(particles_, dem_substep_);
    return;
  }
  for (int s = 0; s < dem_substeps_; ++s) sphere_dem_->step(spheres_, dem_substep_);
  project_onto_plane(spheres_, particles_);
}

// Eqs (1)-(5), (12): the gas's forces on the particles for the next step
// (`step` counts CFD steps), to the spheres too in the sphere mode.
void Simulation::update_particle_forces(long step) {
  coupling_->update_particle_forces(particles_, gas_, step);
  if (sphere_dem_) take_gas_forces(particles_, coupling_->drag_coefficients(), spheres_);
}

double Simulation::kinetic_energy() const {
  return sphere_dem_ ? sphere_dem_->kinetic_energy(spheres_) : dem_.kinetic_energy(particles_);
}

double Simulation::max_overlap() const {
  return sphere_dem_ ? sphere_dem_->max_overlap(spheres_) : dem_.max_overlap(particles_);
}

void Simulation::step() {
  if (step_order_ == StepOrder::overlapped) {
    step_overlapped();
  } else {
    step_sequential();
  }
  eps_previous_ = coupling_->porosity();
  ++steps_;
  const std::string failure = guard_failure(guards_, particles_, max_overlap(), gas_, gas_report_);
  if (!failure.empty()) fail(failure);
}

// The gas step's input: the sources just computed, d eps/dt from the last
// step's porosity, the inlet of this step's end, t_{n+1}.
GasStepInput Simulation::gas_input() const {
  return {coupling_->porosity(),   eps_previous_,           coupling_->beta_x(),
          coupling_->beta_y(),     coupling_->particle_u(), coupling_->particle_v(),
          cfd_dt_,                 (steps_ + 1) * cfd_dt_};
}

void Simulation::step_sequential() {
  Stopwatch clock;
  // eqs (12)-(13): the DEM substeps with the gas forces held
  move_particles();
  const double dem_seconds = clock.lap();
  // eqs (6)-(8), (11): grid porosity, beta and v_p on the faces
  coupling_->update_gas_sources(particles_, gas_);
  const double sources_seconds = clock.lap();
  // eqs (9)-(10): SIMPLER, one thread; beside it (the positions are final)
  // the kernel sum of eqs (1)-(3) on the other thread, joined by this one
  // when the gas is done
  double gas_seconds = 0.0;
  if (omp_get_max_threads() > 1 && coupling_->prepare_local_porosity(particles_, steps_ + 1)) {
    std::exception_ptr failure;
#pragma omp parallel num_threads(2)
    {
      if (omp_get_thread_num() == 0) {
        try {
          gas_report_ = gas_.step(gas_input());
        } catch (...) {
          failure = std::current_exception();
        }
        gas_seconds = clock.seconds();
      }
      coupling_->local_porosity_work();
    }
    if (failure) std::rethrow_exception(failure);
  } else {
    gas_report_ = gas_.step(gas_input());
    gas_seconds = clock.seconds();
  }
  const double gas_phase_seconds = clock.lap();
  // eqs (1)-(5), (12): the forces on the particles for the next step
  update_particle_forces(steps_ + 1);
  const double forces_seconds = clock.seconds();
  times_.dem = dem_seconds;
  times_.gas = gas_seconds;
  // the kernel sum's time not hidden behind the gas step
  times_.local_porosity = gas_phase_seconds - gas_seconds + coupling_->local_porosity_seconds();
  times_.grid_porosity = sources_seconds + forces_seconds - coupling_->local_porosity_seconds();
}

// Two lanes, one per thread (one after the other on one thread, with the
// same result): the DEM substeps move the particles while the gas steps
// with the sources of the particles at the step's start (a copy), then
// both lanes share the kernel sum of those positions. The drag of the
// next step is that of the moved particles in the new gas, at the local
// porosity of the step's start.
void Simulation::step_overlapped() {
  Stopwatch clock;
  // sorted before the copy: what is computed from the copy is applied to
  // the particles by index after the lanes
  dem_.sort_if_due(particles_, dem_substeps_);
  const double sort_s = clock.lap();
  at_start_.x = particles_.x;
  at_start_.y = particles_.y;
  at_start_.vx = particles_.vx;
  at_start_.vy = particles_.vy;
  const bool kernel_sum = coupling_->prepare_local_porosity(at_start_, steps_ + 1);
  OverlappedLanes lanes;
  const auto lane = [&](int which) {
    const Stopwatch lane_clock;
    try {
      if (which == 0) {
        for (int s = 0; s < dem_substeps_; ++s) dem_.step(particles_, dem_substep_);
      } else {
        coupling_->update_gas_sources(at_start_, gas_);
        lanes.sources_s = lane_clock.seconds();
        gas_report_ = gas_.step(gas_input());
      }
      lanes.seconds[which] = lane_clock.seconds();
      if (kernel_sum) coupling_->local_porosity_work();
    } catch (...) {
      lanes.failure[which] = std::current_exception();
    }
  };
  if (omp_get_max_threads() > 1) {
#pragma omp parallel num_threads(2)
    {
      // a team of one (OMP_THREAD_LIMIT, OMP_DYNAMIC) runs both lanes
      if (omp_get_num_threads() == 1) {
        lane(0);
        lane(1);
      } else {
        lane(omp_get_thread_num());
        if (omp_get_thread_num() == 0) lanes.beside = true;
      }
    }
  } else {
    lane(0);
    lane(1);
  }
  for (const std::exception_ptr& f : lanes.failure)
    if (f) std::rethrow_exception(f);
  lanes.region_s = clock.lap();
  coupling_->update_particle_forces(particles_, gas_, steps_ + 1);
  set_overlapped_times(lanes, sort_s, clock.seconds());
}

// The split of an overlapped step into what each part added to its wall
// time: the DEM lane in full, with the sort before it; of the gas lane
// (sources, then the gas step) only what outlasted the DEM lane when it
// ran beside it, shared in proportion; the kernel sum's rest after the
// lanes (the copy and the binning before them included); the forces.
void Simulation::set_overlapped_times(const OverlappedLanes& lanes, double sort_s,
                                      double forces_s) {
  const double dem = lanes.seconds[0], gas_lane = lanes.seconds[1];
  const double shown = lanes.beside ? std::max(gas_lane - dem, 0.0) : gas_lane;
  const double share = gas_lane > 0.0 ? shown / gas_lane : 0.0;
  const double finish = coupling_->local_porosity_seconds();
  times_.dem = sort_s + dem;
  times_.gas = share * (gas_lane - lanes.sources_s);
  times_.local_porosity = lanes.region_s - dem - shown + finish;
  times_.grid_porosity = share * lanes.sources_s + forces_s - finish;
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
  if (sphere_dem_)
    write_checkpoint(path, checkpoint_, spheres_, *sphere_dem_,
                     {time(), sphere_dem_->step_count()}, &run, particles_);
  else
    write_checkpoint(path, checkpoint_, particles_, dem_, {time(), dem_.step_count()}, &run);
}

void Simulation::load(const std::string& path) {
  RunState run{grid_.nx, grid_.ny, 0, eps_previous_, gas_.state()};
  if (sphere_dem_) {
    read_checkpoint(path, checkpoint_, spheres_, *sphere_dem_, &run, particles_);
    project_onto_plane(spheres_, particles_);
  } else {
    read_checkpoint(path, checkpoint_, particles_, dem_, &run);
  }
  steps_ = run.steps;
  eps_previous_ = run.eps_previous;
  gas_.restore(run.gas);  // the gas sources are recomputed by the next step from this state
}

}  // namespace bubblebed
