// The sphere mode's particle state as a structure of arrays: one flat vector
// per component, indexed by particle (docs/model.md#the-sphere-mode).
// Monodisperse. x across the bed, y up, z across the gap between the back
// plate (z = 0) and the front plate (z = depth). The storage order is
// changed now and then (spatial sorting); `id` is the identity that stays.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace bubblebed {

struct Spheres {
  std::vector<double> x, y, z;                 // m, centre
  std::vector<double> vx, vy, vz;              // m/s
  std::vector<double> wx, wy, wz;              // rad/s, angular velocity
  std::vector<double> fx, fy, fz;              // N, contact + wall force of the last evaluation
  std::vector<double> tx, ty, tz;              // N m, contact + wall torque
  std::vector<double> fx_ext, fy_ext, fz_ext;  // N, external (gas) force, held over substeps
  // Tangential spring history with each of the six walls (spheres/slab.hpp's
  // order), its two components along the wall's tangent axes, m.
  std::vector<double> xi_wall[6][2];
  std::vector<int> id;  // identity, 0 .. n-1

  std::size_t size() const { return x.size(); }

  static constexpr std::size_t kDoubleArrays = 18 + 12;
  std::array<std::vector<double>*, kDoubleArrays> double_arrays() { return arrays_of(*this); }
  std::array<const std::vector<double>*, kDoubleArrays> double_arrays() const {
    return arrays_of(*this);
  }

  void resize(std::size_t n) {
    for (auto* v : double_arrays()) v->assign(n, 0.0);
    id.resize(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<int>(i);
  }

  // Reorder: new index k holds the particle that was at order[k].
  void permute(const int* order, std::vector<double>& scratch, std::vector<int>& iscratch) {
    const std::size_t n = size();
    scratch.resize(n);
    for (auto* v : double_arrays()) {
      for (std::size_t k = 0; k < n; ++k) scratch[k] = (*v)[order[k]];
      v->swap(scratch);
    }
    iscratch.resize(n);
    for (std::size_t k = 0; k < n; ++k) iscratch[k] = id[order[k]];
    id.swap(iscratch);
  }

 private:
  template <class Self, class Array = decltype(&std::declval<Self&>().x)>
  static std::array<Array, kDoubleArrays> arrays_of(Self& s) {
    std::array<Array, kDoubleArrays> a = {&s.x,  &s.y,  &s.z,  &s.vx,     &s.vy,     &s.vz,
                                          &s.wx, &s.wy, &s.wz, &s.fx,     &s.fy,     &s.fz,
                                          &s.tx, &s.ty, &s.tz, &s.fx_ext, &s.fy_ext, &s.fz_ext};
    for (int w = 0; w < 6; ++w)
      for (int c = 0; c < 2; ++c) a[18 + 2 * w + c] = &s.xi_wall[w][c];
    return a;
  }
};

}  // namespace bubblebed
