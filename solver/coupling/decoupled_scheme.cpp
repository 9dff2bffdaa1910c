// The decoupled scheme (decoupled_scheme.hpp): the gas feels the grid-scale
// Gidaspow source of eqs (6)-(8) on the faces; each particle feels the drag
// of eqs (4)-(5) at its local porosity, eqs (1)-(3).
#include "solver/coupling/decoupled_scheme.hpp"

#include <cmath>
#include <stdexcept>

#include "solver/coupling/gas_interpolation.hpp"
#include "solver/util/parallel_for.hpp"
#include "solver/util/stopwatch.hpp"

namespace bubblebed {

DecoupledScheme::DecoupledScheme(const Grid& g, const CouplingParameters& params, std::size_t n)
    : InteractionScheme(g, params, n),
      local_porosity_({g.width, g.height, params.diameter, params.smoothing_length, params.lambda,
                       params.porosity_min,
                       params.kernel_wall_correction == KernelWallCorrection::mirror,
                       params.kernel_precision == KernelPrecision::single_precision,
                       params.slab_depth},
                      n),
      gas_uc_(g),
      gas_vc_(g) {
  if (params.local_porosity_interval < 1)
    throw std::invalid_argument("local_porosity_interval must be >= 1");
}

bool DecoupledScheme::prepare_local_porosity(const Particles& p, long step) {
  if (step % params_.local_porosity_interval != 0) return false;
  local_porosity_.prepare(p.x.data(), p.y.data(), p.size());
  local_prepared_ = true;
  return true;
}

// Eqs (6)-(8) on the faces: eps_g and v_p of the two cells of a face
// (v_p weighted by their solid areas), the slip from the face-normal gas
// velocity and the mean tangential one of the two cells.
void DecoupledScheme::face_sources(const Particles&, const GasSolver& gas) {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  const CellField &eps = grid_porosity_.porosity(), &area = grid_porosity_.solid_area(),
                  &up = grid_porosity_.particle_u(), &vp = grid_porosity_.particle_v();
  const XFaceField& u = gas.u();
  const YFaceField& v = gas.v();
  face_values_at_centres(u, v, gas_uc_, gas_vc_);
  const double d = params_.diameter, mu = params_.gas_viscosity, rho = params_.gas_density;
  const GridDragLaw beta = params_.grid_drag;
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
    beta_x_[f] = beta(eps_f, std::sqrt(sn * sn + st * st), d, mu, rho);
    vp_x_[f] = vpn;
  };
  const auto y_face = [&](int i, int j) {
    const int a = i + nx * (j - 1), b = j < ny ? i + nx * j : a, f = beta_y_.index(i, j);
    const double eps_f = 0.5 * (eps[a] + eps[b]);
    const double vpn = mean_particle(vp, a, b), vpt = mean_particle(up, a, b);
    const double sn = v[f] - vpn, st = 0.5 * (gas_uc_[a] + gas_uc_[b]) - vpt;
    beta_y_[f] = beta(eps_f, std::sqrt(sn * sn + st * st), d, mu, rho);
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

// Eqs (1)-(5): local porosity (every local_porosity_interval steps) and
// the drag at the bilinearly interpolated gas velocity.
void DecoupledScheme::particle_drag(Particles& p, const GasSolver&, long step) {
  const std::size_t n = p.size();
  if (local_prepared_) {  // summed beside the gas step
    const Stopwatch clock;
    local_porosity_.finish(p.local_porosity.data());
    local_seconds_ = clock.seconds();
    local_prepared_ = false;
  } else if (step % params_.local_porosity_interval == 0) {
    const Stopwatch clock;
    local_porosity_.compute(p.x.data(), p.y.data(), n, p.local_porosity.data());
    local_seconds_ = clock.seconds();
  } else {
    local_seconds_ = 0.0;
  }
  drag_coefficient_.resize(n);
  with_particle_drag(params_.particle_drag, params_.diameter, params_.gas_viscosity,
                     params_.gas_density, [&](const auto& drag) {
    parallel_for(static_cast<long>(n), [&](long begin, long end) {
      for (long i = begin; i < end; ++i) {
        const double sx = ug_[i] - p.vx[i], sy = vg_[i] - p.vy[i];
        const double k = drag(p.local_porosity[i], std::sqrt(sx * sx + sy * sy));
        drag_coefficient_[i] = k;
        p.drag_x[i] = k * sx;
        p.drag_y[i] = k * sy;
      }
    }, kHeavyItems);
  });
}

}  // namespace bubblebed
