// The interaction (coupling.hpp): set-up, the two calls of a step, the
// momentum exchange. The schemes' own parts are decoupled_scheme.cpp and
// coupled_scheme.cpp.
#include "solver/coupling/coupling.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "solver/coupling/coupling_support.hpp"
#include "solver/coupling/gas_interpolation.hpp"
#include "solver/util/parallel_for.hpp"

namespace bubblebed {

Coupling::Coupling(const Grid& g, double width, double height, const CouplingParameters& params,
                   std::size_t n)
    : grid_(g),
      params_(params),
      volume_(M_PI / 6.0 * params.diameter * params.diameter * params.diameter),
      grid_porosity_(g, params.diameter, params.porosity_min),
      local_porosity_({width, height, params.diameter, params.smoothing_length, params.lambda,
                       params.porosity_min,
                       params.kernel_wall_correction == KernelWallCorrection::mirror,
                       params.kernel_precision == KernelPrecision::single_precision},
                      n),
      beta_x_(g),
      vp_x_(g),
      beta_y_(g),
      vp_y_(g),
      gas_uc_(g),
      gas_vc_(g),
      // face control volumes: x-face k+1 spans [(k+1/2) dx, (k+3/2) dx], the
      // first and the last reaching to the walls; y-face k+1 likewise in y
      // (the outlet face ny spans the top half cell)
      ux_axis_x_{0.5 * g.dx, g.dx, g.nx - 1},
      ux_axis_y_{0.0, g.dy, g.ny},
      vy_axis_x_{0.0, g.dx, g.nx},
      vy_axis_y_{0.5 * g.dy, g.dy, g.ny},
      sum_k_x_(g),
      sum_k_y_(g) {
  if (params.local_porosity_interval < 1)
    throw std::invalid_argument("local_porosity_interval must be >= 1");
  for (auto* v : {&drag_coefficient_, &particle_porosity_, &ug_, &vg_, &dpdx_, &dpdy_}) v->reserve(n);
  ux_shares_.reserve(n);
  vy_shares_.reserve(n);
}

void Coupling::update_gas_sources(const Particles& p, const GasSolver& gas) {
  const auto t0 = std::chrono::steady_clock::now();
  grid_porosity_.compute(p);
  if (params_.scheme == CouplingScheme::Decoupled)
    decoupled_face_sources(gas);
  else
    coupled_face_sources(p, gas);
  grid_seconds_ = coupling_detail::seconds_since(t0);
}

bool Coupling::prepare_local_porosity(const Particles& p, long step) {
  if (params_.scheme != CouplingScheme::Decoupled || step % params_.local_porosity_interval != 0)
    return false;
  local_porosity_.prepare(p.x.data(), p.y.data(), p.size());
  local_prepared_ = true;
  return true;
}

void Coupling::update_particle_forces(Particles& p, const GasSolver& gas, long step) {
  const std::size_t n = p.size();
  for (auto* v : {&ug_, &vg_, &dpdx_, &dpdy_}) v->resize(n);
  parallel_for(static_cast<long>(n), [&](long b, long e) {
    interpolate_gas(grid_, gas.u(), gas.v(), gas.p(), p.x.data() + b, p.y.data() + b, e - b,
                    {ug_.data() + b, vg_.data() + b, dpdx_.data() + b, dpdy_.data() + b});
  });
  if (params_.scheme == CouplingScheme::Decoupled)
    decoupled_drag(p, step);
  else
    coupled_drag(p, gas);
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
double Coupling::gas_source_x(const XFaceField& u) const {
  double sum = 0.0;
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 1; i < grid_.nx; ++i) {
      const int f = u.index(i, j);
      sum += beta_x_[f] * (u[f] - vp_x_[f]);
    }
  return sum * grid_.dx * grid_.dy * params_.depth;
}

double Coupling::gas_source_y(const YFaceField& v) const {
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
