// The packing stage: random insertion without overlap in the lower bed,
// then settling under gravity with no gas until the kinetic energy per
// particle falls below a threshold (MODEL.md section 1, initial state).
#pragma once

#include <cstdint>
#include <functional>

#include "solver/config/case.hpp"
#include "solver/dem/dem.hpp"
#include "solver/dem/particles.hpp"

namespace bubblebed {

// Random sequential insertion of c.particle_count discs in
// [r, W - r] x [r, h_fill - r], h_fill chosen so that the region is filled
// to c.pack_fill_fraction; reproducible from c.pack_seed. Throws CaseError
// if the discs cannot be placed.
Particles insert_random(const Case& c);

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
// below c.pack_ke_threshold (after at least c.pack_min_time). With
// c.pack_max_speed > 0 no particle moves faster than that (a quasi-static
// deposition: the bed is poured gently, not dropped). report() is
// called now and then (about every 200 steps).
SettleResult settle(const Case& c, Dem& dem, Particles& p,
                    const std::function<void(const SettleProgress&)>& report);

}  // namespace bubblebed
