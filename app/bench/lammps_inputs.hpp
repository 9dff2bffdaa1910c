// The sphere mode's settled bed as LAMMPS input, for timing its DEM against
// LAMMPS's granular pair style on the same spheres (`bubblebed bench dem
// --lammps DIR`, docs/performance.md): a data file of the spheres and an
// input script of the same contact law, walls, gravity and step.
//
// The law in LAMMPS's terms (pair gran/hooke/history, fix wall/gran
// hooke/history, fix nve/sphere): Kn and Kt as k_n and k_t; the damping
// rates gamma = eta / m_eff, with m_eff = m/2 for pairs and m for walls, the
// tangential one half the normal as here; xmu the friction; dampflag 1.
#pragma once

#include <string>

#include "solver/config/case.hpp"
#include "solver/run/module_parameters.hpp"
#include "solver/spheres/spheres.hpp"

namespace bubblebed {

// Writes DIR/bed.data and DIR/in.bed (`lmp -in in.bed` from DIR runs
// `steps` steps); throws FileWriteError naming a file it cannot write.
void write_lammps_inputs(const Case& c, const ModuleParameters& m, const Spheres& s, long steps,
                         const std::string& dir);

}  // namespace bubblebed
