// One DEM step of the particles in the 2D bed (docs/model.md#the-particles-dem; eqs (12)
// and (13) of the paper, without the gas terms, which arrive through the
// external force fx_ext, fy_ext held over the substeps).
//
// Integrator: velocity Verlet (kick-drift-kick), symplectic and second
// order for the conservative part. The contact forces use the half-step
// velocity, as LAMMPS fix nve/sphere with gran/hooke/history.
//   v += dt/2 F/m;  x += dt v;  F = contacts(x, v) + walls + m g + F_ext;
//   v += dt/2 F/m                 (omega likewise with the torque and I)
//
// Threads: pair forces are computed once per pair into per-pair storage
// and gathered per particle in a fixed order, so the result is bit-for-bit
// the same for any thread count.
#pragma once

#include <cstddef>
#include <vector>

#include "solver/dem/neighbour_list.hpp"
#include "solver/dem/particles.hpp"
#include "solver/dem/walls.hpp"
#include "solver/laws/contact_law.hpp"

namespace bubblebed {

// What the DEM is given (run/module_parameters.hpp maps a Case to it).
struct DemParameters {
  double diameter;       // m, d_p (monodisperse)
  double mass;           // kg
  double inertia;        // kg m2
  double gravity;        // m/s2, acting in -y
  DemGeometry box;
  double skin;           // m, Verlet skin
  SpringDashpot pair;    // particle-particle contacts (m_eff = m / 2)
  SpringDashpot wall;    // particle-wall contacts (m_eff = m)
  // The mechanisms a one-layer model of a pseudo-2D bed lacks, off (0) in
  // the paper's model: rolling resistance (laws/rolling_resistance.hpp) and
  // the plates' friction (laws/plate_friction.hpp, c = mu_w K d_p / D).
  double rolling_friction = 0.0;   // -, mu_r of pairs and walls
  double plate_friction = 0.0;     // -, c
};

class Dem {
 public:
  // n: the particles to reserve room for.
  Dem(const DemParameters& p, std::size_t n);

  // Advance by one step of dt (s). Rebuilds the neighbour list if needed.
  void step(Particles& p, double dt);
  // Force the next step to rebuild (after positions were changed by hand).
  void invalidate_neighbours() { need_build_ = true; }
  // The sorting (below) by the caller from now on: step() sorts no more,
  // and sort_if_due(p, m) sorts before the next m steps when one of them
  // is at a multiple of kSortInterval, so that the storage order holds
  // over them (what was computed from a copy of the particles before the
  // steps is applied to them by index after).
  void sort_by_caller() { sort_in_step_ = false; }
  void sort_if_due(Particles& p, int steps);

  // Steps taken; the particles are sorted by cell (storage order changes,
  // `id` keeps identity) at every multiple of kSortInterval steps (or just
  // before it: sort_if_due), so a run restarted from a checkpoint with its
  // step count sorts at the same steps.
  long step_count() const { return step_count_; }
  void set_step_count(long s) { step_count_ = s; }
  static constexpr long kSortInterval = 500;
  // Room reserved per particle for listed pairs (j > i within d + skin: 3 in
  // a hexagonal packing); more is allowed, at the cost of an allocation.
  static constexpr std::size_t kPairsPerParticle = 8;

  double radius() const { return radius_; }
  double diameter() const { return diameter_; }
  double mass() const { return mass_; }
  double inertia() const { return inertia_; }
  const SpringDashpot& pair_law() const { return pair_; }
  const SpringDashpot& wall_law() const { return wall_; }
  NeighbourList& neighbours() { return list_; }
  const NeighbourList& neighbours() const { return list_; }

  // Diagnostics, computed on demand (not in the step).
  double kinetic_energy(const Particles& p) const;   // J, translation + rotation
  double potential_energy(const Particles& p) const; // J, gravity + springs (normal and tangential)
  double max_overlap(const Particles& p) const;      // m, pairs and walls
  // Contacts touching particle i (pairs and walls), into out[i].
  void contacts_per_particle(const Particles& p, std::vector<int>& out) const;

 private:
  void compute_contact_forces(Particles& p, double dt);
  void kick_drift(Particles& p, double dt);
  void gather_and_kick(Particles& p, double dt);
  bool needs_rebuild(const Particles& p) const;
  // The pseudo-2D mechanisms are on (rolling resistance or plate friction).
  bool resistance() const { return rolling_friction_ > 0.0 || plate_friction_ > 0.0; }
  void sort_particles(Particles& p);

  double radius_, diameter_, mass_, inertia_, gravity_;
  double rolling_friction_, plate_friction_;
  DemGeometry box_;
  SpringDashpot pair_, wall_;
  NeighbourList list_;
  bool need_build_ = true;
  bool sort_in_step_ = true;
  std::vector<double> pfx_, pfy_, pft_;   // per-pair force on the first particle, F_t
  std::vector<double> pfn_, prt_;         // per pair: F_n > 0, rolling torque (if on)
  double max_disp2_ = 0.0;
  long step_count_ = 0;
  CellList sort_cells_;
  struct PairHistory { int i, j; double xi; };
  std::vector<PairHistory> saved_history_;
  std::vector<int> order_, inverse_, iscratch_;
  std::vector<double> scratch_;
};

}  // namespace bubblebed
