#include "solver/dem/dem.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "solver/laws/plate_friction.hpp"
#include "solver/laws/rolling_resistance.hpp"
#include "solver/util/parallel_for.hpp"

namespace bubblebed {

Dem::Dem(const DemParameters& p, std::size_t n)
    : radius_(0.5 * p.diameter),
      diameter_(p.diameter),
      mass_(p.mass),
      inertia_(p.inertia),
      gravity_(p.gravity),
      rolling_friction_(p.rolling_friction),
      plate_friction_(p.plate_friction),
      box_(p.box),
      pair_(p.pair),
      wall_(p.wall),
      list_(p.box.width, p.box.height, p.diameter, p.skin),
      sort_cells_(p.box.width, p.box.height, p.diameter + p.skin) {
  pfx_.reserve(kPairsPerParticle * n);
  pfy_.reserve(kPairsPerParticle * n);
  pft_.reserve(kPairsPerParticle * n);
  if (rolling_friction_ > 0.0 || plate_friction_ > 0.0) {
    pfn_.reserve(kPairsPerParticle * n);
    prt_.reserve(kPairsPerParticle * n);
  }
  saved_history_.reserve(kPairsPerParticle * n);
  list_.reserve(n, kPairsPerParticle);
  sort_cells_.reserve(n);
  order_.reserve(n);
  inverse_.reserve(n);
  iscratch_.reserve(n);
  scratch_.reserve(n);
}

bool Dem::needs_rebuild(const Particles& p) const {
  return need_build_ || list_.x_ref().size() != p.size() ||
         max_disp2_ > list_.rebuild_displacement2();
}

void Dem::step(Particles& p, double dt) {
  kick_drift(p, dt);
  if (sort_in_step_ && step_count_ % kSortInterval == 0) {
    sort_particles(p);
  } else if (needs_rebuild(p)) {
    list_.build(p.x.data(), p.y.data(), p.size());
  }
  need_build_ = false;
  compute_contact_forces(p, dt);
  gather_and_kick(p, dt);
  ++step_count_;
}

void Dem::sort_if_due(Particles& p, int steps) {
  const long last = step_count_ + steps - 1;  // a multiple of the interval in [count, last]?
  if (steps > 0 && last / kSortInterval * kSortInterval >= step_count_) sort_particles(p);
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

// The three hot loops of a step are kernels over an index range with
// restrict-qualified arguments, each thread calling one on its share
// (util/parallel_for.hpp), threaded from the first particle on.
namespace {

constexpr long kThreadFromItems = 1;

// v += dt/2 F/m, omega += dt/2 T/I, x += dt v. Returns the largest squared
// displacement from (x0, y0) (0 if x0 is null).
double kick_drift_kernel(long begin, long end, double dt, double h, double hi, double hg,
                         double* __restrict x, double* __restrict y, double* __restrict vx,
                         double* __restrict vy, double* __restrict w,
                         const double* __restrict fx, const double* __restrict fy,
                         const double* __restrict tq, const double* __restrict ex,
                         const double* __restrict ey, const double* __restrict x0,
                         const double* __restrict y0) {
  double disp2 = 0.0;
  for (long i = begin; i < end; ++i) {
    vx[i] += h * (fx[i] + ex[i]);
    vy[i] += h * (fy[i] + ey[i]) - hg;
    w[i] += hi * tq[i];
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    if (x0) {
      const double dx = x[i] - x0[i], dy = y[i] - y0[i];
      disp2 = std::max(disp2, dx * dx + dy * dy);
    }
  }
  return disp2;
}

struct PairKernelArgs {
  double d, r, band2;
  SteppedContactLaw law;
  double rolling_friction;  // mu_r
};

// Force of pairs [begin, end) on their first particle, and the slip force;
// with Resistance also the normal force and the rolling torque of each pair
// (pfn, prt: written only then).
template <bool Resistance>
void pair_force_kernel(long begin, long end, const PairKernelArgs& a,
                       const int* __restrict first, const int* __restrict partner,
                       const double* __restrict x, const double* __restrict y,
                       const double* __restrict vx, const double* __restrict vy,
                       const double* __restrict w, double* __restrict xi,
                       double* __restrict pfx, double* __restrict pfy, double* __restrict pft,
                       double* __restrict pfn, double* __restrict prt) {
  const double d = a.d, d2 = d * d, r = a.r, band2 = a.band2;
  const SteppedContactLaw law = a.law;
  for (long k = begin; k < end; ++k) {
    const int i = first[k], j = partner[k];
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double dist2 = dx * dx + dy * dy;
    const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
    // Apart for the whole step: gap = dist - d >= (dist2 - d2) / (2 d + 2 skin)
    // exceeds half a step of approach (<= |dv| dt / 2).
    const double gap2 = dist2 - d2;
    if ((gap2 > 0.0 && gap2 * gap2 >= band2 * (dvx * dvx + dvy * dvy)) || dist2 == 0.0) {
      xi[k] = 0.0;  // not in contact: the tangential spring is released
      pfx[k] = pfy[k] = pft[k] = 0.0;
      if constexpr (Resistance) pfn[k] = prt[k] = 0.0;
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
    if constexpr (Resistance) {
      pfn[k] = std::max(cf.fn, 0.0);
      // R* = r / 2 for two equal discs
      prt[k] = rolling_torque(a.rolling_friction, 0.5 * r, cf.fn, w[i] - w[j]);
    }
  }
}

// Contact of a particle with a wall whose outward normal (from the particle
// to the wall) is (nx, ny); t = (-ny, nx). Adds force and torque; returns
// the normal force (0 apart).
inline double wall_contact(const SteppedContactLaw& law, double overlap, double nx, double ny,
                           double vx, double vy, double omega, double r, double& xi,
                           double& fx, double& fy, double& tq) {
  const double approach = vx * nx + vy * ny;
  if (overlap <= -0.5 * std::fabs(approach) * law.dt) {  // apart for the whole step
    if (xi != 0.0) xi = 0.0;
    return 0.0;
  }
  const double vt = -vx * ny + vy * nx + omega * r;
  const ContactForce cf = contact_force(law, overlap, approach, vt, xi);
  fx += -cf.fn * nx - cf.ft * ny;
  fy += -cf.fn * ny + cf.ft * nx;
  tq += r * cf.ft;
  return cf.fn;
}

struct GatherKernelArgs {
  double h, hi, hg, r, near;
  DemGeometry box;
  SteppedContactLaw wall;
  double rolling_friction, plate_friction, mass_per_dt;  // mu_r, c, m/dt
};

// Per particle of [begin, end): its pairs in a fixed order (own pairs by
// partner, then the reverse index by first particle), the walls, the kick;
// with Resistance also the pairs' and walls' rolling torques and the
// plates' friction from the sum of the normal forces (pfn, prt).
template <bool Resistance>
void gather_kick_kernel(long begin, long end, const GatherKernelArgs& a,
                        const int* __restrict start, const int* __restrict rev_start,
                        const int* __restrict rev, const double* __restrict pfx,
                        const double* __restrict pfy, const double* __restrict pft,
                        const double* __restrict pfn, const double* __restrict prt,
                        const double* __restrict x, const double* __restrict y,
                        double* __restrict vx, double* __restrict vy, double* __restrict w,
                        double* __restrict fxo, double* __restrict fyo, double* __restrict tqo,
                        const double* __restrict ex, const double* __restrict ey,
                        double* const* xw) {
  const double h = a.h, hi = a.hi, hg = a.hg, r = a.r, W = a.box.width, H = a.box.height;
  const double near = a.near;
  const SteppedContactLaw law = a.wall;
  double* __restrict const wall_xi[4] = {xw[0], xw[1], xw[2], xw[3]};
  for (long i = begin; i < end; ++i) {
    double fx = 0.0, fy = 0.0, ft_sum = 0.0, rt = 0.0, fn_sum = 0.0;
    const int own_end = start[i + 1], rev_end = rev_start[i + 1];
    for (int k = start[i]; k < own_end; ++k) {
      fx += pfx[k];
      fy += pfy[k];
      ft_sum += pft[k];
      if constexpr (Resistance) {
        rt += prt[k];
        fn_sum += pfn[k];
      }
    }
    for (int m = rev_start[i]; m < rev_end; ++m) {
      const int k = rev[m];
      fx -= pfx[k];
      fy -= pfy[k];
      ft_sum += pft[k];
      if constexpr (Resistance) {
        rt -= prt[k];
        fn_sum += pfn[k];
      }
    }
    double tq = r * ft_sum;
    // walls: left, right, bottom, top. Only particles within r + skin of a
    // wall can touch it this step or have left it since the last one (and so
    // need their history reset).
    const double xi_ = x[i], yi = y[i];
    if (xi_ < near || xi_ > W - near || yi < near || yi > H - near) {
      const std::array<double, 4> overlap = wall_overlaps(xi_, yi, r, a.box);
      for (int k = 0; k < 4; ++k) {
        const double fn = wall_contact(law, overlap[k], kWallNormals[k].nx, kWallNormals[k].ny,
                                       vx[i], vy[i], w[i], r, wall_xi[k][i], fx, fy, tq);
        if constexpr (Resistance) {
          rt += rolling_torque(a.rolling_friction, r, fn, w[i]);  // R* = r at a wall
          fn_sum += std::max(fn, 0.0);
        }
      }
    }
    if constexpr (Resistance) {
      tq += rt;
      const PlateForce plate = plate_friction(a.plate_friction, fn_sum, vx[i], vy[i], a.mass_per_dt);
      fx += plate.fx;
      fy += plate.fy;
    }
    fxo[i] = fx;
    fyo[i] = fy;
    tqo[i] = tq;
    vx[i] += h * (fx + ex[i]);
    vy[i] += h * (fy + ey[i]) - hg;
    w[i] += hi * tq;
  }
}

}  // namespace

// v += dt/2 F/m, omega += dt/2 T/I, x += dt v; track the largest
// displacement since the last neighbour build.
void Dem::kick_drift(Particles& p, double dt) {
  const long n = static_cast<long>(p.size());
  const double h = 0.5 * dt / mass_, hi = 0.5 * dt / inertia_, hg = 0.5 * dt * gravity_;
  const bool have_ref = list_.x_ref().size() == p.size();
  const double* x0 = have_ref ? list_.x_ref().data() : nullptr;
  const double* y0 = have_ref ? list_.y_ref().data() : nullptr;
  max_disp2_ = parallel_max(n, [&](long begin, long end) {
    return kick_drift_kernel(begin, end, dt, h, hi, hg, p.x.data(), p.y.data(), p.vx.data(),
                             p.vy.data(), p.omega.data(), p.fx.data(), p.fy.data(),
                             p.torque.data(), p.fx_ext.data(), p.fy_ext.data(), x0, y0);
  }, kThreadFromItems);
}

// Force of every listed pair, once per pair, into per-pair storage.
void Dem::compute_contact_forces(Particles& p, double dt) {
  const long np = static_cast<long>(list_.pair_count());
  pfx_.resize(np);
  pfy_.resize(np);
  pft_.resize(np);
  const double d = diameter_;
  const double reach = 2.0 * d + 4.0 * std::sqrt(list_.rebuild_displacement2());  // 2d + 2 skin
  const PairKernelArgs args{d, radius_, 0.25 * reach * reach * dt * dt, at_step(pair_, dt),
                            rolling_friction_};
  if (resistance()) {
    pfn_.resize(np);
    prt_.resize(np);
  }
  parallel_for(np, [&](long begin, long end) {
    const auto kernel = resistance() ? pair_force_kernel<true> : pair_force_kernel<false>;
    kernel(begin, end, args, list_.firsts(), list_.partners(), p.x.data(), p.y.data(),
           p.vx.data(), p.vy.data(), p.omega.data(), list_.history(), pfx_.data(), pfy_.data(),
           pft_.data(), pfn_.data(), prt_.data());
  }, kThreadFromItems);
}

// Per particle: pair forces in a fixed order, walls, then the second kick.
void Dem::gather_and_kick(Particles& p, double dt) {
  const long n = static_cast<long>(p.size());
  // A particle moves less than skin/2 between neighbour builds, so less than
  // the skin in one step.
  const GatherKernelArgs args{0.5 * dt / mass_,
                              0.5 * dt / inertia_,
                              0.5 * dt * gravity_,
                              radius_,
                              radius_ + 2.0 * std::sqrt(list_.rebuild_displacement2()),
                              box_,
                              at_step(wall_, dt),
                              rolling_friction_,
                              plate_friction_,
                              mass_ / dt};
  double* xw[4] = {p.xi_wall[0].data(), p.xi_wall[1].data(), p.xi_wall[2].data(),
                   p.xi_wall[3].data()};
  parallel_for(n, [&](long begin, long end) {
    const auto kernel = resistance() ? gather_kick_kernel<true> : gather_kick_kernel<false>;
    kernel(begin, end, args, list_.start_array(), list_.rev_start_array(), list_.rev_pairs(),
           pfx_.data(), pfy_.data(), pft_.data(), pfn_.data(), prt_.data(), p.x.data(),
           p.y.data(), p.vx.data(), p.vy.data(), p.omega.data(), p.fx.data(), p.fy.data(),
           p.torque.data(), p.fx_ext.data(), p.fy_ext.data(), xw);
  }, kThreadFromItems);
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
    const std::array<double, 4> ov = wall_overlaps(p.x[i], p.y[i], radius_, box_);
    for (int wl = 0; wl < 4; ++wl)
      if (ov[wl] > 0.0)
        pe += 0.5 * wall_.kn * ov[wl] * ov[wl] + 0.5 * wall_.kt * p.xi_wall[wl][i] * p.xi_wall[wl][i];
  }
  return pe;
}

double Dem::max_overlap(const Particles& p) const {
  // the closest listed pair, by squared distance (one sqrt at the end),
  // and the deepest wall overlap, as a min of its negative: min is exact
  // in any order, the same for any thread count
  const int* first = list_.firsts();
  const int* partner = list_.partners();
  const double closest2 = parallel_min(static_cast<long>(list_.pair_count()), [&](long b, long e) {
    double c = diameter_ * diameter_;
    for (long k = b; k < e; ++k) {
      const double dx = p.x[partner[k]] - p.x[first[k]], dy = p.y[partner[k]] - p.y[first[k]];
      c = std::min(c, dx * dx + dy * dy);
    }
    return c;
  });
  const double wall = -parallel_min(static_cast<long>(p.size()), [&](long b, long e) {
    double c = std::numeric_limits<double>::infinity();
    for (long i = b; i < e; ++i)
      for (double overlap : wall_overlaps(p.x[i], p.y[i], radius_, box_)) c = std::min(c, -overlap);
    return c;
  });
  const double worst = std::max(diameter_ - std::sqrt(closest2), wall);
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
    for (double overlap : wall_overlaps(p.x[i], p.y[i], radius_, box_)) out[i] += overlap > 0.0;
}

}  // namespace bubblebed
