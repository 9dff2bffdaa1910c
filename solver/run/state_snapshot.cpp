#include "solver/run/state_snapshot.hpp"

#include "solver/coupling/gas_interpolation.hpp"

namespace bubblebed {

void cell_centres(int nx, int ny, double width, double height, std::vector<double>& x,
                  std::vector<double>& y) {
  x.clear();
  y.clear();
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      x.push_back((i + 0.5) * width / nx);
      y.push_back((j + 0.5) * height / ny);
    }
}

StateSnapshot take_snapshot(const Simulation& sim, const std::vector<double>& sample_x,
                            const std::vector<double>& sample_y) {
  const Particles& p = sim.particles();
  StateSnapshot s;
  s.time = sim.time();
  s.x.resize(p.size());
  s.y.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    s.x[static_cast<std::size_t>(p.id[k])] = p.x[k];
    s.y[static_cast<std::size_t>(p.id[k])] = p.y[k];
  }
  const std::size_t n = sample_x.size();
  s.gas_u.resize(n);
  s.gas_v.resize(n);
  std::vector<double> dpdx(n), dpdy(n);
  interpolate_gas(sim.grid(), sim.gas().u(), sim.gas().v(), sim.gas().p(), sample_x.data(),
                  sample_y.data(), n, {s.gas_u.data(), s.gas_v.data(), dpdx.data(), dpdy.data()});
  return s;
}

}  // namespace bubblebed
