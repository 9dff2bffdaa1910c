// The classic coupled scheme (coupled_scheme.hpp): K_i at the grid
// porosity interpolated to the particle, the gas velocity at the particle
// and the deposition of the drag both by the disc's shares of the staggered
// face control volumes, so that the momentum exchange balances.
#include "solver/coupling/coupled_scheme.hpp"

#include <cmath>

#include "solver/coupling/gas_interpolation.hpp"
#include "solver/util/parallel_for.hpp"

namespace bubblebed {
namespace {

// Face index of share q of a face control-volume binning: x-face bins are
// offset by one face in x, y-face bins by one face in y.
inline int x_face_of(const DiscShares& s, int q, int nx) {
  return (s.i0 + (q & 1) + 1) + (nx + 1) * (s.j0 + (q >> 1));
}
inline int y_face_of(const DiscShares& s, int q, int nx) {
  return (s.i0 + (q & 1)) + nx * (s.j0 + (q >> 1) + 1);
}

// sum_f w_if field_f over a disc's face shares: the gas velocity at the
// particle in the coupled scheme (the transpose of its deposition).
template <class Field, class FaceOf>
inline double share_average(const DiscShares& s, const Field& field, FaceOf face_of, int nx) {
  double sum = 0.0;
  for (int q = 0; q < 4; ++q)
    if (s.w[q] != 0.0) sum += s.w[q] * field[face_of(s, q, nx)];
  return sum;
}

}  // namespace

CoupledScheme::CoupledScheme(const Grid& g, const CouplingParameters& params, std::size_t n)
    : InteractionScheme(g, params, n),
      // face control volumes: x-face k+1 spans [(k+1/2) dx, (k+3/2) dx], the
      // first and the last reaching to the walls; y-face k+1 likewise in y
      // (the outlet face ny spans the top half cell)
      ux_axis_x_{0.5 * g.dx, g.dx, g.nx - 1},
      ux_axis_y_{0.0, g.dy, g.ny},
      vy_axis_x_{0.0, g.dx, g.nx},
      vy_axis_y_{0.5 * g.dy, g.dy, g.ny},
      sum_k_x_(g),
      sum_k_y_(g) {
  particle_porosity_.reserve(n);
  ux_shares_.reserve(n);
  vy_shares_.reserve(n);
}

// K_i at the grid porosity interpolated to the particle, deposited with the
// disc's shares of the face control volumes.
void CoupledScheme::face_sources(const Particles& p, const GasSolver& gas) {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  const std::size_t n = p.size();
  const double r = 0.5 * params_.diameter;
  const XFaceField& u = gas.u();
  const YFaceField& v = gas.v();
  ux_shares_.resize(n);
  vy_shares_.resize(n);
  drag_coefficient_.resize(n);
  particle_porosity_.resize(n);
  with_particle_drag(params_.particle_drag, params_.diameter, params_.gas_viscosity,
                     params_.gas_density, [&](const auto& drag) {
  parallel_for(static_cast<long>(n), [&](long begin, long end) {
    for (long i = begin; i < end; ++i) {
      const DiscShares sx = disc_shares(r, p.x[i], p.y[i], ux_axis_x_, ux_axis_y_);
      const DiscShares sy = disc_shares(r, p.x[i], p.y[i], vy_axis_x_, vy_axis_y_);
      const double ui = share_average(sx, u, x_face_of, nx);
      const double vi = share_average(sy, v, y_face_of, nx);
      const double eps = interpolate_cells(g, grid_porosity_.porosity(), p.x[i], p.y[i]);
      particle_porosity_[i] = eps;
      const double wx = ui - p.vx[i], wy = vi - p.vy[i];
      drag_coefficient_[i] = drag(eps, std::sqrt(wx * wx + wy * wy));
      ux_shares_[i] = sx;
      vy_shares_[i] = sy;
    }
  });
  });
  sum_k_x_.fill(0.0);
  vp_x_.fill(0.0);
  sum_k_y_.fill(0.0);
  vp_y_.fill(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double k = drag_coefficient_[i];
    for (int q = 0; q < 4; ++q) {
      if (ux_shares_[i].w[q] != 0.0) {
        const int f = x_face_of(ux_shares_[i], q, nx);
        sum_k_x_[f] += ux_shares_[i].w[q] * k;
        vp_x_[f] += ux_shares_[i].w[q] * k * p.vx[i];
      }
      if (vy_shares_[i].w[q] != 0.0) {
        const int f = y_face_of(vy_shares_[i], q, nx);
        sum_k_y_[f] += vy_shares_[i].w[q] * k;
        vp_y_[f] += vy_shares_[i].w[q] * k * p.vy[i];
      }
    }
  }
  // beta per unit volume of the solver's face control volume
  const double cv = g.dx * g.dy * params_.depth;
  for (std::size_t f = 0; f < sum_k_x_.size(); ++f) {
    beta_x_[f] = sum_k_x_[f] / cv;
    if (sum_k_x_[f] > 0.0) vp_x_[f] /= sum_k_x_[f];
  }
  for (std::size_t f = 0; f < sum_k_y_.size(); ++f) {
    const bool outlet = static_cast<int>(f) >= nx * ny;  // the half volume at the top
    beta_y_[f] = sum_k_y_[f] / (outlet ? 0.5 * cv : cv);
    if (sum_k_y_[f] > 0.0) vp_y_[f] /= sum_k_y_[f];
  }
}

// F_i = K_i (u_i - v_i), u_i from the face volumes with the weights of the
// deposition, so that the exchange balances.
void CoupledScheme::particle_drag(Particles& p, const GasSolver& gas, long) {
  const int nx = grid_.nx;
  const XFaceField& u = gas.u();
  const YFaceField& v = gas.v();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ui = share_average(ux_shares_[i], u, x_face_of, nx);
    const double vi = share_average(vy_shares_[i], v, y_face_of, nx);
    p.drag_x[i] = drag_coefficient_[i] * (ui - p.vx[i]);
    p.drag_y[i] = drag_coefficient_[i] * (vi - p.vy[i]);
    p.local_porosity[i] = particle_porosity_[i];  // the porosity the drag saw
  }
  local_seconds_ = 0.0;
}

}  // namespace bubblebed
