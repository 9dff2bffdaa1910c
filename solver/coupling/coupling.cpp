#include "solver/coupling/coupling.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "solver/coupling/gas_interpolation.hpp"
#include "solver/laws/gidaspow.hpp"
#include "solver/util/parallel_for.hpp"
#include "solver/laws/particle_drag.hpp"

namespace bubblebed {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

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

Coupling::Coupling(const Grid& g, double width, double height, const CouplingParameters& params,
                   std::size_t n)
    : grid_(g),
      params_(params),
      volume_(M_PI / 6.0 * params.diameter * params.diameter * params.diameter),
      grid_porosity_(g, params.diameter, params.porosity_min),
      local_porosity_({width, height, params.diameter, params.smoothing_length, params.lambda,
                       params.porosity_min},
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
  grid_seconds_ = seconds_since(t0);
}

// Eqs (6)-(8) on the faces: eps_g and v_p of the two cells of a face
// (v_p weighted by their solid areas), the slip from the face-normal gas
// velocity and the mean tangential one of the two cells.
void Coupling::decoupled_face_sources(const GasSolver& gas) {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  const CellField &eps = grid_porosity_.porosity(), &area = grid_porosity_.solid_area(),
                  &up = grid_porosity_.particle_u(), &vp = grid_porosity_.particle_v();
  const XFaceField& u = gas.u();
  const YFaceField& v = gas.v();
  face_values_at_centres(u, v, gas_uc_, gas_vc_);
  const double d = params_.diameter, mu = params_.gas_viscosity, rho = params_.gas_density;
  // mean of cells a and b weighted by solid area (0 without particles)
  const auto mean_particle = [&](const CellField& f, int a, int b) {
    const double w = area[a] + area[b];
    return w > 0.0 ? (area[a] * f[a] + area[b] * f[b]) / w : 0.0;
  };
  // one row of x-faces and one of y-faces per task (the faces are independent)
  const auto x_face = [&](int i, int j) {
    const int a = (i - 1) + nx * j, b = i + nx * j, f = beta_x_.index(i, j);
    const double eps_f = 0.5 * (eps[a] + eps[b]);
    const double vpn = mean_particle(up, a, b), vpt = mean_particle(vp, a, b);
    const double sn = u[f] - vpn, st = 0.5 * (gas_vc_[a] + gas_vc_[b]) - vpt;
    beta_x_[f] = gidaspow_beta(eps_f, std::sqrt(sn * sn + st * st), d, mu, rho);
    vp_x_[f] = vpn;
  };
  const auto y_face = [&](int i, int j) {
    const int a = i + nx * (j - 1), b = j < ny ? i + nx * j : a, f = beta_y_.index(i, j);
    const double eps_f = 0.5 * (eps[a] + eps[b]);
    const double vpn = mean_particle(vp, a, b), vpt = mean_particle(up, a, b);
    const double sn = v[f] - vpn, st = 0.5 * (gas_uc_[a] + gas_uc_[b]) - vpt;
    beta_y_[f] = gidaspow_beta(eps_f, std::sqrt(sn * sn + st * st), d, mu, rho);
    vp_y_[f] = vpn;
  };
  parallel_for(
      ny + 1,
      [&](long j0, long j1) {
        for (int j = static_cast<int>(j0); j < j1; ++j) {
          if (j < ny) {
            beta_x_(0, j) = beta_x_(nx, j) = vp_x_(0, j) = vp_x_(nx, j) = 0.0;  // walls
            for (int i = 1; i < nx; ++i) x_face(i, j);
          }
          if (j == 0)
            for (int i = 0; i < nx; ++i) beta_y_(i, 0) = vp_y_(i, 0) = 0.0;  // inlet
          else
            for (int i = 0; i < nx; ++i) y_face(i, j);
        }
      },
      8);
}

// The classic scheme: K_i at the grid porosity interpolated to the
// particle, deposited with the disc's shares of the face control volumes.
void Coupling::coupled_face_sources(const Particles& p, const GasSolver& gas) {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  const std::size_t n = p.size();
  const double r = 0.5 * params_.diameter;
  const PaperDrag drag(params_.diameter, params_.gas_viscosity, params_.gas_density);
  const XFaceField& u = gas.u();
  const YFaceField& v = gas.v();
  ux_shares_.resize(n);
  vy_shares_.resize(n);
  drag_coefficient_.resize(n);
  particle_porosity_.resize(n);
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
  exchange_.particle_drag_x = exchange_.particle_drag_y = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    p.fx_ext[i] = p.drag_x[i] - volume_ * dpdx_[i];
    p.fy_ext[i] = p.drag_y[i] - volume_ * dpdy_[i];
    exchange_.particle_drag_x += p.drag_x[i];
    exchange_.particle_drag_y += p.drag_y[i];
  }
  exchange_.gas_source_x = gas_source_x(gas.u());
  exchange_.gas_source_y = gas_source_y(gas.v());
}

// Eqs (1)-(5): local porosity (every local_porosity_interval steps) and
// the drag at the bilinearly interpolated gas velocity.
void Coupling::decoupled_drag(Particles& p, long step) {
  const std::size_t n = p.size();
  if (local_prepared_) {  // summed beside the gas step
    const auto t0 = std::chrono::steady_clock::now();
    local_porosity_.finish(p.local_porosity.data());
    local_seconds_ = seconds_since(t0);
    local_prepared_ = false;
  } else if (step % params_.local_porosity_interval == 0) {
    const auto t0 = std::chrono::steady_clock::now();
    local_porosity_.compute(p.x.data(), p.y.data(), n, p.local_porosity.data());
    local_seconds_ = seconds_since(t0);
  } else {
    local_seconds_ = 0.0;
  }
  const PaperDrag drag(params_.diameter, params_.gas_viscosity, params_.gas_density);
  parallel_for(static_cast<long>(n), [&](long begin, long end) {
    for (long i = begin; i < end; ++i) {
      const double sx = ug_[i] - p.vx[i], sy = vg_[i] - p.vy[i];
      const double k = drag(p.local_porosity[i], std::sqrt(sx * sx + sy * sy));
      p.drag_x[i] = k * sx;
      p.drag_y[i] = k * sy;
    }
  });
}

// The classic scheme: F_i = K_i (u_i - v_i), u_i from the face volumes
// with the weights of the deposition, so that the exchange balances.
void Coupling::coupled_drag(Particles& p, const GasSolver& gas) {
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
