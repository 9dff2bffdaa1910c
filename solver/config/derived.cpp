#include "solver/config/derived.hpp"

#include <algorithm>
#include <cmath>

namespace bubblebed {

Derived derive(const Case& c) {
  Derived d{};
  d.radius = 0.5 * c.particle_diameter;
  d.mass = c.particle_density * M_PI * std::pow(c.particle_diameter, 3) / 6.0;
  d.inertia = d.mass * c.particle_diameter * c.particle_diameter / 10.0;
  const double m_pair = 0.5 * d.mass;
  const double m_wall = d.mass;
  d.pair = make_spring_dashpot(c.spring_stiffness, c.restitution, m_pair,
                               c.tangential_stiffness_ratio, c.tangential_damping_ratio,
                               c.friction);
  d.wall = make_spring_dashpot(c.spring_stiffness, c.restitution, m_wall,
                               c.tangential_stiffness_ratio, c.tangential_damping_ratio,
                               c.friction);
  d.contact_time_pair = contact_time(c.spring_stiffness, d.pair.eta_n, m_pair);
  d.contact_time_wall = contact_time(c.spring_stiffness, d.wall.eta_n, m_wall);
  // (Case::validate() bounds the ratio; the clamp keeps the conversion
  // defined for a case that was not validated)
  const double substeps = std::ceil(c.cfd_dt / c.dem_dt - 1e-12);
  d.dem_substeps = substeps >= 1.0 ? static_cast<int>(std::min(substeps, 1e9)) : 1;
  d.dem_substep = c.cfd_dt / d.dem_substeps;
  return d;
}

}  // namespace bubblebed
