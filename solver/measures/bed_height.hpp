// Bed height measures (MODEL.md section 6). The paper read the height by
// eye; these are defined ones:
//   top:        top of the particle with the highest centre, max(y) + r
//   percentile: q-quantile of the centres plus r (0.99 by default), robust
//               to a few particles thrown above the surface
//   area:       the height whose disc-area fraction below it equals the
//               mean fraction of the bed, N pi r^2 / (W h) = phi, i.e. the
//               height of the bed packed at area fraction phi (given phi)
#pragma once

#include "solver/dem/particles.hpp"

namespace bubblebed {

double bed_height_top(const Particles& p, double radius);
double bed_height_percentile(const Particles& p, double radius, double q);
// Mean disc-area fraction of the bed below h over width W.
double area_fraction_below(const Particles& p, double radius, double width, double h);

}  // namespace bubblebed
