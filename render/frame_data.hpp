// render/frame_data.hpp: owning copies of the frames of frames.hpp, for the
// output thread (a snapshot of the solver state) and for series read back.
// frame() is the view the scenes and writers take; owning() copies a view.
// An empty vector is a field not there (a null pointer in the view).
#pragma once

#include <vector>

#include "render/frames.hpp"

namespace bubblebed::render {

struct ParticleData {
  double time = 0.0, diameter = 0.0, width = 0.0, height = 0.0;
  std::vector<double> x, y, z, vx, vy, vz, omega, local_porosity, drag_x, drag_y;
  std::vector<int> id, contacts;
  ParticleFrame frame() const;
};

struct FieldData {
  double time = 0.0;
  int nx = 0, ny = 0;
  double dx = 0.0, dy = 0.0;
  std::vector<double> porosity, solids_fraction, gas_u, gas_v, pressure, beta, particle_u,
      particle_v;
  FieldFrame frame() const;
};

ParticleData owning(const ParticleFrame& f);
FieldData owning(const FieldFrame& f);

}  // namespace bubblebed::render
