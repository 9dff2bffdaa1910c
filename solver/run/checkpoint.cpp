#include "solver/run/checkpoint.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace bubblebed {
namespace {

constexpr char kMagic[8] = {'B', 'B', 'C', 'K', 'P', 'T', 0, 0};
constexpr const char* kFingerprintNames[8] = {"particle_diameter", "particle_density",
                                              "domain_width",      "domain_height",
                                              "spring_stiffness",  "restitution",
                                              "friction",          "particle_count"};

std::array<double, 8> fingerprint(const Case& c) {
  return {c.particle_diameter, c.particle_density, c.domain_width, c.domain_height,
          c.spring_stiffness, c.restitution, c.friction, static_cast<double>(c.particle_count)};
}

template <class T>
void put(std::ofstream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void get(std::ifstream& in, T& v, const std::string& path) {
  if (!in.read(reinterpret_cast<char*>(&v), sizeof(T)))
    throw std::runtime_error("checkpoint " + path + ": file ends early (truncated?)");
}

}  // namespace

void write_checkpoint(const std::string& path, const Case& c, const Particles& p,
                      const Dem& dem, const CheckpointHeader& h, const std::string& payload) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write checkpoint " + tmp);
    out.write(kMagic, sizeof kMagic);
    put(out, static_cast<std::uint32_t>(kCheckpointVersion));
    put(out, static_cast<std::uint32_t>(0));
    put(out, h.time);
    put(out, static_cast<std::int64_t>(h.step));
    put(out, static_cast<std::int64_t>(p.size()));
    for (double f : fingerprint(c)) put(out, f);
    for (const auto* a : p.double_arrays())
      out.write(reinterpret_cast<const char*>(a->data()),
                static_cast<std::streamsize>(a->size() * sizeof(double)));
    out.write(reinterpret_cast<const char*>(p.id.data()),
              static_cast<std::streamsize>(p.id.size() * sizeof(int)));
    const NeighbourList& nl = dem.neighbours();
    std::int64_t m = 0;
    for (std::size_t k = 0; k < nl.pair_count(); ++k) m += nl.history()[k] != 0.0;
    put(out, m);
    for (std::size_t k = 0; k < nl.pair_count(); ++k) {
      if (nl.history()[k] == 0.0) continue;
      put(out, static_cast<std::int32_t>(nl.first_of(k)));
      put(out, static_cast<std::int32_t>(nl.partner(k)));
      put(out, nl.history()[k]);
    }
    put(out, static_cast<std::int64_t>(payload.size()));
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    out.flush();
    if (!out) throw std::runtime_error("error writing checkpoint " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

CheckpointHeader read_checkpoint(const std::string& path, const Case& c, Particles& p, Dem& dem,
                                 std::string* payload) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open checkpoint " + path);
  char magic[8];
  get(in, magic, path);
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw std::runtime_error("checkpoint " + path + ": not a bubblebed checkpoint");
  std::uint32_t version = 0, reserved = 0;
  get(in, version, path);
  get(in, reserved, path);
  if (version != kCheckpointVersion && version != 1) {
    std::ostringstream msg;
    msg << "checkpoint " << path << ": version " << version << ", this build reads version "
        << kCheckpointVersion;
    throw std::runtime_error(msg.str());
  }
  CheckpointHeader h;
  std::int64_t step = 0, n = 0;
  get(in, h.time, path);
  get(in, step, path);
  get(in, n, path);
  h.step = step;
  const auto expected = fingerprint(c);
  for (int q = 0; q < 8; ++q) {
    double v = 0.0;
    get(in, v, path);
    if (v != expected[q]) {
      std::ostringstream msg;
      msg << "checkpoint " << path << " was made with " << kFingerprintNames[q] << " = " << v
          << ", the case has " << expected[q] << "; pack again (bubblebed pack)";
      throw std::runtime_error(msg.str());
    }
  }
  p.resize(static_cast<std::size_t>(n));
  for (auto* a : p.double_arrays())
    if (!in.read(reinterpret_cast<char*>(a->data()),
                 static_cast<std::streamsize>(a->size() * sizeof(double))))
      throw std::runtime_error("checkpoint " + path + ": file ends early (truncated?)");
  if (!in.read(reinterpret_cast<char*>(p.id.data()),
               static_cast<std::streamsize>(p.id.size() * sizeof(int))))
    throw std::runtime_error("checkpoint " + path + ": file ends early (truncated?)");
  dem.neighbours().forget_history();
  dem.neighbours().build(p.x.data(), p.y.data(), p.size());
  dem.set_step_count(h.step);
  std::int64_t m = 0;
  get(in, m, path);
  for (std::int64_t q = 0; q < m; ++q) {
    std::int32_t i = 0, j = 0;
    double xi = 0.0;
    get(in, i, path);
    get(in, j, path);
    get(in, xi, path);
    if (!dem.neighbours().set_history(i, j, xi))
      throw std::runtime_error("checkpoint " + path + ": contact history of a pair not in contact");
  }
  std::string bytes;
  if (version >= 2) {
    std::int64_t size = 0;
    get(in, size, path);
    if (size < 0 || size > (std::int64_t{1} << 34))
      throw std::runtime_error("checkpoint " + path + ": bad payload size");
    bytes.resize(static_cast<std::size_t>(size));
    if (size > 0 && !in.read(bytes.data(), size))
      throw std::runtime_error("checkpoint " + path + ": file ends early (truncated?)");
  }
  if (payload) *payload = std::move(bytes);
  if (in.peek() != std::char_traits<char>::eof())
    throw std::runtime_error("checkpoint " + path + ": trailing bytes after the state "
                             "(written by another version?)");
  return h;
}

}  // namespace bubblebed
