// render/frames.hpp: what render/ reads from the solver, as plain views.
//
// The solver (or a reader of saved series) fills these with pointers to its
// own arrays; render/ copies what it needs and never keeps the pointers. A
// null pointer means "not asked for": that field is not copied, written or
// drawn. Units are SI throughout.
#pragma once

#include <cstddef>

namespace bubblebed::render {

// Particles at one instant; every array has n entries, in storage order.
struct ParticleFrame {
  double time = 0.0;      // simulated time [s]
  std::size_t n = 0;      // number of particles
  double diameter = 0.0;  // [m], the same for all
  double width = 0.0;     // bed walls at x = 0, x = width [m]
  double height = 0.0;    // floor at y = 0, top at y = height [m]
  const double* x = nullptr;               // centre [m]
  const double* y = nullptr;               // centre [m]
  const double* vx = nullptr;              // velocity [m/s]
  const double* vy = nullptr;              // velocity [m/s]
  const double* omega = nullptr;           // angular velocity about z [rad/s]
  const double* local_porosity = nullptr;  // eps at the particle [-]
  const double* drag_x = nullptr;          // gas force on the particle [N]
  const double* drag_y = nullptr;          // gas force on the particle [N]
  const int* id = nullptr;                 // the particle's permanent id
  const int* contacts = nullptr;           // number of contacts [-]
  // The sphere mode's (docs/model.md#the-sphere-mode); null for discs (0).
  const double* z = nullptr;   // centre across the gap, from the back plate [m]
  const double* vz = nullptr;  // velocity across the gap [m/s]
};

// Cell-centred fields of the nx x ny grid over [0, nx dx] x [0, ny dy];
// each array has nx * ny entries, cell (i, j) at i + nx j (i fastest).
struct FieldFrame {
  double time = 0.0;  // simulated time [s]
  int nx = 0, ny = 0;
  double dx = 0.0, dy = 0.0;                // cell size [m]
  const double* porosity = nullptr;         // grid porosity eps_g [-]
  const double* solids_fraction = nullptr;  // 1 - eps_g or eps_s [-]
  const double* gas_u = nullptr;            // gas velocity at centres [m/s]
  const double* gas_v = nullptr;            // gas velocity at centres [m/s]
  const double* pressure = nullptr;         // [Pa]
  const double* beta = nullptr;             // interphase momentum coefficient [kg/(m3 s)]
  const double* particle_u = nullptr;       // mean particle velocity [m/s]
  const double* particle_v = nullptr;       // mean particle velocity [m/s]
};

}  // namespace bubblebed::render
