// render/series_reader.hpp: reading saved series back (re-rendering a run).
//
// read_pvd() parses a .pvd with VTK's XML parser; load_particles() and
// load_fields() read one .vtu / .vti with VTK's readers into owning arrays
// whose frame() is the view the scenes and writers take. An array absent
// from the file gives a null pointer in the frame.
#pragma once

#include <string>
#include <vector>

#include "render/frames.hpp"
#include "render/series_writer.hpp"

namespace bubblebed::render {

// The entries in file order; throws std::runtime_error on a file that is
// not a VTK collection. File names are as written (relative to the .pvd).
std::vector<SeriesEntry> read_pvd(const std::string& pvd_path);

struct ParticleData {
  double time = 0.0, diameter = 0.0, width = 0.0, height = 0.0;
  std::vector<double> x, y, vx, vy, omega, local_porosity, drag_x, drag_y;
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

// Time and bed size come from the files' field data (TimeValue, bed_size).
ParticleData load_particles(const std::string& vtu_path);
FieldData load_fields(const std::string& vti_path);

}  // namespace bubblebed::render
