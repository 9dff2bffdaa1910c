// The packing stage: random insertion without overlap in the lower bed,
// then settling under gravity with no gas until the kinetic energy per
// particle falls below a threshold (docs/model.md#the-bed).
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>

#include "solver/dem/dem.hpp"
#include "solver/dem/particles.hpp"
#include "solver/util/errors.hpp"

namespace bubblebed {

// What the packing is given (run/module_parameters.hpp maps a Case to it).
struct PackingParameters {
  int count;                // particles
  double diameter;          // m
  double width, height;     // m, the bed
  std::uint64_t seed;       // random insertion
  double fill_fraction;     // -, area fraction of the insertion region
  double ke_threshold;      // J, settled below this kinetic energy per particle
  double max_speed;         // m/s, speed cap while settling, 0 = none
  double min_time;          // s, settle at least this long
  double max_time;          // s, give up after this
  double dt;                // s, the DEM step
};

// A packing that cannot be placed (names the option to change): the
// case's packing keys are wrong for its bed.
struct PackingError : BadInput {
  using BadInput::BadInput;
};

// Random sequential insertion of `count` discs in [r, W - r] x
// [r, h_fill - r], h_fill chosen so that the region is filled to
// fill_fraction; reproducible from the seed. Throws PackingError if the
// discs cannot be placed.
Particles insert_random(const PackingParameters& c);

struct SettleProgress {
  double time;                 // s, simulated
  double kinetic_per_particle; // J
  long steps;
};

struct SettleResult {
  double time;                  // s, simulated settling time
  long steps;
  double kinetic_per_particle;  // J, at the end
  bool settled;                 // false if pack_max_time was reached first
};

// Settle p under gravity with dem until the kinetic energy per particle is
// below ke_threshold (after at least min_time). With max_speed > 0 no
// particle moves faster than that (a quasi-static deposition: the bed is
// poured gently, not dropped). report() is called now and then (about
// every 200 steps).
SettleResult settle(const PackingParameters& c, Dem& dem, Particles& p,
                    const std::function<void(const SettleProgress&)>& report);

// settle()'s loop for any engine and state (the discs', the spheres'):
// cap(state, max_speed) after each step when max_speed > 0.
template <class Engine, class State, class Cap>
SettleResult settle_loop(const PackingParameters& c, Engine& dem, State& p, Cap cap,
                         const std::function<void(const SettleProgress&)>& report) {
  const long check_every = 200;
  const double n = static_cast<double>(p.size());
  SettleResult res{0.0, 0, 0.0, false};
  for (;;) {
    for (long s = 0; s < check_every; ++s) {
      dem.step(p, c.dt);
      if (c.max_speed > 0.0) cap(p, c.max_speed);
    }
    res.steps += check_every;
    res.time = res.steps * c.dt;
    res.kinetic_per_particle = dem.kinetic_energy(p) / n;
    if (report) report({res.time, res.kinetic_per_particle, res.steps});
    if (res.time >= c.min_time && res.kinetic_per_particle < c.ke_threshold) {
      res.settled = true;
      return res;
    }
    if (res.time >= c.max_time) return res;
  }
}

}  // namespace bubblebed
