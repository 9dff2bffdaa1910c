// Versioned binary checkpoint of the particle state: positions, velocities,
// angular velocities, the last contact forces (the first half-kick of the
// next step needs them), the wall and pair tangential histories, the time
// and step, and the case parameters the state depends on (a checkpoint
// made with another diameter, say, is refused on loading).
//
// Layout (little-endian, version 1):
//   char[8] "BBCKPT\0\0", uint32 version, uint32 reserved,
//   double time, int64 step, int64 n,
//   double[8] fingerprint (diameter, density, width, height, k_n, e, f, count),
//   n doubles each: x y vx vy omega fx fy torque fx_ext fy_ext xi_wall[0..3],
//   n int32 ids,
//   int64 pair count m, then m records {int32 i, int32 j, double xi},
//   (version 2) int64 payload size, payload bytes: the rest of a run's
//   state (gas, coupling; simulation.cpp), empty for a packing.
// Version 1 files (no payload) are read as well.
// Written to FILE.tmp and renamed, so a reader never sees half a file.
#pragma once

#include <string>

#include "solver/config/case.hpp"
#include "solver/dem/dem.hpp"
#include "solver/dem/particles.hpp"

namespace bubblebed {

struct CheckpointHeader {
  double time = 0.0;   // s
  long long step = 0;  // steps of the stage that wrote it
};

constexpr unsigned kCheckpointVersion = 2;

void write_checkpoint(const std::string& path, const Case& c, const Particles& p,
                      const Dem& dem, const CheckpointHeader& h,
                      const std::string& payload = std::string());

// Reads into p and restores the pair histories and the step count into dem
// (whose neighbour list is rebuilt from the loaded positions). Throws std::runtime_error on a bad
// magic, version, size or a case mismatch, naming the first difference.
// The payload (if any) goes to *payload.
CheckpointHeader read_checkpoint(const std::string& path, const Case& c, Particles& p, Dem& dem,
                                 std::string* payload = nullptr);

}  // namespace bubblebed
