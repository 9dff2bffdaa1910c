// The grid porosity and the mean particle velocity per gas cell
// (docs/model.md#the-grid-porosity; eq (11) of the paper).
//
// Each particle's disc (area pi d^2 / 4) is split among the cells it
// overlaps by the exact overlap areas (disc_overlap.hpp); a disc reaching
// past a wall (by its contact overlap) counts wholly in the edge cells, so
// the solid area is conserved. Per cell:
//   eps_2D = 1 - (solid area) / (dx dy)
//   eps_3D = 1 - 2/sqrt(pi sqrt 3) (1 - eps_2D)^1.5, floored at eps_min   (11)
//            (or another transform of kPorosityTransforms, drag_laws.hpp)
//   v_p    = sum_i a_i v_i / sum_i a_i   (a_i: particle i's area in the cell),
//            0 in a cell without particles.
// eps_g of eqs (7)-(10) is eps_3D.
//
// The sphere mode (slab_depth = D > 0, docs/model.md#the-sphere-mode): the
// particles are the spheres' projections on the gas's plane (x, y, vx, vy);
// each sphere's volume is split among the columns it crosses by its exact
// volume over each (sphere_overlap.hpp), and eps = 1 - (solid volume) /
// (dx dy D) is already the slab's porosity: no transform, the floor only.
#pragma once

#include <vector>

#include "solver/coupling/disc_overlap.hpp"
#include "solver/coupling/drag_laws.hpp"
#include "solver/dem/particles.hpp"
#include "solver/gas/grid.hpp"

namespace bubblebed {

class GridPorosity {
 public:
  GridPorosity(const Grid& g, double diameter, double porosity_min,
               PorosityTransform to_3d = &porosity_3d_from_2d, double slab_depth = 0.0);

  void compute(const Particles& p);

  const CellField& porosity() const { return eps_; }            // eps_3D, floored
  const CellField& area_porosity() const { return eps_2d_; }    // eps_2D
  const CellField& particle_u() const { return up_; }           // m/s
  const CellField& particle_v() const { return vp_; }           // m/s
  const CellField& solid_area() const { return solid_; }        // m^2 of discs (m^3 of spheres) per cell
  // The cells and fractions of particle i's disc (sphere) of the last compute().
  const DiscShares& shares(std::size_t i) const { return shares_[i]; }
  const Grid& grid() const { return grid_; }

 private:
  Grid grid_;
  double radius_, porosity_min_, slab_depth_;
  PorosityTransform to_3d_;
  BinAxis ax_, ay_;
  std::vector<DiscShares> shares_;
  CellField solid_, eps_2d_, eps_, up_, vp_;
};

}  // namespace bubblebed
