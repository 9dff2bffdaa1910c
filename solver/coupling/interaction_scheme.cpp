// The interaction's shared parts (interaction_scheme.hpp): set-up, the two
// calls of a step, the momentum exchange.
#include "solver/coupling/interaction_scheme.hpp"

#include <cmath>

#include "solver/coupling/gas_interpolation.hpp"
#include "solver/util/parallel_for.hpp"
#include "solver/util/stopwatch.hpp"

namespace bubblebed {

InteractionScheme::InteractionScheme(const Grid& g, const CouplingParameters& params,
                                     std::size_t n)
    : grid_(g),
      params_(params),
      grid_porosity_(g, params.diameter, params.porosity_min, params.porosity_transform,
                     params.slab_depth),
      beta_x_(g),
      vp_x_(g),
      beta_y_(g),
      vp_y_(g),
      volume_(M_PI / 6.0 * params.diameter * params.diameter * params.diameter) {
  for (auto* v : {&ug_, &vg_, &dpdx_, &dpdy_, &drag_coefficient_}) v->reserve(n);
}

bool InteractionScheme::prepare_local_porosity(const Particles&, long) { return false; }

void InteractionScheme::local_porosity_work() {}

void InteractionScheme::update_gas_sources(const Particles& p, const GasSolver& gas) {
  const Stopwatch clock;
  grid_porosity_.compute(p);
  face_sources(p, gas);
  grid_seconds_ = clock.seconds();
}

void InteractionScheme::update_particle_forces(Particles& p, const GasSolver& gas, long step) {
  const std::size_t n = p.size();
  for (auto* v : {&ug_, &vg_, &dpdx_, &dpdy_}) v->resize(n);
  parallel_for(static_cast<long>(n), [&](long b, long e) {
    interpolate_gas(grid_, gas.u(), gas.v(), gas.p(), p.x.data() + b, p.y.data() + b, e - b,
                    {ug_.data() + b, vg_.data() + b, dpdx_.data() + b, dpdy_.data() + b});
  }, kHeavyItems);
  particle_drag(p, gas, step);
  // eq (12): drag and -V grad p, held over the DEM substeps
  // (the sums in locals: in the members, every store waited for the last)
  double drag_x = 0.0, drag_y = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    p.fx_ext[i] = p.drag_x[i] - volume_ * dpdx_[i];
    p.fy_ext[i] = p.drag_y[i] - volume_ * dpdy_[i];
    drag_x += p.drag_x[i];
    drag_y += p.drag_y[i];
  }
  exchange_.particle_drag_x = drag_x;
  exchange_.particle_drag_y = drag_y;
  exchange_.gas_source_x = gas_source_x(gas.u());
  exchange_.gas_source_y = gas_source_y(gas.v());
}

// Integral of S_p = beta (u - v_p) over the face control volumes, N.
double InteractionScheme::gas_source_x(const XFaceField& u) const {
  double sum = 0.0;
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 1; i < grid_.nx; ++i) {
      const int f = u.index(i, j);
      sum += beta_x_[f] * (u[f] - vp_x_[f]);
    }
  return sum * grid_.dx * grid_.dy * params_.depth;
}

double InteractionScheme::gas_source_y(const YFaceField& v) const {
  double sum = 0.0;
  for (int j = 1; j <= grid_.ny; ++j) {
    const double h = j == grid_.ny ? 0.5 : 1.0;  // the outlet's half volume
    for (int i = 0; i < grid_.nx; ++i) {
      const int f = v.index(i, j);
      sum += h * beta_y_[f] * (v[f] - vp_y_[f]);
    }
  }
  return sum * grid_.dx * grid_.dy * params_.depth;
}

}  // namespace bubblebed
