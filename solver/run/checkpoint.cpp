#include "solver/run/checkpoint.hpp"

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "solver/spheres/sphere_neighbour_list.hpp"
#include "solver/util/byte_stream.hpp"
#include "solver/util/checksum.hpp"
#include "solver/util/durable_file.hpp"

namespace bubblebed {
namespace {

constexpr char kMagic[8] = {'B', 'B', 'C', 'K', 'P', 'T', 0, 0};
// The particles' kind, in the slot after the version.
constexpr std::uint32_t kDiscs = 0, kSpheres = 1;
std::string kind_name(std::uint32_t kind) {
  return kind == kDiscs ? "discs" : kind == kSpheres ? "spheres" : "particles of an unknown kind";
}
// The run state after its grid: the same list for writing and reading.
template <class Stream, class State, class Particles>
void transfer_run_state(Stream& io, State& s, Particles& p) {
  io.value(s.steps);
  io.array(s.eps_previous.data(), s.eps_previous.size());
  for (auto* a : p.coupling_arrays()) io.vector(*a);
  auto& g = s.gas;
  for (auto* f : {&g.u, &g.u_old}) io.array(f->data(), f->size());
  for (auto* f : {&g.v, &g.v_old}) io.array(f->data(), f->size());
  for (auto* f : {&g.p, &g.p_old, &g.eps_old}) io.array(f->data(), f->size());
  io.value(g.dt_old);
  io.value(g.steps);
  io.value(g.steps_since_reset);
  io.value(g.pressure_mean);
  io.vector(g.pressure.diag);
  io.vector(g.pressure.off);
  io.vector(g.pressure.coupling);
  io.value(g.pressure.stale);
}

// The fields after those of transfer_run_state(), which a state written
// before they existed lacks: a reader takes them only if bytes are left.
template <class Stream, class State>
void transfer_run_state_tail(Stream& io, State& s) {
  io.value(s.gas.plenum_pressure);
}

std::string run_state_bytes(const RunState& run, const Particles& p) {
  ByteWriter w;
  w.value(static_cast<std::int32_t>(run.grid_nx));
  w.value(static_cast<std::int32_t>(run.grid_ny));
  transfer_run_state(w, run, p);
  transfer_run_state_tail(w, run);
  return w.str();
}

void read_run_state(ByteReader& r, const std::string& path, RunState& run, Particles& p) {
  const int nx = r.get<std::int32_t>(), ny = r.get<std::int32_t>();
  if (nx != run.grid_nx || ny != run.grid_ny) {
    std::ostringstream m;
    m << "checkpoint " << path << " was made on a " << nx << " x " << ny << " grid, the case has "
      << run.grid_nx << " x " << run.grid_ny << " (grid_nx, grid_ny)";
    throw CheckpointError(m.str());
  }
  transfer_run_state(r, run, p);
  if (!r.at_end()) transfer_run_state_tail(r, run);  // else no plenum: its pressure stays 0
  for (const auto* a : p.coupling_arrays())
    if (a->size() != p.size()) throw TruncatedBytes("a particle array of another size");
}

// An int64 length and that many bytes (ByteWriter::bytes).
std::string read_bytes(ByteReader& r) {
  const auto size = r.get<std::int64_t>();
  if (size < 0 || static_cast<std::size_t>(size) > r.left())
    throw TruncatedBytes("file ends early (truncated?)");
  std::string b(static_cast<std::size_t>(size), '\0');
  r.raw(b.data(), b.size());
  return b;
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError("cannot open checkpoint " + path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The version after the magic; versions 3 (no checksum) and 4 are read.
// kind: the slot after it, the particles' kind (0 discs, 1 spheres).
unsigned check_version(ByteReader& r, const std::string& path, std::uint32_t* kind = nullptr) {
  char magic[8];
  r.raw(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw CheckpointError("checkpoint " + path + ": not a bubblebed checkpoint");
  const auto version = r.get<std::uint32_t>();
  const auto k = r.get<std::uint32_t>();
  if (kind) *kind = k;
  if (version != kCheckpointVersion && version != kUncheckedVersion) {
    std::ostringstream msg;
    msg << "checkpoint " << path << " is version " << version << " (written by "
        << (version < kCheckpointVersion ? "an older" : "a newer")
        << " bubblebed); this build reads versions " << kUncheckedVersion << " and "
        << kCheckpointVersion << " only: pack again (bubblebed pack) or run again";
    throw CheckpointError(msg.str());
  }
  return version;
}

// The bytes before the trailing CRC-32 of a version-4 file, checked.
std::string_view checked_body(const std::string& bytes, const std::string& path) {
  if (bytes.size() < 4) throw TruncatedBytes("file ends early (truncated?)");
  const std::string_view body(bytes.data(), bytes.size() - 4);
  std::uint32_t stored;
  std::memcpy(&stored, bytes.data() + body.size(), 4);
  if (crc32_of(body) != stored)
    throw CheckpointError("checkpoint " + path +
                             " is damaged: its checksum does not match its contents (changed, "
                             "truncated or extended after it was written); not used");
  return body;
}

void check_fingerprint(ByteReader& r, const std::string& path, const CheckpointCase& c) {
  const auto& expected = c.fingerprint;
  for (int q = 0; q < kFingerprintSize; ++q) {
    const double v = r.get<double>();
    if (v != expected[q]) {
      std::ostringstream msg;
      msg << "checkpoint " << path << " was made with " << c.names[q] << " = " << v
          << ", the case has " << expected[q] << "; pack again (bubblebed pack)";
      throw CheckpointError(msg.str());
    }
  }
}

// The checked contents of a file (the bytes before a version-4 file's CRC)
// and its version.
std::string checked_contents(const std::string& path, unsigned& version) {
  const std::string bytes = file_bytes(path);
  ByteReader head(bytes);
  version = check_version(head, path);
  return version == kCheckpointVersion ? std::string(checked_body(bytes, path)) : bytes;
}

// The header: version, time, step, count, fingerprint (checked against c
// unless null) and, from version 4, the case text.
CheckpointHeader read_header(ByteReader& r, const std::string& path, const CheckpointCase* c,
                             std::int64_t& n, std::string& case_toml,
                             std::uint32_t expected_kind = kDiscs) {
  std::uint32_t kind = 0;
  const unsigned version = check_version(r, path, &kind);
  if (c && kind != expected_kind)
    throw CheckpointError("checkpoint " + path + " holds " + kind_name(kind) +
                          ", the case has " + kind_name(expected_kind) +
                          " (particles); pack again (bubblebed pack)");
  CheckpointHeader h;
  h.time = r.get<double>();
  h.step = r.get<std::int64_t>();
  n = r.get<std::int64_t>();
  if (c)
    check_fingerprint(r, path, *c);
  else
    for (int q = 0; q < kFingerprintSize; ++q) r.get<double>();
  if (version == kCheckpointVersion) case_toml = read_bytes(r);
  return h;
}

CheckpointHeader read_particles(ByteReader& r, const std::string& path, const CheckpointCase& c,
                                Particles& p, Dem& dem) {
  std::int64_t n = 0;
  std::string case_toml;
  const CheckpointHeader h = read_header(r, path, &c, n, case_toml);
  if (n < 0 || static_cast<std::size_t>(n) > r.left() / sizeof(double))
    throw TruncatedBytes("file ends early (truncated?)");
  p.resize(static_cast<std::size_t>(n));
  for (auto* a : p.double_arrays()) r.raw(a->data(), a->size());
  r.raw(p.id.data(), p.id.size());
  dem.neighbours().forget_history();
  dem.neighbours().build(p.x.data(), p.y.data(), p.size());
  dem.set_step_count(h.step);
  const auto m = r.get<std::int64_t>();
  for (std::int64_t q = 0; q < m; ++q) {
    const auto i = r.get<std::int32_t>(), j = r.get<std::int32_t>();
    const auto xi = r.get<double>();
    if (!dem.neighbours().set_history(i, j, xi))
      throw CheckpointError("checkpoint " + path + ": contact history of a pair not in contact");
  }
  return h;
}

}  // namespace

namespace {

// The head of a file: magic, version, kind, time, step, count, fingerprint,
// the case's text.
void write_head(ByteWriter& w, std::uint32_t kind, const CheckpointCase& c,
                const CheckpointHeader& h, std::size_t n) {
  w.raw(kMagic, sizeof kMagic);
  w.value(static_cast<std::uint32_t>(kCheckpointVersion));
  w.value(kind);
  w.value(h.time);
  w.value(static_cast<std::int64_t>(h.step));
  w.value(static_cast<std::int64_t>(n));
  for (double f : c.fingerprint) w.value(f);
  w.bytes(c.toml);
}

// The tail: the run state (with the coupling arrays of p) and the CRC; the
// file written durably.
void write_tail(ByteWriter& w, const std::string& path, const RunState* run, const Particles& p) {
  w.bytes(run ? run_state_bytes(*run, p) : std::string());
  w.value(crc32_of(w.str()));
  write_file_durably(path, w.str(), "checkpoint");
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointCase& c, const Particles& p,
                      const Dem& dem, const CheckpointHeader& h, const RunState* run) {
  ByteWriter w;
  write_head(w, kDiscs, c, h, p.size());
  for (const auto* a : p.double_arrays()) w.raw(a->data(), a->size());
  w.raw(p.id.data(), p.id.size());
  const NeighbourList& nl = dem.neighbours();
  std::int64_t m = 0;
  for (std::size_t k = 0; k < nl.pair_count(); ++k) m += nl.history()[k] != 0.0;
  w.value(m);
  for (std::size_t k = 0; k < nl.pair_count(); ++k) {
    if (nl.history()[k] == 0.0) continue;
    w.value(static_cast<std::int32_t>(nl.first_of(k)));
    w.value(static_cast<std::int32_t>(nl.partner(k)));
    w.value(nl.history()[k]);
  }
  write_tail(w, path, run, p);
}

namespace {

// A file's checked contents: its head and particles read by `particles`,
// then the run state into run (with the coupling arrays of p).
template <class ReadParticles>
CheckpointHeader read_file(const std::string& path, RunState* run, Particles& p,
                           ReadParticles particles) {
  try {
    unsigned version = 0;
    const std::string body = checked_contents(path, version);
    ByteReader r(body);
    const CheckpointHeader h = particles(r);
    const std::string state = read_bytes(r);
    if (!r.at_end())
      throw CheckpointError("checkpoint " + path + ": trailing bytes after the state "
                               "(written by another version?)");
    if (run) {
      if (state.empty())
        throw CheckpointError("checkpoint " + path + " holds a packing, not a run");
      ByteReader s(state);
      read_run_state(s, path, *run, p);
      if (!s.at_end())
        throw CheckpointError("checkpoint " + path + ": trailing run-state bytes");
    }
    return h;
  } catch (const TruncatedBytes& e) {
    throw CheckpointError("checkpoint " + path + ": " + e.what());
  }
}

CheckpointHeader read_spheres(ByteReader& r, const std::string& path, const CheckpointCase& c,
                              Spheres& s, SphereDem& dem) {
  std::int64_t n = 0;
  std::string case_toml;
  const CheckpointHeader h = read_header(r, path, &c, n, case_toml, kSpheres);
  if (n < 0 || static_cast<std::size_t>(n) > r.left() / sizeof(double))
    throw TruncatedBytes("file ends early (truncated?)");
  s.resize(static_cast<std::size_t>(n));
  for (auto* a : s.double_arrays()) r.raw(a->data(), a->size());
  r.raw(s.id.data(), s.id.size());
  SphereNeighbourList& list = dem.neighbours();
  list.forget_history();
  list.build(s.x.data(), s.y.data(), s.z.data(), s.size());
  dem.set_step_count(h.step);
  const auto m = r.get<std::int64_t>();
  for (std::int64_t q = 0; q < m; ++q) {
    const auto i = r.get<std::int32_t>(), j = r.get<std::int32_t>();
    double xi[3];
    for (double& x : xi) x = r.get<double>();
    if (!list.set_history(i, j, xi))
      throw CheckpointError("checkpoint " + path + ": contact history of a pair not in contact");
  }
  return h;
}

}  // namespace

CheckpointHeader read_checkpoint(const std::string& path, const CheckpointCase& c, Particles& p,
                                 Dem& dem, RunState* run) {
  return read_file(path, run, p, [&](ByteReader& r) { return read_particles(r, path, c, p, dem); });
}

void write_checkpoint(const std::string& path, const CheckpointCase& c, const Spheres& s,
                      const SphereDem& dem, const CheckpointHeader& h, const RunState* run,
                      const Particles& plane) {
  ByteWriter w;
  write_head(w, kSpheres, c, h, s.size());
  for (const auto* a : s.double_arrays()) w.raw(a->data(), a->size());
  w.raw(s.id.data(), s.id.size());
  const SphereNeighbourList& list = dem.neighbours();
  const auto in_contact = [&](std::size_t k) {
    return list.history(0)[k] != 0.0 || list.history(1)[k] != 0.0 || list.history(2)[k] != 0.0;
  };
  std::int64_t m = 0;
  for (std::size_t k = 0; k < list.pair_count(); ++k) m += in_contact(k);
  w.value(m);
  for (std::size_t k = 0; k < list.pair_count(); ++k) {
    if (!in_contact(k)) continue;
    w.value(static_cast<std::int32_t>(list.firsts()[k]));
    w.value(static_cast<std::int32_t>(list.partners()[k]));
    for (int a = 0; a < 3; ++a) w.value(list.history(a)[k]);
  }
  write_tail(w, path, run, plane);
}

CheckpointHeader read_checkpoint(const std::string& path, const CheckpointCase& c, Spheres& s,
                                 SphereDem& dem, RunState* run, Particles& plane) {
  return read_file(path, run, plane,
                   [&](ByteReader& r) { return read_spheres(r, path, c, s, dem); });
}

CheckpointInfo read_checkpoint_info(const std::string& path) {
  try {
    unsigned version = 0;
    const std::string body = checked_contents(path, version);
    ByteReader r(body);
    std::int64_t n = 0;
    CheckpointInfo info;
    info.header = read_header(r, path, nullptr, n, info.case_toml);
    return info;
  } catch (const TruncatedBytes& e) {
    throw CheckpointError("checkpoint " + path + ": " + e.what());
  }
}

}  // namespace bubblebed
