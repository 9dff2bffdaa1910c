// Particle state as a structure of arrays: one flat vector per quantity,
// indexed by particle. Monodisperse (one diameter and mass per Case).
// The storage order is changed now and then (spatial sorting, for cache and
// thread locality); `id` is the particle's identity that stays.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace bubblebed {

struct Particles {
  std::vector<double> x, y;          // m, centre
  std::vector<double> vx, vy;        // m/s
  std::vector<double> omega;         // rad/s, about +z
  std::vector<double> fx, fy;        // N, contact + wall force of the last evaluation
  std::vector<double> torque;        // N m, contact + wall torque
  std::vector<double> fx_ext, fy_ext;  // N, external (gas) force, held over DEM substeps
  // Tangential spring history of each particle with the four walls
  // (left, right, bottom, top), m.
  std::vector<double> xi_wall[4];
  std::vector<int> id;               // identity, 0 .. n-1
  // Coupling results kept per particle (not DEM state, not in the particle
  // checkpoint): the local porosity of eq (3) and the drag of eq (4).
  std::vector<double> local_porosity;  // -
  std::vector<double> drag_x, drag_y;  // N

  std::size_t size() const { return x.size(); }

  // Every per-particle double array, for loops over the whole state.
  std::array<std::vector<double>*, 14> double_arrays() {
    return {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &fx_ext, &fy_ext,
            &xi_wall[0], &xi_wall[1], &xi_wall[2], &xi_wall[3]};
  }
  std::array<const std::vector<double>*, 14> double_arrays() const {
    return {&x, &y, &vx, &vy, &omega, &fx, &fy, &torque, &fx_ext, &fy_ext,
            &xi_wall[0], &xi_wall[1], &xi_wall[2], &xi_wall[3]};
  }

  std::array<std::vector<double>*, 3> coupling_arrays() {
    return {&local_porosity, &drag_x, &drag_y};
  }
  std::array<const std::vector<double>*, 3> coupling_arrays() const {
    return {&local_porosity, &drag_x, &drag_y};
  }

  void resize(std::size_t n) {
    for (auto* v : double_arrays()) v->assign(n, 0.0);
    for (auto* v : coupling_arrays()) v->assign(n, 0.0);
    id.resize(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<int>(i);
  }

  // Reorder: new index k holds the particle that was at order[k].
  // scratch is resized to n and reused.
  void permute(const int* order, std::vector<double>& scratch, std::vector<int>& iscratch) {
    const std::size_t n = size();
    scratch.resize(n);
    const auto reorder = [&](std::vector<double>* v) {
      if (v->size() != n) return;
      for (std::size_t k = 0; k < n; ++k) scratch[k] = (*v)[order[k]];
      v->swap(scratch);
    };
    for (auto* v : double_arrays()) reorder(v);
    for (auto* v : coupling_arrays()) reorder(v);
    iscratch.resize(n);
    for (std::size_t k = 0; k < n; ++k) iscratch[k] = id[order[k]];
    id.swap(iscratch);
  }
};

}  // namespace bubblebed
