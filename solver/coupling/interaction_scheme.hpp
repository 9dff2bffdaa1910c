// The particle-gas interaction: one interface, a class per scheme
// (decoupled_scheme.hpp, coupled_scheme.hpp), chosen by name from the table
// of interaction_schemes.hpp. What every scheme shares is here: the grid
// porosity of eq (11) (grid_porosity.hpp), the beta and v_p of eq (6) on
// the faces that the gas step takes, the gas velocity and pressure gradient
// interpolated to the particles, the forces of eq (12) and the momentum
// exchange of the step. A scheme supplies two things: the face sources
// (beta, v_p) and the drag on each particle.
//
// Every particle feels -V grad p (eq 12; this carries the buoyancy) besides
// its drag, and the forces are held over the DEM substeps: fx_ext, fy_ext.
//
// The 2D gas solver works per metre of depth; the bed is `depth` deep (one
// d_p by default), so a face control volume holds dx dy depth of gas and
// forces on the gas in newtons are beta (u - v) dx dy depth.
#pragma once

#include <string>
#include <vector>

#include "solver/coupling/drag_laws.hpp"
#include "solver/coupling/grid_porosity.hpp"
#include "solver/coupling/kernel_precision.hpp"
#include "solver/coupling/kernel_wall_correction.hpp"
#include "solver/dem/particles.hpp"
#include "solver/gas/gas_solver.hpp"

namespace bubblebed {

struct CouplingParameters {
  std::string scheme = "decoupled";  // a name of kInteractionSchemes
  double diameter;           // m
  double gas_density;        // kg/m^3
  double gas_viscosity;      // Pa s
  double depth;              // m, of the 2D bed
  double porosity_min;       // -
  double smoothing_length;   // m, l of eq (2)
  double lambda;             // -, eq (3)
  int local_porosity_interval = 1;  // CFD steps between kernel sums
  // images across the walls: a wall layer of the bulk's packing keeps the
  // bulk's porosity (the paper is silent)
  KernelWallCorrection kernel_wall_correction = KernelWallCorrection::mirror;
  // the kernel sum in float: twice as fast, eps_i within about 1e-6
  KernelPrecision kernel_precision = KernelPrecision::single_precision;
  // the laws: the paper's by default (drag_laws.hpp)
  GridDragLaw grid_drag = &gidaspow_beta;  // the decoupled scheme's face beta
  ParticleDragLaw particle_drag = ParticleDragLaw::paper;
  PorosityTransform porosity_transform = &porosity_3d_from_2d;
  // The sphere mode's plate gap D, m; 0 = the discs. With D > 0 the grid
  // porosity is the spheres' volume in cells dx dy D and the kernel spreads
  // each sphere's volume over D (docs/model.md#the-sphere-mode); `depth`
  // is then D too.
  double slab_depth = 0.0;
};

// Forces exchanged in the last step, N (x and y).
struct MomentumExchange {
  double particle_drag_x = 0.0, particle_drag_y = 0.0;  // sum_i F_d,i
  double gas_source_x = 0.0, gas_source_y = 0.0;        // integral of S_p
  double imbalance_x() const { return particle_drag_x - gas_source_x; }
  double imbalance_y() const { return particle_drag_y - gas_source_y; }
};

class InteractionScheme {
 public:
  virtual ~InteractionScheme() = default;
  InteractionScheme(const InteractionScheme&) = delete;
  InteractionScheme& operator=(const InteractionScheme&) = delete;

  // Before a gas step: grid porosity, beta and v_p on the faces, from the
  // particles and the current (previous step's) gas velocity.
  void update_gas_sources(const Particles& p, const GasSolver& gas);
  // After a gas step: drag and pressure force on every particle from the
  // new gas state (into p.fx_ext, p.fy_ext, p.drag_x, p.drag_y and the
  // porosity the drag saw, p.local_porosity), and the momentum exchange of
  // the step. `step` counts CFD steps.
  void update_particle_forces(Particles& p, const GasSolver& gas, long step);

  // The part of the coming update_particle_forces(p, gas, step) that can
  // run beside the gas step, the kernel sum of the positions of p (copied:
  // p may change after): true if the scheme has one due at `step`; then
  // call local_porosity_work() from any threads before
  // update_particle_forces().
  virtual bool prepare_local_porosity(const Particles& p, long step);
  virtual void local_porosity_work();

  const CellField& porosity() const { return grid_porosity_.porosity(); }
  const GridPorosity& grid_porosity() const { return grid_porosity_; }
  const XFaceField& beta_x() const { return beta_x_; }
  const YFaceField& beta_y() const { return beta_y_; }
  const XFaceField& particle_u() const { return vp_x_; }
  const YFaceField& particle_v() const { return vp_y_; }
  const MomentumExchange& exchange() const { return exchange_; }
  // K_i of the last update_particle_forces, the drag over the slip of each
  // particle, F_d,i = K_i (u - v_i) [kg/s]: the sphere mode's drag across
  // the gap, where the gas is at rest, is -K_i w_i.
  const std::vector<double>& drag_coefficients() const { return drag_coefficient_; }
  const CouplingParameters& parameters() const { return params_; }

  // Wall time of the last calls, s.
  double local_porosity_seconds() const { return local_seconds_; }
  double grid_porosity_seconds() const { return grid_seconds_; }

 protected:
  InteractionScheme(const Grid& g, const CouplingParameters& params, std::size_t n);

  // The scheme's beta_x_, vp_x_, beta_y_, vp_y_ from grid_porosity_ (just
  // computed) and the gas.
  virtual void face_sources(const Particles& p, const GasSolver& gas) = 0;
  // The drag on each particle (p.drag_x, p.drag_y, p.local_porosity and
  // drag_coefficient_) with the gas at the particles in ug_, vg_; sets
  // local_seconds_.
  virtual void particle_drag(Particles& p, const GasSolver& gas, long step) = 0;

  Grid grid_;
  CouplingParameters params_;
  GridPorosity grid_porosity_;
  XFaceField beta_x_, vp_x_;
  YFaceField beta_y_, vp_y_;
  std::vector<double> ug_, vg_, dpdx_, dpdy_;  // gas at the particles: m/s, Pa/m
  std::vector<double> drag_coefficient_;       // K_i, kg/s
  double local_seconds_ = 0.0;

 private:
  double gas_source_x(const XFaceField& u) const;
  double gas_source_y(const YFaceField& v) const;

  double volume_;  // m^3, V = pi d^3 / 6
  MomentumExchange exchange_;
  double grid_seconds_ = 0.0;
};

}  // namespace bubblebed
