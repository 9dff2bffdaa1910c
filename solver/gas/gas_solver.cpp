#include "solver/gas/gas_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace bubblebed {

namespace {

bool is_wall(BoundaryType t) {
  return t == BoundaryType::NoSlipWall || t == BoundaryType::SlipWall ||
         t == BoundaryType::MovingWall;
}

// How a side acts on the velocity component parallel to it: the wall value
// sits half a cell from the nearest unknown (conductance twice the
// cell-to-cell one), or there is no shear through the side (slip, outlet).
struct Tangential {
  double conductance_factor;  // 2: value at half a cell; 0: no viscous flux
  double value;               // m/s
};

Tangential tangential(const BoundaryCondition& bc) {
  switch (bc.type) {
    case BoundaryType::NoSlipWall:
    case BoundaryType::VelocityInlet:  // the gas enters normal to the distributor
      return {2.0, 0.0};
    case BoundaryType::MovingWall:
      return {2.0, bc.velocity};
    case BoundaryType::SlipWall:
    case BoundaryType::PressureOutlet:  // zero normal gradient
      return {0.0, 0.0};
  }
  return {0.0, 0.0};
}

// (the message is built only on failure: step() checks its input and must
// not allocate)
void check(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("GasSolver: ") + what);
}

// Face porosity: mean of the two cells; a boundary face takes its cell's.
void face_porosity(const Grid& g, const CellField& eps, XFaceField& ex, YFaceField& ey) {
  const int nx = g.nx, ny = g.ny;
  for (int j = 0; j < ny; ++j) {
    ex(0, j) = eps(0, j);
    for (int i = 1; i < nx; ++i) ex(i, j) = 0.5 * (eps(i - 1, j) + eps(i, j));
    ex(nx, j) = eps(nx - 1, j);
  }
  for (int i = 0; i < nx; ++i) {
    ey(i, 0) = eps(i, 0);
    ey(i, ny) = eps(i, ny - 1);
  }
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) ey(i, j) = 0.5 * (eps(i, j - 1) + eps(i, j));
}

// F (phi_f - phi_C) of van Leer's scheme on a face between the nodes m
// (minus side) and p (plus side), mm beyond m, pp beyond p; 0 (upwind) when
// the node upstream of the upwind one does not exist.
inline double van_leer_flux(double F, double mm, bool has_mm, double m, double p, double pp,
                            bool has_pp) {
  if (F >= 0.0) return has_mm ? F * van_leer_correction(mm, m, p) : 0.0;
  return has_pp ? F * van_leer_correction(pp, p, m) : 0.0;
}

}  // namespace

GasSolver::GasSolver(const Grid& grid, const GasParameters& params)
    : grid_(grid), params_(params), pressure_(grid.nx, grid.ny) {
  const GasBoundaries& b = params.boundaries;
  check(params.density > 0.0, "density must be > 0");
  check(params.viscosity >= 0.0, "viscosity must be >= 0");
  check(std::isfinite(params.gravity), "gravity must be finite");
  check(params.mass_tolerance > 0.0, "mass_tolerance must be > 0");
  check(params.max_outer_iterations >= 1, "max_outer_iterations must be >= 1");
  check(params.momentum_sweeps >= 1, "momentum_sweeps must be >= 1");
  check(params.pressure_tolerance_ratio > 0.0, "pressure_tolerance_ratio must be > 0");
  check(is_wall(b.left.type) && is_wall(b.right.type), "the left and right sides must be walls");
  check(is_wall(b.bottom.type) || b.bottom.type == BoundaryType::VelocityInlet,
        "the bottom must be a wall or the velocity inlet");
  check(is_wall(b.top.type) || b.top.type == BoundaryType::PressureOutlet,
        "the top must be a wall or the pressure outlet");
  closed_ = b.top.type != BoundaryType::PressureOutlet;
  check(!(closed_ && b.bottom.type == BoundaryType::VelocityInlet && b.bottom.velocity != 0.0),
        "an inlet with flow needs the pressure outlet at the top");

  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  u_ = XFaceField(g);
  v_ = YFaceField(g);
  p_ = CellField(g);
  u_old_ = u_old2_ = XFaceField(g);
  p_old_ = CellField(g);
  v_old_ = v_old2_ = YFaceField(g);
  eps_old2_ = CellField(g, 1.0);
  eps_x_ = eps_x_old_ = eps_x_old2_ = XFaceField(g, 1.0);
  eps_y_ = eps_y_old_ = eps_y_old2_ = YFaceField(g, 1.0);
  eps_corner_.assign(static_cast<std::size_t>(nx + 1) * (ny + 1), 1.0);
  accumulation_ = CellField(g);
  stress_xx_ = stress_yy_ = CellField(g);
  shear_dvdx_.assign(static_cast<std::size_t>(nx + 1) * (ny + 1), 0.0);
  shear_dudy_.assign(static_cast<std::size_t>(nx + 1) * (ny + 1), 0.0);
  flux_x_ = XFaceField(g);
  flux_y_ = YFaceField(g);
  mom_u_.resize(nx + 1, ny);
  mom_v_.resize(nx, ny + 1);
  source_u_ = hat_u_ = d_u_ = XFaceField(g);
  source_v_ = hat_v_ = d_v_ = YFaceField(g);
  pres_.resize(nx, ny);
  p_corr_ = CellField(g);
  tdma_.reserve((nx + 1) * (ny + 1));
  for (auto* r : {&face_f_, &face_w_, &south_f_, &south_w_, &north_f_, &north_w_})
    r->assign(nx + 1, 0.0);
  if (closed_) pinned_cell_ = 0;

  double u_ref = params.reference_velocity;
  if (!(u_ref > 0.0) && b.bottom.type == BoundaryType::VelocityInlet)
    u_ref = std::fabs(b.bottom.velocity);
  if (!(u_ref > 0.0))
    for (const BoundaryCondition* s : {&b.left, &b.right, &b.bottom, &b.top})
      if (s->type == BoundaryType::MovingWall) u_ref = std::max(u_ref, std::fabs(s->velocity));
  if (!(u_ref > 0.0)) u_ref = 1.0;
  reference_mass_flow_ = params.density * u_ref * g.width;

  set_hydrostatic_pressure();
}

void GasSolver::set_inlet_velocity(double superficial_velocity) {
  BoundaryCondition& bottom = params_.boundaries.bottom;
  check(bottom.type == BoundaryType::VelocityInlet, "set_inlet_velocity: the bottom is a wall");
  check(std::isfinite(superficial_velocity), "set_inlet_velocity: not a number");
  bottom.velocity = superficial_velocity;
  if (!(params_.reference_velocity > 0.0) && superficial_velocity != 0.0)
    reference_mass_flow_ = params_.density * std::fabs(superficial_velocity) * grid_.width;
}

void GasSolver::set_velocity(const XFaceField& u, const YFaceField& v) {
  check(u.matches(grid_) && v.matches(grid_), "set_velocity: fields of another grid");
  u_ = u;
  v_ = v;
  have_old2_ = false;
  steps_since_reset_ = 0;
}

void GasSolver::set_pressure(const CellField& p) {
  check(p.matches(grid_), "set_pressure: field of another grid");
  p_ = p;
  p_old_ = p;  // no pressure trend to extrapolate from
  double s = 0.0;
  for (std::size_t k = 0; k < p_.size(); ++k) s += p_[k];
  pressure_mean_ = s / p_.size();
}

void GasSolver::set_hydrostatic_pressure() {
  CellField p(grid_);
  const double rg = params_.density * params_.gravity;
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i) p(i, j) = rg * (grid_.height - grid_.y_centre(j));
  set_pressure(p);
}

GasSolver::State GasSolver::state() const {
  State s;
  s.u = u_;
  s.u_old = u_old_;
  s.v = v_;
  s.v_old = v_old_;
  s.p = p_;
  s.p_old = p_old_;
  s.eps_old = eps_old2_;
  s.dt_old = dt_old_;
  s.steps = steps_;
  s.steps_since_reset = steps_since_reset_;
  s.pressure_mean = pressure_mean_;
  s.pressure = pressure_.snapshot();
  return s;
}

void GasSolver::restore(const State& s) {
  check(s.u.matches(grid_) && s.u_old.matches(grid_) && s.v.matches(grid_) &&
            s.v_old.matches(grid_) && s.p.matches(grid_) && s.p_old.matches(grid_) &&
            s.eps_old.matches(grid_),
        "restore: state of another grid");
  u_ = s.u;
  u_old_ = s.u_old;
  v_ = s.v;
  v_old_ = s.v_old;
  p_ = s.p;
  p_old_ = s.p_old;
  eps_old2_ = s.eps_old;
  dt_old_ = s.dt_old;
  steps_ = s.steps;
  steps_since_reset_ = s.steps_since_reset;
  pressure_mean_ = s.pressure_mean;
  pressure_.restore(s.pressure);
}

void GasSolver::validate_input(const GasStepInput& in) const {
  const Grid& g = grid_;
  check(in.eps_new.matches(g) && in.eps_old.matches(g), "step: porosity fields of another grid");
  check(in.beta_x.matches(g) && in.beta_y.matches(g), "step: beta fields of another grid");
  check(in.particle_u.matches(g) && in.particle_v.matches(g),
        "step: particle velocity fields of another grid");
  check(in.dt > 0.0 && std::isfinite(in.dt), "step: dt must be > 0");
}

// Time levels, porosities on faces and corners, boundary velocities.
void GasSolver::begin_step(const GasStepInput& in) {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;

  // history: u_old_ <- u^n-1 (the current state), u_old2_ <- u^n-2
  const bool history = steps_since_reset_ > 0;
  if (history) {
    std::swap(u_old2_, u_old_);
    std::swap(v_old2_, v_old_);
  }
  u_old_ = u_;
  v_old_ = v_;
  have_old2_ = history && params_.time_scheme == TimeScheme::BDF2;
  // first iterate: linear extrapolation of u, v, p from t^n-2, t^n-1
  // (changes where the outer iterations start, not where they converge)
  if (history && params_.extrapolate_initial_guess) {
    const double w = in.dt / dt_old_;
    for (std::size_t k = 0; k < u_.size(); ++k) u_[k] += w * (u_old_[k] - u_old2_[k]);
    for (std::size_t k = 0; k < v_.size(); ++k) v_[k] += w * (v_old_[k] - v_old2_[k]);
    for (std::size_t k = 0; k < p_.size(); ++k) {
      const double p = p_[k];
      p_[k] += w * (p - p_old_[k]);
      p_old_[k] = p;
    }
  } else {
    p_old_ = p_;
  }
  if (have_old2_) {
    // variable-step BDF2, omega = dt_n / dt_n-1:
    // d phi/dt = [(1+2w)/(1+w) phi^n - (1+w) phi^n-1 + w^2/(1+w) phi^n-2] / dt_n
    const double w = in.dt / dt_old_;
    c0_ = (1.0 + 2.0 * w) / (1.0 + w);
    c1_ = -(1.0 + w);
    c2_ = w * w / (1.0 + w);
  } else {
    c0_ = 1.0;
    c1_ = -1.0;
    c2_ = 0.0;
  }

  face_porosity(g, in.eps_new, eps_x_, eps_y_);
  face_porosity(g, in.eps_old, eps_x_old_, eps_y_old_);
  if (have_old2_) face_porosity(g, eps_old2_, eps_x_old2_, eps_y_old2_);

  // corner porosity: mean of the cells that touch the corner (4 inside,
  // 2 on a side, 1 at a domain corner)
  const int nc = nx + 1;
  double* corner = eps_corner_.data();
  const CellField& e = in.eps_new;
  for (int j = 1; j < ny; ++j)
    for (int i = 1; i < nx; ++i)
      corner[i + nc * j] = 0.25 * (e(i - 1, j - 1) + e(i, j - 1) + e(i - 1, j) + e(i, j));
  for (int i = 1; i < nx; ++i) {
    corner[i] = 0.5 * (e(i - 1, 0) + e(i, 0));
    corner[i + nc * ny] = 0.5 * (e(i - 1, ny - 1) + e(i, ny - 1));
  }
  for (int j = 1; j < ny; ++j) {
    corner[nc * j] = 0.5 * (e(0, j - 1) + e(0, j));
    corner[nx + nc * j] = 0.5 * (e(nx - 1, j - 1) + e(nx - 1, j));
  }
  corner[0] = e(0, 0);
  corner[nx] = e(nx - 1, 0);
  corner[nc * ny] = e(0, ny - 1);
  corner[nx + nc * ny] = e(nx - 1, ny - 1);

  // rho dV (c0 eps^n + c1 eps^n-1 + c2 eps^n-2) / dt
  const double m = params_.density * g.cell_volume() / in.dt;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double e = c0_ * in.eps_new(i, j) + c1_ * in.eps_old(i, j);
      if (have_old2_) e += c2_ * eps_old2_(i, j);
      accumulation_(i, j) = m * e;
    }
  eps_old2_ = in.eps_old;  // eps^n-2 of the next step (copy, no allocation)

  // boundary-face velocities: no flow through the walls; eps v = U at the inlet
  for (int j = 0; j < ny; ++j) u_(0, j) = u_(nx, j) = 0.0;
  const BoundaryCondition& bottom = params_.boundaries.bottom;
  for (int i = 0; i < nx; ++i) {
    v_(i, 0) =
        bottom.type == BoundaryType::VelocityInlet ? bottom.velocity / in.eps_new(i, 0) : 0.0;
    if (closed_) v_(i, ny) = 0.0;
  }
}

void GasSolver::compute_mass_fluxes() {
  const Grid& g = grid_;
  const double rdy = params_.density * g.dy, rdx = params_.density * g.dx;
  for (std::size_t k = 0; k < u_.size(); ++k) flux_x_[k] = rdy * eps_x_[k] * u_[k];
  for (std::size_t k = 0; k < v_.size(); ++k) flux_y_[k] = rdx * eps_y_[k] * v_[k];
}

// x-momentum on the u control volumes centred on the x-faces (i, j),
// i = 1 .. nx-1 (the side walls hold u = 0). The east/west faces of a
// control volume are at the cell centres, the north/south ones at the
// corners; each face weight D A(|P|) is computed once and serves the two
// control volumes that share the face.
void GasSolver::assemble_u_momentum(const GasStepInput& in) {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny, ni = nx + 1;
  const double rho = params_.density, vol = g.cell_volume();
  const ConvectionScheme scheme = params_.convection;
  const double time_factor = rho * vol / in.dt;
  const double cx = params_.viscosity * g.dy / g.dx;  // mu A / delta, x-direction faces
  const double cy = params_.viscosity * g.dx / g.dy;  // y-direction faces
  const Tangential bottom = tangential(params_.boundaries.bottom);
  const Tangential top = tangential(params_.boundaries.top);
  const bool inlet = params_.boundaries.bottom.type == BoundaryType::VelocityInlet;
  const double* corner = eps_corner_.data();
  FivePointSystem& s = mom_u_;
  double* face_f = face_f_.data();  // x-direction faces of the row, at the cell centres
  double* face_w = face_w_.data();
  double* south_f = south_f_.data();  // y-direction faces below the row, at the corners
  double* south_w = south_w_.data();
  double* north_f = north_f_.data();
  double* north_w = north_w_.data();

  // the south faces of row 0: the bottom (the inlet brings u = 0, a wall its speed)
  for (int i = 1; i < nx; ++i) {
    const double f = inlet ? 0.5 * (flux_y_(i - 1, 0) + flux_y_(i, 0)) : 0.0;
    south_f[i] = f;
    south_w[i] = diffusion_weight(scheme, f, bottom.conductance_factor * cy * corner[i]);
  }
  for (int j = 0; j < ny; ++j) {
    const double* fx = flux_x_.data() + ni * j;
    for (int i = 0; i < nx; ++i) {
      const double f = 0.5 * (fx[i] + fx[i + 1]);
      face_f[i] = f;
      face_w[i] = diffusion_weight(scheme, f, cx * in.eps_new(i, j));
    }
    const bool last = j + 1 == ny;
    for (int i = 1; i < nx; ++i) {
      if (!last) {
        const double f = 0.5 * (flux_y_(i - 1, j + 1) + flux_y_(i, j + 1));
        north_f[i] = f;
        north_w[i] = diffusion_weight(scheme, f, cy * corner[i + ni * (j + 1)]);
      } else {
        // y = H: a wall (no flux, its speed half a cell away) or the
        // outlet (zero gradient: the outflow carries u_P, no coefficient)
        north_f[i] = 0.0;
        north_w[i] = closed_ ? top.conductance_factor * cy * corner[i + ni * ny] : 0.0;
      }
    }
    for (int i : {0, nx}) {  // the side walls: u = 0
      const int k = i + ni * j;
      s.ap[k] = 1.0;
      s.ae[k] = s.aw[k] = s.an[k] = s.as[k] = 0.0;
      source_u_[k] = 0.0;
    }
    for (int i = 1; i < nx; ++i) {
      const int k = i + ni * j;
      // a_E = D A + max(-F, 0), a_W = D A + max(F, 0), ...
      const double ae = face_w[i] + std::max(-face_f[i], 0.0);
      const double aw = face_w[i - 1] + std::max(face_f[i - 1], 0.0);
      const double an = north_w[i] + std::max(-north_f[i], 0.0);
      const double as = south_w[i] + std::max(south_f[i], 0.0);
      double src = 0.0;
      if (last) src += an * top.value;  // known boundary values
      if (j == 0) src += as * bottom.value;
      // transient: a_P0 = -(c1 eps^n-1 + c2 eps^n-2) rho dV / dt
      double a0 = -c1_ * eps_x_old_[k];
      double b0 = -c1_ * eps_x_old_[k] * u_old_[k];
      if (have_old2_) {
        a0 -= c2_ * eps_x_old2_[k];
        b0 -= c2_ * eps_x_old2_[k] * u_old2_[k];
      }
      // drag beta (u - u_p): beta u implicit, beta u_p explicit
      const double beta = in.beta_x[k] * vol;
      s.ae[k] = ae;
      s.aw[k] = aw;
      s.an[k] = last ? 0.0 : an;
      s.as[k] = j == 0 ? 0.0 : as;
      s.ap[k] = ae + aw + an + as + a0 * time_factor + beta;
      source_u_[k] = src + b0 * time_factor + beta * in.particle_u[k];
    }
    std::swap(south_f, north_f);
    std::swap(south_w, north_w);
  }
}

// y-momentum on the v control volumes centred on the y-faces (i, j); at a
// pressure outlet the top face has the half volume between y_{ny-1/2} and
// H. North/south faces at the cell centres, east/west at the corners.
void GasSolver::assemble_v_momentum(const GasStepInput& in) {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny, ni = nx, nc = nx + 1;
  const double rho = params_.density;
  const double cx = params_.viscosity * g.dy / g.dx;
  const double cy = params_.viscosity * g.dx / g.dy;
  const double grav = params_.gravity;
  const ConvectionScheme scheme = params_.convection;
  const Tangential left = tangential(params_.boundaries.left);
  const Tangential right = tangential(params_.boundaries.right);
  const bool outlet = !closed_;
  const double* corner = eps_corner_.data();
  FivePointSystem& s = mom_v_;
  double* face_f = face_f_.data();  // x-direction faces of the row, at the corners
  double* face_w = face_w_.data();
  double* south_f = south_f_.data();  // y-direction faces below the row, at the cell centres
  double* south_w = south_w_.data();
  double* north_f = north_f_.data();
  double* north_w = north_w_.data();

  auto fixed = [&](int i, int j, double value) {
    const int k = i + ni * j;
    s.ap[k] = 1.0;
    s.ae[k] = s.aw[k] = s.an[k] = s.as[k] = 0.0;
    source_v_[k] = value;
  };
  for (int i = 0; i < nx; ++i) fixed(i, 0, v_(i, 0));  // inlet or wall
  if (!outlet)
    for (int i = 0; i < nx; ++i) fixed(i, ny, 0.0);

  // the faces at the centres of cell row 0 (south of v-row 1)
  for (int i = 0; i < nx; ++i) {
    const double f = 0.5 * (flux_y_(i, 0) + flux_y_(i, 1));
    south_f[i] = f;
    south_w[i] = diffusion_weight(scheme, f, cy * in.eps_new(i, 0));
  }
  const int j_last = outlet ? ny : ny - 1;
  for (int j = 1; j <= j_last; ++j) {
    const bool half = j == ny;          // the outlet face
    const double h = half ? 0.5 : 1.0;  // fraction of a full control volume
    const double vol = h * g.dx * g.dy;
    const double time_factor = rho * vol / in.dt;
    // east/west faces at the corners (i, j), height h dy; the side walls
    // carry their speed half a cell away
    for (int i = 1; i < nx; ++i) {
      const double f = half ? 0.5 * flux_x_(i, j - 1) : 0.5 * (flux_x_(i, j - 1) + flux_x_(i, j));
      face_f[i] = f;
      face_w[i] = diffusion_weight(scheme, f, h * cx * corner[i + nc * j]);
    }
    face_f[0] = face_f[nx] = 0.0;
    face_w[0] = left.conductance_factor * h * cx * corner[nc * j];
    face_w[nx] = right.conductance_factor * h * cx * corner[nx + nc * j];
    // north faces at the centres of cell row j; none for the outlet face
    for (int i = 0; i < nx; ++i) {
      if (half) {
        north_f[i] = north_w[i] = 0.0;
      } else {
        const double f = 0.5 * (flux_y_(i, j) + flux_y_(i, j + 1));
        north_f[i] = f;
        north_w[i] = diffusion_weight(scheme, f, cy * in.eps_new(i, j));
      }
    }
    for (int i = 0; i < nx; ++i) {
      const int k = i + ni * j;
      const double ae = face_w[i + 1] + std::max(-face_f[i + 1], 0.0);
      const double aw = face_w[i] + std::max(face_f[i], 0.0);
      const double an = north_w[i] + std::max(-north_f[i], 0.0);
      const double as = south_w[i] + std::max(south_f[i], 0.0);
      double src = 0.0;
      if (i == 0) src += aw * left.value;  // known wall values
      if (i + 1 == nx) src += ae * right.value;
      double a0 = -c1_ * eps_y_old_[k];
      double b0 = -c1_ * eps_y_old_[k] * v_old_[k];
      if (have_old2_) {
        a0 -= c2_ * eps_y_old2_[k];
        b0 -= c2_ * eps_y_old2_[k] * v_old2_[k];
      }
      const double beta = in.beta_y[k] * vol;
      // gravity eps rho g dV, in -y
      const double weight = eps_y_[k] * rho * grav * vol;
      s.ae[k] = i + 1 == nx ? 0.0 : ae;
      s.aw[k] = i == 0 ? 0.0 : aw;
      s.an[k] = an;
      s.as[k] = as;
      s.ap[k] = ae + aw + an + as + a0 * time_factor + beta;
      source_v_[k] = src + b0 * time_factor + beta * in.particle_v[k] - weight;
    }
    std::swap(south_f, north_f);
    std::swap(south_w, north_w);
  }
}

// Deferred correction of the van Leer scheme: b -= sum_f F_f (phi_f - phi_C).
void GasSolver::add_van_leer_correction() {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  const bool outlet = !closed_;
  const XFaceField& u = u_;
  const YFaceField& v = v_;
  for (int j = 0; j < ny; ++j)
    for (int i = 1; i < nx; ++i) {
      const double fe = 0.5 * (flux_x_(i, j) + flux_x_(i + 1, j));
      const double fw = 0.5 * (flux_x_(i - 1, j) + flux_x_(i, j));
      double c = van_leer_flux(fe, u(i - 1, j), true, u(i, j), u(i + 1, j),
                               i + 2 <= nx ? u(i + 2, j) : 0.0, i + 2 <= nx);
      c -= van_leer_flux(fw, i >= 2 ? u(i - 2, j) : 0.0, i >= 2, u(i - 1, j), u(i, j), u(i + 1, j),
                         true);
      if (j + 1 < ny) {
        const double fn = 0.5 * (flux_y_(i - 1, j + 1) + flux_y_(i, j + 1));
        c += van_leer_flux(fn, j >= 1 ? u(i, j - 1) : 0.0, j >= 1, u(i, j), u(i, j + 1),
                           j + 2 < ny ? u(i, j + 2) : 0.0, j + 2 < ny);
      }
      if (j > 0) {
        const double fs = 0.5 * (flux_y_(i - 1, j) + flux_y_(i, j));
        c -= van_leer_flux(fs, j >= 2 ? u(i, j - 2) : 0.0, j >= 2, u(i, j - 1), u(i, j),
                           j + 1 < ny ? u(i, j + 1) : 0.0, j + 1 < ny);
      }
      source_u_(i, j) -= c;
    }
  const int j_last = outlet ? ny : ny - 1;
  for (int j = 1; j <= j_last; ++j) {
    const bool half = j == ny;
    for (int i = 0; i < nx; ++i) {
      double c = 0.0;
      if (!half) {
        const double fn = 0.5 * (flux_y_(i, j) + flux_y_(i, j + 1));
        c += van_leer_flux(fn, v(i, j - 1), true, v(i, j), v(i, j + 1),
                           j + 2 <= ny ? v(i, j + 2) : 0.0, j + 2 <= ny);
      }
      const double fs = 0.5 * (flux_y_(i, j - 1) + flux_y_(i, j));
      c -= van_leer_flux(fs, j >= 2 ? v(i, j - 2) : 0.0, j >= 2, v(i, j - 1), v(i, j),
                         j + 1 <= ny ? v(i, j + 1) : 0.0, j + 1 <= ny);
      if (i + 1 < nx) {
        const double fe =
            half ? 0.5 * flux_x_(i + 1, j - 1) : 0.5 * (flux_x_(i + 1, j - 1) + flux_x_(i + 1, j));
        c += van_leer_flux(fe, i >= 1 ? v(i - 1, j) : 0.0, i >= 1, v(i, j), v(i + 1, j),
                           i + 2 < nx ? v(i + 2, j) : 0.0, i + 2 < nx);
      }
      if (i > 0) {
        const double fw =
            half ? 0.5 * flux_x_(i, j - 1) : 0.5 * (flux_x_(i, j - 1) + flux_x_(i, j));
        c -= van_leer_flux(fw, i >= 2 ? v(i - 2, j) : 0.0, i >= 2, v(i - 1, j), v(i, j),
                           i + 1 < nx ? v(i + 1, j) : 0.0, i + 1 < nx);
      }
      source_v_(i, j) -= c;
    }
  }
}

// The explicit part of div(eps tau), tau = mu (grad u + grad u^T) - 2/3 mu div u I:
//   x: d/dx(eps mu (du/dx - 2/3 div u)) + d/dy(eps mu dv/dx)
//   y: d/dx(eps mu du/dy) + d/dy(eps mu (dv/dy - 2/3 div u))
// integrated over the momentum control volumes: the normal parts at the
// cell centres, the shear parts at the corners (eps of the corner), then
// their differences across each control volume. Not applied to the half
// control volume of the outlet face.
void GasSolver::add_explicit_viscous_stress(const CellField& eps) {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny, nc = nx + 1;
  const double mu = params_.viscosity, dx = g.dx, dy = g.dy;
  const double idx = 1.0 / dx, idy = 1.0 / dy, third2 = 2.0 / 3.0;
  const double* corner = eps_corner_.data();
  // cells: sxx = eps mu (du/dx - 2/3 div u), syy = eps mu (dv/dy - 2/3 div u)
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double dudx = (u_(i + 1, j) - u_(i, j)) * idx;
      const double dvdy = (v_(i, j + 1) - v_(i, j)) * idy;
      const double div = dudx + dvdy;
      const double m = mu * eps(i, j);
      stress_xx_(i, j) = m * (dudx - third2 * div);
      stress_yy_(i, j) = m * (dvdy - third2 * div);
    }
  // corners: eps mu dv/dx (for x) and eps mu du/dy (for y), where both exist
  for (int j = 0; j <= ny; ++j)
    for (int i = 1; i < nx; ++i)
      shear_dvdx_[i + nc * j] = mu * corner[i + nc * j] * (v_(i, j) - v_(i - 1, j)) * idx;
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i <= nx; ++i)
      shear_dudy_[i + nc * j] = mu * corner[i + nc * j] * (u_(i, j) - u_(i, j - 1)) * idy;
  for (int j = 0; j < ny; ++j)
    for (int i = 1; i < nx; ++i)
      source_u_(i, j) += (stress_xx_(i, j) - stress_xx_(i - 1, j)) * dy +
                         (shear_dvdx_[i + nc * (j + 1)] - shear_dvdx_[i + nc * j]) * dx;
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      source_v_(i, j) += (shear_dudy_[i + 1 + nc * j] - shear_dudy_[i + nc * j]) * dy +
                         (stress_yy_(i, j) - stress_yy_(i, j - 1)) * dx;
}

// Pressure equation coefficients (Patankar's pressure equation, with eps):
//   a_E = rho eps_e A_e d_e, d_e = eps_e A_e / a_e of the momentum equation;
// the outlet faces (p = 0 beyond) add to a_P only.
void GasSolver::assemble_pressure_matrix() {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  const double rdy = params_.density * g.dy, rdx = params_.density * g.dx;
  FivePointSystem& s = pres_;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int k = i + nx * j;
      const double ae = rdy * eps_x_(i + 1, j) * d_u_(i + 1, j);
      const double aw = rdy * eps_x_(i, j) * d_u_(i, j);
      const double an = rdx * eps_y_(i, j + 1) * d_v_(i, j + 1);
      const double as = rdx * eps_y_(i, j) * d_v_(i, j);
      s.ae[k] = i + 1 < nx ? ae : 0.0;
      s.aw[k] = i > 0 ? aw : 0.0;
      s.an[k] = j + 1 < ny ? an : 0.0;
      s.as[k] = j > 0 ? as : 0.0;
      s.ap[k] = ae + aw + an + as;  // the outlet's an (p = 0 beyond) included; walls have d = 0
    }
  if (pinned_cell_ >= 0) {
    // closed domain: hold cell 0 (its neighbours see it as a known value)
    pin_east_ = s.aw[1];
    pin_north_ = s.as[nx];
    s.aw[1] = 0.0;
    s.as[nx] = 0.0;
    s.ap[0] = 1.0;
    s.ae[0] = s.an[0] = 0.0;
  }
}

// b = -(rho dV d eps/dt + net outflow of rho eps u A) per cell, from the
// face velocities u, v; returns sum |b|.
double GasSolver::fill_mass_source(const XFaceField& u, const YFaceField& v, double* b) const {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  const double rdy = params_.density * g.dy, rdx = params_.density * g.dx;
  double sum = 0.0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double out = rdy * (eps_x_(i + 1, j) * u(i + 1, j) - eps_x_(i, j) * u(i, j)) +
                         rdx * (eps_y_(i, j + 1) * v(i, j + 1) - eps_y_(i, j) * v(i, j));
      const double r = -(accumulation_(i, j) + out);
      b[i + nx * j] = r;
      sum += std::fabs(r);
    }
  return sum;
}

void GasSolver::solve_pressure(FivePointSystem& s, double* p, double pinned_value,
                               GasStepReport& rep, PressureSolveResult* out) {
  if (pinned_cell_ >= 0) {
    s.b[0] = pinned_value;
    s.b[1] += pin_east_ * pinned_value;
    s.b[grid_.nx] += pin_north_ * pinned_value;
    p[0] = pinned_value;
  }
  const double tol =
      params_.pressure_tolerance_ratio * params_.mass_tolerance * reference_mass_flow_;
  const PressureSolveResult r = pressure_.solve(s, p, tol);
  rep.pressure_iterations += r.iterations;
  if (out) *out = r;
}

void GasSolver::solve_momentum() {
  // b = b_nopressure + eps_f A (p_P - p_E) on the unknown faces
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  for (int j = 0; j < ny; ++j) {
    const int k0 = (nx + 1) * j;
    mom_u_.b[k0] = source_u_[k0];
    mom_u_.b[k0 + nx] = source_u_[k0 + nx];
    for (int i = 1; i < nx; ++i)
      mom_u_.b[k0 + i] = source_u_[k0 + i] + eps_x_[k0 + i] * g.dy * (p_(i - 1, j) - p_(i, j));
  }
  for (int i = 0; i < nx; ++i) mom_v_.b[i] = source_v_[i];
  for (int j = 1; j <= ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int k = i + nx * j;
      if (j == ny) {
        mom_v_.b[k] = closed_ ? source_v_[k] : source_v_[k] + eps_y_[k] * g.dx * p_(i, ny - 1);
      } else {
        mom_v_.b[k] = source_v_[k] + eps_y_[k] * g.dx * (p_(i, j - 1) - p_(i, j));
      }
    }
  for (int sweep = 0; sweep < params_.momentum_sweeps; ++sweep) {
    if (sweep % 2 == 0) {
      tdma_.sweep_rows(mom_u_, u_.data());
      tdma_.sweep_rows(mom_v_, v_.data());
    } else {
      tdma_.sweep_columns(mom_u_, u_.data());
      tdma_.sweep_columns(mom_v_, v_.data());
    }
  }
}

// u = u* + d (p'_P - p'_E), the outlet faces with p' = 0 beyond.
void GasSolver::correct_velocities(const double* pc) {
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 1; i < nx; ++i) u_(i, j) += d_u_(i, j) * (pc[i - 1 + nx * j] - pc[i + nx * j]);
  for (int j = 1; j < ny; ++j)
    for (int i = 0; i < nx; ++i) v_(i, j) += d_v_(i, j) * (pc[i + nx * (j - 1)] - pc[i + nx * j]);
  if (!closed_)
    for (int i = 0; i < nx; ++i) v_(i, ny) += d_v_(i, ny) * pc[i + nx * (ny - 1)];
}

GasStepReport GasSolver::step(const GasStepInput& in) {
  validate_input(in);
  begin_step(in);
  const Grid& g = grid_;
  const int nx = g.nx, ny = g.ny;
  GasStepReport rep;

  for (int outer = 1; outer <= params_.max_outer_iterations; ++outer) {
    rep.outer_iterations = outer;
    // momentum coefficients from the latest velocities (eq. 10)
    compute_mass_fluxes();
    assemble_u_momentum(in);
    assemble_v_momentum(in);
    if (params_.convection == ConvectionScheme::VanLeer) add_van_leer_correction();
    if (params_.viscous_stress == ViscousStress::Full) add_explicit_viscous_stress(in.eps_new);

    // pseudo-velocities u^ = (sum a_nb u_nb + b) / a_P and d = eps A / a_P
    for (int j = 0; j < ny; ++j) {
      hat_u_(0, j) = u_(0, j);
      hat_u_(nx, j) = u_(nx, j);
    }
    for (int j = 0; j < ny; ++j)
      for (int i = 1; i < nx; ++i) {
        const int k = i + (nx + 1) * j;
        double s = source_u_[k] + mom_u_.ae[k] * u_[k + 1] + mom_u_.aw[k] * u_[k - 1];
        if (j + 1 < ny) s += mom_u_.an[k] * u_[k + nx + 1];
        if (j > 0) s += mom_u_.as[k] * u_[k - nx - 1];
        const double inv = 1.0 / mom_u_.ap[k];
        hat_u_[k] = s * inv;
        d_u_[k] = eps_x_[k] * g.dy * inv;
      }
    const int j_last = closed_ ? ny - 1 : ny;
    for (int i = 0; i < nx; ++i) {
      hat_v_(i, 0) = v_(i, 0);
      if (closed_) hat_v_(i, ny) = 0.0;
    }
    for (int j = 1; j <= j_last; ++j)
      for (int i = 0; i < nx; ++i) {
        const int k = i + nx * j;
        double s = source_v_[k] + mom_v_.as[k] * v_[k - nx];
        if (i + 1 < nx) s += mom_v_.ae[k] * v_[k + 1];
        if (i > 0) s += mom_v_.aw[k] * v_[k - 1];
        if (j < ny) s += mom_v_.an[k] * v_[k + nx];
        const double inv = 1.0 / mom_v_.ap[k];
        hat_v_[k] = s * inv;
        d_v_[k] = eps_y_[k] * g.dx * inv;
      }

    // pressure equation from continuity (eq. 9) with u = u^ + d (p_P - p_E)
    assemble_pressure_matrix();
    fill_mass_source(hat_u_, hat_v_, pres_.b.data());
    solve_pressure(pres_, p_.data(), p_[0], rep, nullptr);
    if (closed_) {
      double s = 0.0;
      for (std::size_t k = 0; k < p_.size(); ++k) s += p_[k];
      const double shift = pressure_mean_ - s / p_.size();
      for (std::size_t k = 0; k < p_.size(); ++k) p_[k] += shift;
    }

    // momentum with that pressure: u*
    solve_momentum();

    // mass imbalance of u*: the convergence measure. Converged: u* is kept
    // (it conserves mass to the tolerance). Otherwise the pressure
    // correction corrects u (not p) and the outer iteration goes on.
    rep.mass_residual = fill_mass_source(u_, v_, pres_.b.data()) / reference_mass_flow_;
    if (!std::isfinite(rep.mass_residual)) break;  // diverged: not converged, stop here
    if (rep.mass_residual < params_.mass_tolerance) {
      rep.converged = true;
      rep.corrected_mass_residual = rep.mass_residual;
      break;
    }
    p_corr_.fill(0.0);
    PressureSolveResult pc;
    solve_pressure(pres_, p_corr_.data(), 0.0, rep, &pc);
    correct_velocities(p_corr_.data());
    rep.corrected_mass_residual = pc.residual_l1 / reference_mass_flow_;
  }
  dt_old_ = in.dt;
  ++steps_;
  ++steps_since_reset_;
  return rep;
}

}  // namespace bubblebed
