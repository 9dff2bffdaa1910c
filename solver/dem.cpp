#include "dem.hpp"

#include <algorithm>
#include <cmath>

namespace bubblebed {

Dem::Dem(const Case& c, std::size_t n)
    : Dem(derive(c), c.particle_diameter, c.gravity, {c.domain_width, c.domain_height},
          c.neighbour_skin * c.particle_diameter, n) {}

Dem::Dem(const Derived& d, double diameter, double gravity, DemGeometry box, double skin,
         std::size_t n)
    : radius_(0.5 * diameter),
      diameter_(diameter),
      mass_(d.mass),
      inertia_(d.inertia),
      gravity_(gravity),
      box_(box),
      pair_(d.pair),
      wall_(d.wall),
      list_(box.width, box.height, diameter, skin),
      sort_cells_(box.width, box.height, diameter + skin) {
  pfx_.reserve(8 * n);
  pfy_.reserve(8 * n);
  pft_.reserve(8 * n);
  saved_history_.reserve(4 * n);
}

namespace {

// Contact of a particle with a wall whose outward normal (from the particle
// to the wall) is (nx, ny); t = (-ny, nx). Adds force and torque.
inline void wall_contact(const SteppedContactLaw& law, double overlap, double nx, double ny,
                         double vx, double vy, double omega, double r, double& xi,
                         double& fx, double& fy, double& tq) {
  const double approach = vx * nx + vy * ny;
  if (overlap <= -0.5 * std::fabs(approach) * law.dt) {  // apart for the whole step
    if (xi != 0.0) xi = 0.0;
    return;
  }
  const double vt = -vx * ny + vy * nx + omega * r;
  const ContactForce cf = contact_force(law, overlap, approach, vt, xi);
  fx += -cf.fn * nx - cf.ft * ny;
  fy += -cf.fn * ny + cf.ft * nx;
  tq += r * cf.ft;
}

}  // namespace

bool Dem::needs_rebuild(const Particles& p) const {
  return need_build_ || list_.x_ref().size() != p.size() ||
         max_disp2_ > list_.rebuild_displacement2();
}

void Dem::step(Particles& p, double dt) {
  kick_drift(p, dt);
  if (step_count_ % kSortInterval == 0) {
    sort_particles(p);
  } else if (needs_rebuild(p)) {
    list_.build(p.x.data(), p.y.data(), p.size());
  }
  need_build_ = false;
  compute_contact_forces(p, dt);
  gather_and_kick(p, dt);
  ++step_count_;
}

// Store particles in cell order (neighbours close in memory and in the
// same thread's block), carrying the pair histories over to the new indices.
void Dem::sort_particles(Particles& p) {
  const std::size_t n = p.size();
  sort_cells_.build(p.x.data(), p.y.data(), n);
  order_.assign(sort_cells_.items(), sort_cells_.items() + n);
  inverse_.resize(n);
  for (std::size_t k = 0; k < n; ++k) inverse_[order_[k]] = static_cast<int>(k);
  saved_history_.clear();
  const double* xi = list_.history();
  if (list_.x_ref().size() == n)
    for (std::size_t k = 0; k < list_.pair_count(); ++k)
      if (xi[k] != 0.0)
        saved_history_.push_back({inverse_[list_.first_of(k)], inverse_[list_.partner(k)], xi[k]});
  p.permute(order_.data(), scratch_, iscratch_);
  list_.forget_history();
  list_.build(p.x.data(), p.y.data(), n);
  for (const PairHistory& h : saved_history_) list_.set_history(h.i, h.j, h.xi);
  max_disp2_ = 0.0;
}

// v += dt/2 F/m, omega += dt/2 T/I, x += dt v; track the largest
// displacement since the last neighbour build.
void Dem::kick_drift(Particles& p, double dt) {
  const long n = static_cast<long>(p.size());
  const double h = 0.5 * dt / mass_, hi = 0.5 * dt / inertia_, hg = 0.5 * dt * gravity_;
  const bool have_ref = list_.x_ref().size() == p.size();
  const double* x0 = list_.x_ref().data();
  const double* y0 = list_.y_ref().data();
  double* x = p.x.data(); double* y = p.y.data();
  double* vx = p.vx.data(); double* vy = p.vy.data(); double* w = p.omega.data();
  const double* fx = p.fx.data(); const double* fy = p.fy.data();
  const double* ex = p.fx_ext.data(); const double* ey = p.fy_ext.data();
  const double* tq = p.torque.data();
  double disp2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : disp2)
  for (long i = 0; i < n; ++i) {
    vx[i] += h * (fx[i] + ex[i]);
    vy[i] += h * (fy[i] + ey[i]) - hg;
    w[i] += hi * tq[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    if (have_ref) {
      const double dx = x[i] - x0[i], dy = y[i] - y0[i];
      disp2 = std::max(disp2, dx * dx + dy * dy);
    }
  }
  max_disp2_ = disp2;
}

// Force of every listed pair, once per pair, into per-pair storage.
void Dem::compute_contact_forces(Particles& p, double dt) {
  const long np = static_cast<long>(list_.pair_count());
  pfx_.resize(np);
  pfy_.resize(np);
  pft_.resize(np);
  const double* x = p.x.data(); const double* y = p.y.data();
  const double* vx = p.vx.data(); const double* vy = p.vy.data();
  const double* w = p.omega.data();
  const int* partner = list_.partners();
  double* xi = list_.history();
  double* pfx = pfx_.data(); double* pfy = pfy_.data(); double* pft = pft_.data();
  const double d = diameter_, d2 = d * d, r = radius_;
  const double reach = 2.0 * d + 4.0 * std::sqrt(list_.rebuild_displacement2());  // 2d + 2 skin
  const double band2 = 0.25 * reach * reach * dt * dt;
  const SteppedContactLaw law = at_step(pair_, dt);
#pragma omp parallel for schedule(static)
  for (long k = 0; k < np; ++k) {
    const int i = list_.first_of(k), j = partner[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double dist2 = dx * dx + dy * dy;
    const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
    // Apart for the whole step: gap = dist - d >= (dist2 - d2) / (2 d + 2 skin)
    // exceeds half a step of approach (<= |dv| dt / 2).
    const double gap2 = dist2 - d2;
    if ((gap2 > 0.0 && gap2 * gap2 >= band2 * (dvx * dvx + dvy * dvy)) || dist2 == 0.0) {
      xi[k] = 0.0;  // not in contact: the tangential spring is released
      pfx[k] = pfy[k] = pft[k] = 0.0;
      continue;
    }
    const double dist = std::sqrt(dist2);
    const double nx = dx / dist, ny = dy / dist;
    const double approach = dvx * nx + dvy * ny;
    const double vt = -dvx * ny + dvy * nx + r * (w[i] + w[j]);
    const ContactForce cf = contact_force(law, d - dist, approach, vt, xi[k]);
    // force on i: -F_n n + F_t t, t = (-n_y, n_x); j gets the opposite
    pfx[k] = -cf.fn * nx - cf.ft * ny;
    pfy[k] = -cf.fn * ny + cf.ft * nx;
    pft[k] = cf.ft;
  }
}

// Per particle: pair forces in a fixed order, walls, then the second kick.
void Dem::gather_and_kick(Particles& p, double dt) {
  const long n = static_cast<long>(p.size());
  const double h = 0.5 * dt / mass_, hi = 0.5 * dt / inertia_, hg = 0.5 * dt * gravity_;
  const double r = radius_, W = box_.width, H = box_.height;
  const double* x = p.x.data(); const double* y = p.y.data();
  double* vx = p.vx.data(); double* vy = p.vy.data(); double* w = p.omega.data();
  double* fxo = p.fx.data(); double* fyo = p.fy.data(); double* tqo = p.torque.data();
  const double* ex = p.fx_ext.data(); const double* ey = p.fy_ext.data();
  double* xw[4] = {p.xi_wall[0].data(), p.xi_wall[1].data(), p.xi_wall[2].data(),
                   p.xi_wall[3].data()};
  const double* pfx = pfx_.data(); const double* pfy = pfy_.data(); const double* pft = pft_.data();
  const int* rev = list_.rev_pairs();
  const int* start = list_.start_array();
  const int* rev_start = list_.rev_start_array();
  const SteppedContactLaw law = at_step(wall_, dt);
  // A particle moves less than skin/2 between neighbour builds, so less than
  // the skin in one step.
  const double near = r + 2.0 * std::sqrt(list_.rebuild_displacement2());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    double fx = 0.0, fy = 0.0, tq = 0.0;
    double ft_sum = 0.0;
    const int own_end = start[i + 1], rev_end = rev_start[i + 1];
    for (int k = start[i]; k < own_end; ++k) {
      fx += pfx[k];
      fy += pfy[k];
      ft_sum += pft[k];
    }
    for (int m = rev_start[i]; m < rev_end; ++m) {
      const int k = rev[m];
      fx -= pfx[k];
      fy -= pfy[k];
      ft_sum += pft[k];
    }
    tq = r * ft_sum;
    // walls: left, right, bottom, top (normal from the particle to the wall).
    // Only particles within r + skin of a wall can touch it this step or
    // have left it since the last one (and so need their history reset).
    const double xi_ = x[i], yi = y[i];
    if (xi_ < near || xi_ > W - near || yi < near || yi > H - near) {
      wall_contact(law, r - xi_, -1.0, 0.0, vx[i], vy[i], w[i], r, xw[0][i], fx, fy, tq);
      wall_contact(law, xi_ + r - W, 1.0, 0.0, vx[i], vy[i], w[i], r, xw[1][i], fx, fy, tq);
      wall_contact(law, r - yi, 0.0, -1.0, vx[i], vy[i], w[i], r, xw[2][i], fx, fy, tq);
      wall_contact(law, yi + r - H, 0.0, 1.0, vx[i], vy[i], w[i], r, xw[3][i], fx, fy, tq);
    }
    fxo[i] = fx;
    fyo[i] = fy;
    tqo[i] = tq;
    vx[i] += h * (fx + ex[i]);
    vy[i] += h * (fy + ey[i]) - hg;
    w[i] += hi * tq;
  }
}

double Dem::kinetic_energy(const Particles& p) const {
  double ke = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    ke += 0.5 * mass_ * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) +
          0.5 * inertia_ * p.omega[i] * p.omega[i];
  return ke;
}

double Dem::potential_energy(const Particles& p) const {
  double pe = 0.0;
  const double d2 = diameter_ * diameter_;
  const double* xi = list_.history();
  for (std::size_t k = 0; k < list_.pair_count(); ++k) {
    const int i = list_.first_of(k), j = list_.partner(k);
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
    const double dist2 = dx * dx + dy * dy;
    if (dist2 >= d2) continue;
    const double delta = diameter_ - std::sqrt(dist2);
    pe += 0.5 * pair_.kn * delta * delta + 0.5 * pair_.kt * xi[k] * xi[k];
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    pe += mass_ * gravity_ * p.y[i];
    const double ov[4] = {radius_ - p.x[i], p.x[i] + radius_ - box_.width, radius_ - p.y[i],
                          p.y[i] + radius_ - box_.height};
    for (int wl = 0; wl < 4; ++wl)
      if (ov[wl] > 0.0)
        pe += 0.5 * wall_.kn * ov[wl] * ov[wl] + 0.5 * wall_.kt * p.xi_wall[wl][i] * p.xi_wall[wl][i];
  }
  return pe;
}

double Dem::max_overlap(const Particles& p) const {
  double worst = 0.0;
  for (std::size_t k = 0; k < list_.pair_count(); ++k) {
    const int i = list_.first_of(k), j = list_.partner(k);
    const double dist = std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]);
    worst = std::max(worst, diameter_ - dist);
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    worst = std::max({worst, radius_ - p.x[i], p.x[i] + radius_ - box_.width, radius_ - p.y[i],
                      p.y[i] + radius_ - box_.height});
  return worst;
}

void Dem::contacts_per_particle(const Particles& p, std::vector<int>& out) const {
  out.assign(p.size(), 0);
  const double d2 = diameter_ * diameter_;
  for (std::size_t k = 0; k < list_.pair_count(); ++k) {
    const int i = list_.first_of(k), j = list_.partner(k);
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
    if (dx * dx + dy * dy < d2) {
      ++out[i];
      ++out[j];
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    out[i] += (p.x[i] < radius_) + (p.x[i] + radius_ > box_.width) + (p.y[i] < radius_) +
              (p.y[i] + radius_ > box_.height);
}

std::size_t Dem::contact_count(const Particles& p) const {
  std::size_t count = 0;
  const double d2 = diameter_ * diameter_;
  for (std::size_t k = 0; k < list_.pair_count(); ++k) {
    const int i = list_.first_of(k), j = list_.partner(k);
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
    count += dx * dx + dy * dy < d2;
  }
  return count;
}

}  // namespace bubblebed
