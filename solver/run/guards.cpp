#include "solver/run/guards.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace bubblebed {

std::string guard_failure(const GuardLimits& limits, const Particles& p, double max_overlap,
                          const GasSolver& gas, const GasStepReport& report) {
  if (!report.converged) {
    std::ostringstream m;
    m << "SIMPLER did not converge in " << report.outer_iterations
      << " outer iterations (mass residual " << report.mass_residual << " > "
      << limits.mass_tolerance << ", gas_mass_tolerance)";
    return m.str();
  }
  double cfl = 0.0;
  const XFaceField& u = gas.u();
  const YFaceField& v = gas.v();
  for (std::size_t k = 0; k < u.size(); ++k) {
    if (!std::isfinite(u[k]))
      return "non-finite gas velocity u at x-face (" + std::to_string(k % u.ni()) + ", " +
             std::to_string(k / u.ni()) + ")";
    cfl = std::max(cfl, std::abs(u[k]) / gas.grid().dx);
  }
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!std::isfinite(v[k]))
      return "non-finite gas velocity v at y-face (" + std::to_string(k % v.ni()) + ", " +
             std::to_string(k / v.ni()) + ")";
    cfl = std::max(cfl, std::abs(v[k]) / gas.grid().dy);
  }
  for (std::size_t k = 0; k < gas.p().size(); ++k)
    if (!std::isfinite(gas.p()[k])) return "non-finite gas pressure";
  cfl *= limits.cfd_dt;
  if (!(cfl <= 1.0)) {
    std::ostringstream m;
    m << "gas CFL number " << cfl << " above 1";
    return m.str();
  }
  const double w = limits.width, h = limits.height;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p.vx[i] + p.vy[i] + p.omega[i] + p.fx_ext[i] + p.fy_ext[i])) {
      std::ostringstream m;
      m << "non-finite velocity or gas force of particle " << p.id[i] << " (at (" << p.x[i]
        << ", " << p.y[i] << ") m, v = (" << p.vx[i] << ", " << p.vy[i] << ") m/s, gas force ("
        << p.fx_ext[i] << ", " << p.fy_ext[i] << ") N, local porosity " << p.local_porosity[i]
        << ")";
      return m.str();
    }
    if (!(p.x[i] >= 0.0 && p.x[i] <= w && p.y[i] >= 0.0 && p.y[i] <= h)) {
      std::ostringstream m;
      m << "particle " << p.id[i] << " outside the domain at (" << p.x[i] << ", " << p.y[i]
        << ") m";
      return m.str();
    }
  }
  const double overlap = max_overlap / limits.particle_diameter;
  if (!(overlap <= kMaxOverlapFraction)) {
    std::ostringstream m;
    m << "particle overlap " << 100.0 * overlap << "% of d_p above " << 100 * kMaxOverlapFraction
      << "%";
    if (std::isfinite(overlap)) {
      // the remedy: the overlap goes as 1/sqrt(k_n) at a fixed e, so does t_c
      const double ratio = overlap / (0.5 * kMaxOverlapFraction);
      m.precision(3);
      m << " (the spring, spring_stiffness " << limits.spring_stiffness
        << " N/m, is soft for these impacts: spring_stiffness " << limits.spring_stiffness * ratio * ratio
        << " N/m with dem_dt <= "
        << 0.1 * limits.contact_time / ratio
        << " s would hold them at " << 50 * kMaxOverlapFraction
        << "%, another bed than the paper's; `bubblebed case --check` estimates it before a run)";
    }
    return m.str();
  }
  return std::string();
}

}  // namespace bubblebed
