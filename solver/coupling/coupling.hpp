// The particle-gas interaction, two schemes behind one interface
// (MODEL.md sections 3 and 4):
//
// Decoupled (the paper's model, the default):
//  - particles: the drag of eqs (4)-(5) at the LOCAL porosity of eqs (1)-(3)
//    (local_porosity.hpp), with the gas velocity interpolated bilinearly to
//    the particle centre (gas_interpolation.hpp);
//  - gas: the grid porosity of eq (11) (grid_porosity.hpp) and the Gidaspow
//    beta of eqs (7)-(8) on the faces, S_p = beta (u - v_p) of eq (6), with
//    eps_g and v_p interpolated to the faces.
//  The two are not equal; their difference (sum of particle drags minus
//  the integral of S_p) is reported as the momentum imbalance.
//
// Coupled (the classic scheme, option coupling = "coupled"):
//  - particles: eqs (4)-(5) at the grid porosity interpolated to the
//    particle; the gas velocity at the particle is the overlap-area average
//    over the face control volumes of the staggered grid (the same weights
//    as the deposition below);
//  - gas: per face control volume, beta = sum_i w_if K_i / V_f and
//    v_p = sum_i w_if K_i v_i / sum_i w_if K_i, with K_i the particle's drag
//    coefficient (F_i = K_i (u_i - v_i)) and w_if its disc's share of the
//    face volume. Then sum_f V_f beta_f (u_f - v_p,f) = sum_i F_i exactly:
//    the momentum exchange balances to round-off. K_i uses the slip of the
//    previous gas step (so that beta u can be implicit in the gas momentum).
//
// In both, every particle also feels -V grad p (eq 12; this carries the
// buoyancy), and the forces are held over the DEM substeps: fx_ext, fy_ext.
//
// The 2D gas solver works per metre of depth; the bed is `depth` deep
// (MODEL.md section 1: d_p), so a face control volume holds dx dy depth of
// gas and forces on the gas in newtons are beta (u - v) dx dy depth.
#pragma once

#include <string>
#include <vector>

#include "solver/coupling/coupling_scheme.hpp"
#include "solver/coupling/grid_porosity.hpp"
#include "solver/coupling/kernel_precision.hpp"
#include "solver/coupling/kernel_wall_correction.hpp"
#include "solver/coupling/local_porosity.hpp"
#include "solver/dem/particles.hpp"
#include "solver/gas/gas_solver.hpp"

namespace bubblebed {


struct CouplingParameters {
  CouplingScheme scheme = CouplingScheme::Decoupled;
  double diameter;           // m
  double gas_density;        // kg/m^3
  double gas_viscosity;      // Pa s
  double depth;              // m, of the 2D bed
  double porosity_min;       // -
  double smoothing_length;   // m, l of eq (2)
  double lambda;             // -, eq (3)
  int local_porosity_interval = 1;  // CFD steps between kernel sums
  KernelWallCorrection kernel_wall_correction = KernelWallCorrection::mirror;  // the default [issue 11]
  KernelPrecision kernel_precision = KernelPrecision::single_precision;        // [issue 12]
};

// Forces exchanged in the last step, N (x and y).
struct MomentumExchange {
  double particle_drag_x = 0.0, particle_drag_y = 0.0;  // sum_i F_d,i
  double gas_source_x = 0.0, gas_source_y = 0.0;        // integral of S_p
  double imbalance_x() const { return particle_drag_x - gas_source_x; }
  double imbalance_y() const { return particle_drag_y - gas_source_y; }
};

class Coupling {
 public:
  Coupling(const Grid& g, double width, double height, const CouplingParameters& params,
           std::size_t n);

  // Before a gas step: grid porosity, beta and v_p on the faces, from the
  // particles and the current (previous step's) gas velocity.
  void update_gas_sources(const Particles& p, const GasSolver& gas);
  // After a gas step: drag and pressure force on every particle from the
  // new gas state (into p.fx_ext, p.fy_ext, p.drag_x, p.drag_y and, in the
  // decoupled scheme every local_porosity_interval steps, p.local_porosity),
  // and the momentum exchange of the step. `step` counts CFD steps.
  void update_particle_forces(Particles& p, const GasSolver& gas, long step);

  // The local-porosity sum of the coming update_particle_forces(p, gas,
  // step), started early so that it can run beside the gas step: true if
  // due at `step` (decoupled scheme); then call local_porosity_work() from
  // any threads before update_particle_forces().
  bool prepare_local_porosity(const Particles& p, long step);
  void local_porosity_work() { local_porosity_.work(); }

  const CellField& porosity() const { return grid_porosity_.porosity(); }
  const GridPorosity& grid_porosity() const { return grid_porosity_; }
  const XFaceField& beta_x() const { return beta_x_; }
  const YFaceField& beta_y() const { return beta_y_; }
  const XFaceField& particle_u() const { return vp_x_; }
  const YFaceField& particle_v() const { return vp_y_; }
  const MomentumExchange& exchange() const { return exchange_; }
  const CouplingParameters& parameters() const { return params_; }

  // Wall time of the last calls, s.
  double local_porosity_seconds() const { return local_seconds_; }
  double grid_porosity_seconds() const { return grid_seconds_; }

 private:
  void decoupled_face_sources(const GasSolver& gas);
  void coupled_face_sources(const Particles& p, const GasSolver& gas);
  void decoupled_drag(Particles& p, long step);
  void coupled_drag(Particles& p, const GasSolver& gas);
  double gas_source_x(const XFaceField& u) const;
  double gas_source_y(const YFaceField& v) const;

  Grid grid_;
  CouplingParameters params_;
  double volume_;  // m^3, V = pi d^3 / 6
  GridPorosity grid_porosity_;
  LocalPorosity local_porosity_;
  XFaceField beta_x_, vp_x_;
  YFaceField beta_y_, vp_y_;
  CellField gas_uc_, gas_vc_;  // gas velocity at the cell centres, m/s
  // coupled scheme: face control-volume shares and drag coefficients
  BinAxis ux_axis_x_, ux_axis_y_, vy_axis_x_, vy_axis_y_;
  std::vector<DiscShares> ux_shares_, vy_shares_;
  std::vector<double> drag_coefficient_;  // K_i, kg/s
  std::vector<double> particle_porosity_; // grid porosity at the particle, -
  XFaceField sum_k_x_;
  YFaceField sum_k_y_;
  // gas at the particles
  std::vector<double> ug_, vg_, dpdx_, dpdy_;
  MomentumExchange exchange_;
  double local_seconds_ = 0.0, grid_seconds_ = 0.0;
  bool local_prepared_ = false;  // prepare_local_porosity() ran for the coming update
};

}  // namespace bubblebed
