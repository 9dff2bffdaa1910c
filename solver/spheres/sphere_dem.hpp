// One DEM step of the sphere mode's particles in the slab between the
// plates (docs/model.md#the-sphere-mode): dem/dem.hpp's scheme with six
// degrees of freedom per particle and six walls.
//
// Integrator: velocity Verlet (kick-drift-kick), the contact forces from the
// half-step velocities, as LAMMPS fix nve/sphere with a granular pair style:
//   v += dt/2 F/m;  x += dt v;  F = contacts(x, v, omega) + walls + m g + F_ext;
//   v += dt/2 F/m   (omega likewise with the torque and I = m d^2 / 10)
// Contacts: the linear spring-dashpot of laws/contact_law.hpp along the
// normal, the tangential spring of laws/tangential_spring_3d.hpp, and the
// rolling torque of laws/rolling_resistance.hpp (an option). The front and
// back plates are walls like the others, with the walls' friction.
//
// Threads: each pair's force is computed once into per-pair storage and
// gathered per sphere in a fixed order: the same result for any thread
// count.
#pragma once

#include <cstddef>
#include <vector>

#include "solver/laws/contact_law.hpp"
#include "solver/spheres/cell_grid.hpp"
#include "solver/spheres/slab.hpp"
#include "solver/spheres/sphere_neighbour_list.hpp"
#include "solver/spheres/spheres.hpp"

namespace bubblebed {

struct SphereDemParameters {
  double diameter;  // m, d_p
  double mass;      // kg
  double inertia;   // kg m2
  double gravity;   // m/s2, acting in -y
  SlabGeometry box;
  double skin;                    // m, Verlet skin
  SpringDashpot pair;             // sphere-sphere contacts (m_eff = m / 2)
  SpringDashpot wall;             // sphere-wall contacts (m_eff = m)
  double rolling_friction = 0.0;  // -, mu_r of pairs and walls
};

class SphereDem {
 public:
  SphereDem(const SphereDemParameters& p, std::size_t n);

  void step(Spheres& s, double dt);
  void invalidate_neighbours() { need_build_ = true; }

  // Steps taken; the spheres are stored in cell order from every multiple
  // of kSortInterval steps on (`id` keeps identity).
  long step_count() const { return step_count_; }
  void set_step_count(long s) { step_count_ = s; }
  static constexpr long kSortInterval = 500;
  // Room reserved per sphere for listed pairs (6 in a close packing).
  static constexpr std::size_t kPairsPerSphere = 12;

  double radius() const { return radius_; }
  const SphereNeighbourList& neighbours() const { return list_; }
  // For a checkpoint's reader: the list built from the loaded spheres, their
  // pairs' histories set.
  SphereNeighbourList& neighbours() { return list_; }

  // Diagnostics, on demand.
  double kinetic_energy(const Spheres& s) const;    // J, translation + rotation
  double potential_energy(const Spheres& s) const;  // J, gravity + springs
  double max_overlap(const Spheres& s) const;       // m, pairs and walls

 private:
  void kick_drift(Spheres& s, double dt);
  void compute_pair_forces(const Spheres& s, double dt);
  void gather_and_kick(Spheres& s, double dt);
  bool needs_rebuild(const Spheres& s) const;
  void sort_spheres(Spheres& s);
  bool rolling() const { return rolling_friction_ > 0.0; }

  double radius_, diameter_, mass_, inertia_, gravity_, rolling_friction_;
  SlabGeometry box_;
  SpringDashpot pair_, wall_;
  SphereNeighbourList list_;
  CellGrid sort_cells_;
  bool need_build_ = true;
  double max_disp2_ = 0.0;
  long step_count_ = 0;
  // Per pair, side by side (one cache line for the gather's scattered
  // reads): the force on the first sphere (3), the torque r n x F_t on both
  // (3), and with rolling resistance the rolling torque on the first (3).
  std::vector<double> pair_out_;
  int out_stride() const { return rolling() ? 9 : 6; }
  struct PairHistory {
    int i, j;
    double xi[3];
  };
  std::vector<PairHistory> saved_history_;
  std::vector<int> order_, inverse_, iscratch_;
  std::vector<double> scratch_;
};

}  // namespace bubblebed
