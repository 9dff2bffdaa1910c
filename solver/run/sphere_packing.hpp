// The sphere mode's packing stage (docs/model.md#the-sphere-mode): the discs'
// (run/packing.hpp) in the slab between the plates. Random sequential
// insertion without overlap in the lower slab, then settling under gravity
// with no gas, the speed capped, until the kinetic energy per sphere falls
// below the threshold.
#pragma once

#include <functional>

#include "solver/run/packing.hpp"
#include "solver/spheres/sphere_dem.hpp"
#include "solver/spheres/spheres.hpp"

namespace bubblebed {

// `count` spheres in [r, W - r] x [r, h_fill - r] x [r, depth - r], h_fill
// chosen so that the region is filled to fill_fraction, here a volume
// fraction (random sequential insertion of spheres jams near 0.38);
// reproducible from the seed. Throws PackingError if they cannot be placed.
Spheres insert_random_spheres(const PackingParameters& c, double depth);

// Settle s under gravity with dem, as settle() the discs.
SettleResult settle_spheres(const PackingParameters& c, SphereDem& dem, Spheres& s,
                            const std::function<void(const SettleProgress&)>& report);

}  // namespace bubblebed
