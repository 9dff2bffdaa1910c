// What the particles are, by name (particles):
//   discs, the paper's: a monolayer of discs moving in the plane, the gas
//     one diameter deep;
//   spheres: the experiment's bed, spheres with six degrees of freedom
//     between the front and back plates, plate_gap apart, on the same 2D
//     gas grid (docs/model.md#the-sphere-mode).
#pragma once

#include "solver/util/name_table.hpp"

namespace bubblebed {

enum class ParticleKind { discs, spheres };
inline constexpr Named<ParticleKind> kParticleKinds[] = {{"discs", ParticleKind::discs},
                                                         {"spheres", ParticleKind::spheres}};

}  // namespace bubblebed
