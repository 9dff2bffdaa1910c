// Numbers derived from a Case: particle mass and inertia, the contact-law
// coefficients for particle-particle and particle-wall contacts, contact
// times and the DEM substep. Computed once; logged at start-up.
#pragma once

#include "solver/config/case.hpp"
#include "solver/laws/contact_law.hpp"

namespace bubblebed {

struct Derived {
  double radius;          // m
  double mass;            // kg, rho_p pi d^3 / 6
  double inertia;         // kg m2, m d^2 / 10 (solid sphere)
  SpringDashpot pair;     // m_eff = m / 2
  SpringDashpot wall;     // m_eff = m
  double contact_time_pair;   // s
  double contact_time_wall;   // s
  int dem_substeps;           // ceil(cfd_dt / dem_dt)
  double dem_substep;         // s, cfd_dt / dem_substeps
};

Derived derive(const Case& c);

}  // namespace bubblebed
