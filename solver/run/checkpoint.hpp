// The checkpoint file: the whole state of a packing or of a run, so that a
// restart continues it bit for bit. One layout, written and read here by
// one idiom (util/byte_stream.hpp), little-endian, version 4:
//
//   char[8] "BBCKPT\0\0", uint32 version, uint32 kind (0: discs),
//   double time, int64 step, int64 n,
//   double[8] fingerprint (diameter, density, width, height, k_n, e, f, count:
//     the slots of config/case_keys.hpp),
//   int64 size, then the case it was written with (its case file, every key),
//   n doubles each: x y vx vy omega fx fy torque fx_ext fy_ext xi_wall[0..3]
//     (positions, velocities, spins, the last contact forces that the first
//     half-kick of the next step needs, the gas forces, the wall histories),
//   n int32 ids,
//   int64 pair count m, then m records {int32 i, int32 j, double xi}
//     (the tangential histories of the pairs in contact),
//   int64 size of the run state (0 for a packing), then the run state:
//     int32 nx, ny (the gas grid), int64 CFD steps, the porosity of the last
//     step (d eps/dt), the particles' local porosity and drag (the local
//     porosity is state between kernel sums), the gas: u, v, p and their
//     previous levels, eps_old, dt_old, its step counts, the pressure level
//     and the cached pressure factor (arrays carry an int64 length),
//   uint32 CRC-32 of every byte before it (util/checksum.hpp).
// Version 3 (the same without the case and the CRC) is read too.
//
// A checkpoint made with another diameter, density, box, contact law or
// count is refused, naming the parameter; so is another version, another
// grid, a file whose checksum does not match (a flipped bit, truncated,
// extended), or one with trailing bytes; the error names the file.
// Written durably (util/durable_file.hpp): to FILE.tmp, checked and synced,
// then renamed, so a reader never sees half a file and a failed write
// leaves the last good checkpoint as it was.
#pragma once

#include <array>
#include <string>

#include "solver/dem/dem.hpp"
#include "solver/dem/particles.hpp"
#include "solver/gas/gas_solver.hpp"
#include "solver/gas/grid.hpp"
#include "solver/spheres/sphere_dem.hpp"
#include "solver/spheres/spheres.hpp"
#include "solver/util/errors.hpp"

namespace bubblebed {

// A checkpoint that cannot be used: missing, damaged, of another version,
// case or grid; names the file.
struct CheckpointError : RunFailed {
  using RunFailed::RunFailed;
};

struct CheckpointHeader {
  double time = 0.0;   // s
  long long step = 0;  // steps of the stage that wrote it (DEM steps)
};

// The case a checkpoint is written with (its case-file text, kept in the
// file) and the fingerprint a reader checks it against: the numbers a
// packing depends on, each with its key's name for the message of a
// mismatch (run/module_parameters.hpp fills it from the case).
inline constexpr int kFingerprintSize = 8;
struct CheckpointCase {
  std::string toml;
  std::array<double, kFingerprintSize> fingerprint{};
  std::array<const char*, kFingerprintSize> names{};
};

constexpr unsigned kCheckpointVersion = 4;
constexpr unsigned kUncheckedVersion = 3;  // read too: version 4 without the checksum

// What a run's checkpoint holds besides the particles (and their local
// porosity and drag, p.coupling_arrays()).
struct RunState {
  int grid_nx = 0, grid_ny = 0;
  long steps = 0;             // CFD steps
  CellField eps_previous;     // grid porosity of the last gas step
  GasSolver::State gas;
};

// run: the run state to write (nullptr: a packing).
void write_checkpoint(const std::string& path, const CheckpointCase& c, const Particles& p,
                      const Dem& dem, const CheckpointHeader& h, const RunState* run = nullptr);

// Reads into p and restores the pair histories and the step count into dem
// (whose neighbour list is rebuilt from the loaded positions). run: the
// state of a run to read, its grid and field sizes set by the caller
// (nullptr: the particles only, a run's state skipped). Throws
// CheckpointError naming the file and the first difference from c.
CheckpointHeader read_checkpoint(const std::string& path, const CheckpointCase& c, Particles& p,
                                 Dem& dem, RunState* run = nullptr);

// The sphere mode's spheres (docs/model.md#the-sphere-mode), in the same
// layout with the kind slot (after the version; 0 for discs) at 1 and the
// spheres' block in place of the discs': n doubles each of x y z, vx vy vz,
// wx wy wz, fx fy fz, tx ty tz, fx_ext fy_ext fz_ext and the two components
// of the history with each of the six walls; n int32 ids; int64 m, then m
// records {int32 i, int32 j, double xi[3]}. plane: the spheres' particles
// in the plane, whose coupling arrays (local porosity, drag) a run's state
// holds, sized by the caller for reading. A checkpoint of the other kind is
// refused.
void write_checkpoint(const std::string& path, const CheckpointCase& c, const Spheres& s,
                      const SphereDem& dem, const CheckpointHeader& h, const RunState* run,
                      const Particles& plane);
CheckpointHeader read_checkpoint(const std::string& path, const CheckpointCase& c, Spheres& s,
                                 SphereDem& dem, RunState* run, Particles& plane);

// The header alone (the file's checksum checked), whatever the case of the
// caller: time, step and the case the file was written with (its case
// file; empty for version 3).
struct CheckpointInfo {
  CheckpointHeader header;
  std::string case_toml;
};
CheckpointInfo read_checkpoint_info(const std::string& path);

}  // namespace bubblebed
