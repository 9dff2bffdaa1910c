// The mean circulation of the solids: the mean vertical particle velocity
// in the central fifth of the bed's width minus that in the two wall
// fifths, over the lower bed, kCirculationBottom < y < kCirculationTop
// [choice: from 1 cm above the distributor to 8 cm, below the lowest bed
// surface of the experiment, 9.4 cm]. Positive: up in the middle, down at
// the walls (the gulf-stream circulation of a bubbling bed); 0 with no
// particles in either region.
#pragma once

#include "solver/dem/particles.hpp"

namespace bubblebed {

constexpr double kCirculationBottom = 0.01, kCirculationTop = 0.08;  // m

double circulation_index(const Particles& p, double width);  // m/s

}  // namespace bubblebed
