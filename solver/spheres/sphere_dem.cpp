#include "solver/spheres/sphere_dem.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "solver/laws/rolling_resistance.hpp"
#include "solver/laws/tangential_spring_3d.hpp"
#include "solver/util/parallel_for.hpp"
#include "solver/util/vec3.hpp"

namespace bubblebed {

SphereDem::SphereDem(const SphereDemParameters& p, std::size_t n)
    : radius_(0.5 * p.diameter),
      diameter_(p.diameter),
      mass_(p.mass),
      inertia_(p.inertia),
      gravity_(p.gravity),
      rolling_friction_(p.rolling_friction),
      box_(p.box),
      pair_(p.pair),
      wall_(p.wall),
      list_(p.box, p.diameter, p.skin),
      sort_cells_(p.box, p.diameter + p.skin) {
  pair_out_.reserve(out_stride() * kPairsPerSphere * n);
  saved_history_.reserve(kPairsPerSphere * n);
  list_.reserve(n, kPairsPerSphere);
  sort_cells_.reserve(n);
  for (auto* v : {&order_, &inverse_, &iscratch_}) v->reserve(n);
  scratch_.reserve(n);
}

bool SphereDem::needs_rebuild(const Spheres& s) const {
  return need_build_ || list_.reference_size() != s.size() ||
         max_disp2_ > list_.rebuild_displacement2();
}

void SphereDem::step(Spheres& s, double dt) {
  kick_drift(s, dt);
  if (step_count_ % kSortInterval == 0) {
    sort_spheres(s);
  } else if (needs_rebuild(s)) {
    list_.build(s.x.data(), s.y.data(), s.z.data(), s.size());
    max_disp2_ = 0.0;
  }
  need_build_ = false;
  compute_pair_forces(s, dt);
  gather_and_kick(s, dt);
  ++step_count_;
}

// Store the spheres in cell order, carrying the pair histories over.
void SphereDem::sort_spheres(Spheres& s) {
  const std::size_t n = s.size();
  sort_cells_.build(s.x.data(), s.y.data(), s.z.data(), n);
  order_.assign(sort_cells_.items(), sort_cells_.items() + n);
  inverse_.resize(n);
  for (std::size_t k = 0; k < n; ++k) inverse_[order_[k]] = static_cast<int>(k);
  saved_history_.clear();
  if (list_.reference_size() == n)
    for (std::size_t k = 0; k < list_.pair_count(); ++k) {
      const double xi[3] = {list_.history(0)[k], list_.history(1)[k], list_.history(2)[k]};
      if (xi[0] != 0.0 || xi[1] != 0.0 || xi[2] != 0.0)
        saved_history_.push_back(
            {inverse_[list_.firsts()[k]], inverse_[list_.partners()[k]], {xi[0], xi[1], xi[2]}});
    }
  s.permute(order_.data(), scratch_, iscratch_);
  list_.forget_history();
  list_.build(s.x.data(), s.y.data(), s.z.data(), n);
  for (const PairHistory& h : saved_history_) list_.set_history(h.i, h.j, h.xi);
  max_disp2_ = 0.0;
}

namespace {

inline Vec3 at(const double* const a[3], long i) { return {a[0][i], a[1][i], a[2][i]}; }
inline void put(double* const a[3], long i, const Vec3& v) {
  a[0][i] = v.x;
  a[1][i] = v.y;
  a[2][i] = v.z;
}
inline double& component(Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

// The arrays of the spheres a kernel reads or writes, by component.
struct SphereView {
  double* x[3];
  double* v[3];
  double* w[3];
  double* f[3];
  double* t[3];
  const double* ext[3];
};

SphereView view(Spheres& s) {
  return {
      {s.x.data(), s.y.data(), s.z.data()},    {s.vx.data(), s.vy.data(), s.vz.data()},
      {s.wx.data(), s.wy.data(), s.wz.data()}, {s.fx.data(), s.fy.data(), s.fz.data()},
      {s.tx.data(), s.ty.data(), s.tz.data()}, {s.fx_ext.data(), s.fy_ext.data(), s.fz_ext.data()}};
}

// v += dt/2 (F + F_ext)/m - dt/2 g e_y, omega += dt/2 T/I, x += dt v.
// Returns the largest squared displacement from ref (0 if ref[0] is null).
double kick_drift_kernel(long begin, long end, double dt, double h, double hi, double hg,
                         const SphereView& s, const double* const ref[3]) {
  double disp2 = 0.0;
  for (long i = begin; i < end; ++i) {
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      s.v[a][i] += h * (s.f[a][i] + s.ext[a][i]) - (a == 1 ? hg : 0.0);
      s.w[a][i] += hi * s.t[a][i];
      s.x[a][i] += dt * s.v[a][i];
      if (ref[0]) d2 += (s.x[a][i] - ref[a][i]) * (s.x[a][i] - ref[a][i]);
    }
    disp2 = std::max(disp2, d2);
  }
  return disp2;
}

struct PairKernelArgs {
  double d, r, band2;
  SteppedContactLaw law;
  double rolling_friction;  // mu_r
};

struct PairOutput {
  double* xi[3];
  double* out;  // per pair: F (3), r n x F_t (3), the rolling torque (3, Rolling)
};

inline void put_out(double* o, const Vec3& v) {
  o[0] = v.x;
  o[1] = v.y;
  o[2] = v.z;
}
inline Vec3 out_at(const double* o) { return {o[0], o[1], o[2]}; }

// Force of pairs [begin, end) on their first sphere, the torque r n x F_t
// that both receive, and with Rolling the rolling torque on the first.
template <bool Rolling>
void pair_force_kernel(long begin, long end, const PairKernelArgs& a, const int* first,
                       const int* partner, const SphereView& s, const PairOutput& o) {
  const double d = a.d, d2 = d * d, r = a.r;
  constexpr int stride = Rolling ? 9 : 6;
  for (long k = begin; k < end; ++k) {
    double* out = o.out + stride * k;
    const int i = first[k], j = partner[k];
    const Vec3 dx = at(s.x, j) - at(s.x, i), dv = at(s.v, i) - at(s.v, j);
    const double dist2 = dot(dx, dx), gap2 = dist2 - d2;
    // Apart for the whole step (as in dem/dem.cpp).
    if ((gap2 > 0.0 && gap2 * gap2 >= a.band2 * dot(dv, dv)) || dist2 == 0.0) {
      put(o.xi, k, {});
      for (int q = 0; q < stride; ++q) out[q] = 0.0;
      continue;
    }
    const double dist = std::sqrt(dist2);
    const Vec3 n = (1.0 / dist) * dx;
    const Vec3 wi = at(s.w, i), wj = at(s.w, j);
    const Vec3 slip = dv + r * cross(wi + wj, n);
    const double approach = dot(dv, n), overlap = d - dist;
    const Vec3 vt = slip - dot(slip, n) * n;
    const double fn = normal_contact_force(a.law, overlap, approach);
    Vec3 xi = at(o.xi, k), ft;
    if (overlap > 0.0)
      ft = tangential_spring_force(a.law, fn, n, vt, xi);
    else
      xi = {};
    put(o.xi, k, xi);
    put_out(out, ft - fn * n);
    put_out(out + 3, r * cross(n, ft));
    if constexpr (Rolling)
      put_out(out + 6, rolling_torque_3d(a.rolling_friction, 0.5 * r, fn, wi - wj, n));
  }
}

// Contact of a sphere with a wall; adds its force and torque, returns F_n
// (0 apart). xi: the history's two components along the wall's tangent axes.
inline double wall_contact(const SteppedContactLaw& law, double overlap, const SlabWall& wall,
                           const Vec3& v, const Vec3& w, double r, double& xi_b, double& xi_c,
                           Vec3& f, Vec3& t) {
  Vec3 n;
  component(n, wall.axis) = wall.sign;
  const double approach = dot(v, n);
  if (overlap <= -0.5 * std::fabs(approach) * law.dt) {  // apart for the whole step
    if (xi_b != 0.0 || xi_c != 0.0) xi_b = xi_c = 0.0;
    return 0.0;
  }
  const double fn = normal_contact_force(law, overlap, approach);
  f = f - fn * n;
  if (overlap <= 0.0) {
    xi_b = xi_c = 0.0;
    return fn;
  }
  const int b = (wall.axis + 1) % 3, c = (wall.axis + 2) % 3;
  const Vec3 slip = v + r * cross(w, n);
  const Vec3 vt = slip - dot(slip, n) * n;
  Vec3 xi;
  component(xi, b) = xi_b;
  component(xi, c) = xi_c;
  const Vec3 ft = tangential_spring_force(law, fn, n, vt, xi);
  xi_b = component(xi, b);
  xi_c = component(xi, c);
  f = f + ft;
  t = t + r * cross(n, ft);
  return fn;
}

struct GatherKernelArgs {
  double h, hi, hg, r, near;
  SlabGeometry box;
  SteppedContactLaw wall;
  double rolling_friction;  // mu_r
};

struct PairSums {
  const int *start, *rev_start, *rev;
  const double* out;  // as PairOutput::out
};

// Per sphere of [begin, end): its pairs in a fixed order (own pairs by
// partner, then the reverse index by first sphere), the walls, the kick.
template <bool Rolling>
void gather_kick_kernel(long begin, long end, const GatherKernelArgs& a, const PairSums& p,
                        const SphereView& s, double* const (*xw)[2]) {
  const double r = a.r, near = a.near;
  constexpr int stride = Rolling ? 9 : 6;
  for (long i = begin; i < end; ++i) {
    Vec3 f, t;
    for (int k = p.start[i]; k < p.start[i + 1]; ++k) {
      const double* o = p.out + stride * k;
      f = f + out_at(o);
      t = t + out_at(o + 3);
      if constexpr (Rolling) t = t + out_at(o + 6);
    }
    for (int m = p.rev_start[i]; m < p.rev_start[i + 1]; ++m) {
      const double* o = p.out + stride * p.rev[m];
      f = f - out_at(o);
      t = t + out_at(o + 3);
      if constexpr (Rolling) t = t - out_at(o + 6);
    }
    const Vec3 x = at(s.x, i), v = at(s.v, i), w = at(s.w, i);
    // Only spheres within r + skin of a wall can touch it this step or have
    // left it since the last (their history to reset).
    if (x.x < near || x.x > a.box.width - near || x.y < near || x.y > a.box.height - near ||
        x.z < near || x.z > a.box.depth - near) {
      const std::array<double, 6> overlap = slab_overlaps(x.x, x.y, x.z, r, a.box);
      for (int k = 0; k < 6; ++k) {
        if (overlap[k] < r - near) {  // beyond the skin of this wall: apart, no history
          if (xw[k][0][i] != 0.0 || xw[k][1][i] != 0.0) xw[k][0][i] = xw[k][1][i] = 0.0;
          continue;
        }
        const double fn = wall_contact(a.wall, overlap[k], kSlabWalls[k], v, w, r, xw[k][0][i],
                                       xw[k][1][i], f, t);
        if constexpr (Rolling) {
          Vec3 n;
          component(n, kSlabWalls[k].axis) = kSlabWalls[k].sign;
          t = t + rolling_torque_3d(a.rolling_friction, r, fn, w, n);  // R* = r at a wall
        }
      }
    }
    put(s.f, i, f);
    put(s.t, i, t);
    for (int c = 0; c < 3; ++c) {
      s.v[c][i] += a.h * (s.f[c][i] + s.ext[c][i]) - (c == 1 ? a.hg : 0.0);
      s.w[c][i] += a.hi * s.t[c][i];
    }
  }
}

}  // namespace

void SphereDem::kick_drift(Spheres& s, double dt) {
  const long n = static_cast<long>(s.size());
  const double h = 0.5 * dt / mass_, hi = 0.5 * dt / inertia_, hg = 0.5 * dt * gravity_;
  const bool have_ref = list_.reference_size() == s.size();
  const double* ref[3] = {have_ref ? list_.ref(0).data() : nullptr,
                          have_ref ? list_.ref(1).data() : nullptr,
                          have_ref ? list_.ref(2).data() : nullptr};
  const SphereView sv = view(s);
  max_disp2_ = parallel_max(
      n, [&](long b, long e) { return kick_drift_kernel(b, e, dt, h, hi, hg, sv, ref); }, 1);
}

void SphereDem::compute_pair_forces(const Spheres& s, double dt) {
  const long np = static_cast<long>(list_.pair_count());
  pair_out_.resize(out_stride() * np);
  const double reach = 2.0 * diameter_ + 4.0 * std::sqrt(list_.rebuild_displacement2());
  const PairKernelArgs args{diameter_, radius_, 0.25 * reach * reach * dt * dt, at_step(pair_, dt),
                            rolling_friction_};
  const SphereView sv = view(const_cast<Spheres&>(s));  // read only here
  const PairOutput out{{list_.history(0), list_.history(1), list_.history(2)}, pair_out_.data()};
  parallel_for(
      np,
      [&](long b, long e) {
        const auto kernel = rolling() ? pair_force_kernel<true> : pair_force_kernel<false>;
        kernel(b, e, args, list_.firsts(), list_.partners(), sv, out);
      },
      1);
}

void SphereDem::gather_and_kick(Spheres& s, double dt) {
  const long n = static_cast<long>(s.size());
  const GatherKernelArgs args{0.5 * dt / mass_,
                              0.5 * dt / inertia_,
                              0.5 * dt * gravity_,
                              radius_,
                              radius_ + 2.0 * std::sqrt(list_.rebuild_displacement2()),
                              box_,
                              at_step(wall_, dt),
                              rolling_friction_};
  const PairSums sums{list_.start_array(), list_.rev_start_array(), list_.rev_pairs(),
                      pair_out_.data()};
  double* xw[6][2];
  for (int k = 0; k < 6; ++k)
    for (int c = 0; c < 2; ++c) xw[k][c] = s.xi_wall[k][c].data();
  const SphereView sv = view(s);
  parallel_for(
      n,
      [&](long b, long e) {
        const auto kernel = rolling() ? gather_kick_kernel<true> : gather_kick_kernel<false>;
        kernel(b, e, args, sums, sv, xw);
      },
      1);
}

double SphereDem::kinetic_energy(const Spheres& s) const {
  double ke = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    ke += 0.5 * mass_ * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]) +
          0.5 * inertia_ * (s.wx[i] * s.wx[i] + s.wy[i] * s.wy[i] + s.wz[i] * s.wz[i]);
  return ke;
}

double SphereDem::potential_energy(const Spheres& s) const {
  double pe = 0.0;
  const int* first = list_.firsts();
  const int* partner = list_.partners();
  for (std::size_t k = 0; k < list_.pair_count(); ++k) {
    const int i = first[k], j = partner[k];
    const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i], dz = s.z[j] - s.z[i];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (dist >= diameter_) continue;
    double xi2 = 0.0;
    for (int c = 0; c < 3; ++c) xi2 += list_.history(c)[k] * list_.history(c)[k];
    pe += 0.5 * pair_.kn * (diameter_ - dist) * (diameter_ - dist) + 0.5 * pair_.kt * xi2;
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    pe += mass_ * gravity_ * s.y[i];
    const std::array<double, 6> ov = slab_overlaps(s.x[i], s.y[i], s.z[i], radius_, box_);
    for (int w = 0; w < 6; ++w)
      if (ov[w] > 0.0)
        pe += 0.5 * wall_.kn * ov[w] * ov[w] + 0.5 * wall_.kt *
                                                   (s.xi_wall[w][0][i] * s.xi_wall[w][0][i] +
                                                    s.xi_wall[w][1][i] * s.xi_wall[w][1][i]);
  }
  return pe;
}

double SphereDem::max_overlap(const Spheres& s) const {
  double closest2 = diameter_ * diameter_, wall = -std::numeric_limits<double>::infinity();
  const int* first = list_.firsts();
  const int* partner = list_.partners();
  for (std::size_t k = 0; k < list_.pair_count(); ++k) {
    const int i = first[k], j = partner[k];
    const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i], dz = s.z[j] - s.z[i];
    closest2 = std::min(closest2, dx * dx + dy * dy + dz * dz);
  }
  for (std::size_t i = 0; i < s.size(); ++i)
    for (double ov : slab_overlaps(s.x[i], s.y[i], s.z[i], radius_, box_))
      wall = std::max(wall, ov);
  return std::max(diameter_ - std::sqrt(closest2), wall);
}

}  // namespace bubblebed
