#include "solver/run/module_parameters.hpp"

#include <algorithm>

#include "solver/config/case_keys.hpp"
#include "solver/config/case_toml.hpp"
#include "solver/gas/convection_scheme.hpp"

namespace bubblebed {
namespace {

DemParameters dem_parameters(const Case& c, const Derived& d) {
  return {c.particle_diameter,
          d.mass,
          d.inertia,
          c.gravity,
          {c.domain_width, c.domain_height},
          c.neighbour_skin * c.particle_diameter,
          d.pair,
          d.wall,
          c.rolling_friction,
          // c = mu_w K d_p / D (laws/plate_friction.hpp)
          c.plate_friction * c.plate_stress_ratio * c.particle_diameter / c.plate_gap};
}

}  // namespace

SphereDemParameters sphere_dem_parameters(const Case& c) {
  const Derived d = derive(c);
  return {c.particle_diameter,
          d.mass,
          d.inertia,
          c.gravity,
          {c.domain_width, c.domain_height, c.plate_gap},
          c.neighbour_skin * c.particle_diameter,
          d.pair,
          d.wall,
          c.rolling_friction};
}

namespace {

GasParameters gas_parameters(const Case& c) {
  GasParameters g;
  g.density = c.gas_density;
  g.viscosity = c.gas_viscosity;
  g.gravity = c.gravity;
  g.boundaries.bottom = {BoundaryType::VelocityInlet, 0.0};
  g.inlet = {c.inlet_velocity, c.inlet_ramp_time,
             from_name(kInletProfiles, "inlet_profile", c.inlet_profile), c.jet_width,
             c.jet_velocity};
  // V_p over the experiment's distributor, W x D (the plates' gap)
  g.plenum_length = c.plenum_volume / (c.domain_width * c.plate_gap);
  g.distributor_resistance = c.distributor_resistance;
  g.convection = from_name(kConvectionSchemes, "gas_convection", c.gas_convection);
  g.mass_tolerance = c.gas_mass_tolerance;
  g.max_outer_iterations = c.gas_max_outer_iterations;
  return g;
}

CouplingParameters coupling_parameters(const Case& c) {
  CouplingParameters p;
  p.scheme = c.coupling;
  p.diameter = c.particle_diameter;
  p.gas_density = c.gas_density;
  p.gas_viscosity = c.gas_viscosity;
  p.depth = c.domain_depth * c.particle_diameter;
  p.porosity_min = c.porosity_min;
  p.smoothing_length = c.kernel_length * c.particle_diameter;
  p.lambda = c.kernel_lambda;
  p.local_porosity_interval = c.local_porosity_interval;
  p.kernel_wall_correction =
      from_name(kKernelWallCorrections, "kernel_wall_correction", c.kernel_wall_correction);
  p.kernel_precision = from_name(kKernelPrecisions, "kernel_precision", c.kernel_precision);
  p.grid_drag = from_name(kGridDragLaws, "grid_drag", c.grid_drag);
  p.particle_drag = from_name(kParticleDragLaws, "particle_drag", c.particle_drag);
  p.porosity_transform = from_name(kPorosityTransforms, "porosity_transform", c.porosity_transform);
  return p;
}

PackingParameters packing_parameters(const Case& c, const Derived& d) {
  return {c.particle_count,     c.particle_diameter, c.domain_width,      c.domain_height,
          c.pack_seed,          c.pack_fill_fraction, c.pack_ke_threshold, c.pack_max_speed,
          c.pack_min_time,      c.pack_max_time,      d.dem_substep};
}

GuardLimits guard_limits(const Case& c, const Derived& d) {
  return {c.cfd_dt,           c.domain_width,
          c.domain_height,    c.particle_diameter,
          c.gas_mass_tolerance, c.spring_stiffness,
          std::min(d.contact_time_pair, d.contact_time_wall)};
}

// The case's text and the values of the keys with a fingerprint slot.
CheckpointCase checkpoint_case(const Case& c) {
  CheckpointCase k;
  k.toml = to_toml(c);
  for_each_case_key(c, [&](const CaseKey& key, const auto& v) {
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(v)>>) {
      if (key.fingerprint < 0) return;
      k.fingerprint[key.fingerprint] = static_cast<double>(v);
      k.names[key.fingerprint] = key.name;
    }
  });
  return k;
}

}  // namespace

ModuleParameters module_parameters(const Case& c) {
  const Derived d = derive(c);
  return {d,
          {c.domain_width, c.domain_height, c.domain_depth, c.particle_count, c.particle_diameter,
           c.particle_density, c.gravity, c.grid_nx, c.grid_ny},
          c.cfd_dt,
          from_name(kStepOrders, "step_order", c.step_order),
          dem_parameters(c, d),
          gas_parameters(c),
          coupling_parameters(c),
          packing_parameters(c, d),
          {c.probe_height, c.bubble_porosity, c.emulsion_porosity},
          guard_limits(c, d),
          checkpoint_case(c),
          from_name(kParticleKinds, "particles", c.particles),
          sphere_dem_parameters(c)};
}

}  // namespace bubblebed
