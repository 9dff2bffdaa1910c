// The classic coupled scheme (coupling = "coupled"):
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
#pragma once

#include <vector>

#include "solver/coupling/disc_overlap.hpp"
#include "solver/coupling/interaction_scheme.hpp"

namespace bubblebed {

class CoupledScheme : public InteractionScheme {
 public:
  CoupledScheme(const Grid& g, const CouplingParameters& params, std::size_t n);

 private:
  void face_sources(const Particles& p, const GasSolver& gas) override;
  void particle_drag(Particles& p, const GasSolver& gas, long step) override;

  // the face control volumes as bins: x-faces and y-faces
  BinAxis ux_axis_x_, ux_axis_y_, vy_axis_x_, vy_axis_y_;
  std::vector<DiscShares> ux_shares_, vy_shares_;  // each disc's shares of them
  std::vector<double> particle_porosity_;          // grid porosity at the particle, -
  XFaceField sum_k_x_;                             // sum_i w_if K_i, kg/s
  YFaceField sum_k_y_;
};

}  // namespace bubblebed
