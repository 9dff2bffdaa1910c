#include "solver/run/run_advice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "solver/laws/contact_law.hpp"
#include "solver/run/guards.hpp"

namespace bubblebed {

RunAdvice advise(const ModuleParameters& m) {
  const Derived& d = m.derived;
  RunAdvice a;
  // the collisions and the start-up slug scale with the bed's mean U (a
  // jet's slot lifts few particles: cases/spout.toml, 5 m/s in its slot and
  // 1.02 m/s on average, overlapped by 3.9% of d_p at most over 2 s, the
  // advice at its mean U 7.0%); the gas's CFL number with its peak
  const double dp = m.bed.particle_diameter, U = std::fabs(m.gas.inlet.mean(m.bed.width));
  a.contact_time = std::min(d.contact_time_pair, d.contact_time_wall);
  a.dem_substep = d.dem_substep;
  a.impact_speed = kImpactSpeedPerU * U;
  // overlap per unit speed: peak_overlap is linear in v
  const double pair_per = peak_overlap(d.pair.kn, d.pair.eta_n, d.pair.m_eff, 1.0) / dp;
  const double wall_per = peak_overlap(d.wall.kn, d.wall.eta_n, d.wall.m_eff, 1.0) / dp;
  a.pair_overlap = pair_per * a.impact_speed;
  a.wall_overlap = wall_per * a.impact_speed;
  a.pair_guard_speed = kMaxOverlapFraction / pair_per;
  a.wall_guard_speed = kMaxOverlapFraction / wall_per;
  const double dx = m.bed.width / m.bed.grid_nx, dy = m.bed.height / m.bed.grid_ny;
  a.cell_x = dx / dp;
  a.cell_y = dy / dp;
  a.gas_speed = std::fabs(m.gas.inlet.peak()) / m.coupling.porosity_min;
  a.cfl = a.gas_speed * m.cfd_dt / std::min(dx, dy);
  // the overlap goes as 1/sqrt(k) at a fixed e, t_c too
  const double ratio = a.pair_overlap / (0.5 * kMaxOverlapFraction);
  a.stiffness_for_half_guard = m.guards.spring_stiffness * ratio * ratio;
  a.dem_dt_for_that = 0.1 * a.contact_time / ratio;
  std::ostringstream w;
  w.precision(3);
  // the pair overlap: the one kImpactSpeedPerU was measured with (walls
  // are struck more slowly than pairs collide)
  if (a.pair_overlap > kMaxOverlapFraction) {
    w << "collisions at " << kImpactSpeedPerU << " U = " << a.impact_speed << " m/s overlap by "
      << 100 * a.pair_overlap << "% of d_p, past the overlap guard's "
      << 100 * kMaxOverlapFraction << "%: the run will likely stop. The spring (spring_stiffness "
      << m.guards.spring_stiffness << " N/m) is soft for this inlet: spring_stiffness "
      << a.stiffness_for_half_guard << " N/m with dem_dt <= " << a.dem_dt_for_that
      << " s keeps it at " << 50 * kMaxOverlapFraction
      << "% (a stiffer, shorter contact: another bed than the paper's)";
    a.warnings.push_back(w.str());
    w.str("");
  }
  if (U > kUnrampedLidInlet && !(m.gas.inlet.ramp_time > 0.0)) {
    w << "the inlet switched on at once at U = " << U << " m/s (past " << kUnrampedLidInlet
      << " m/s): the stability map stopped every such start of the paper's bed at 3 m/s on the "
         "overlap guard within 0.2 s, the start-up slug striking the lid, whatever the spring "
         "(k_n up to 3400 N/m): raise the inlet over inlet_ramp_time (0.5 s held 3 m/s with "
         "k_n = 1200 N/m)";
    a.warnings.push_back(w.str());
    w.str("");
  }
  if (a.cfl > kAdvisedCfl) {
    w << "the gas CFL number at U / eps_mf = " << a.gas_speed << " m/s is " << a.cfl
      << " (the guard stops at 1): cfd_dt <= " << kAdvisedCfl * std::min(dx, dy) / a.gas_speed
      << " s keeps it at " << kAdvisedCfl;
    a.warnings.push_back(w.str());
  }
  return a;
}

void report_advice(const RunAdvice& a, std::ostream& out) {
  char line[400];
  std::snprintf(line, sizeof line,
                "advisor: t_c = %.4g s = %.1f DEM substeps (>= 10 needed); impacts at %.3g m/s "
                "(%.3g U) overlap %.2f%% of d_p (pair; a wall struck so: %.2f%%), the guard's "
                "%.0f%% at %.3g m/s (pair), %.3g m/s (wall)\n",
                a.contact_time, a.contact_time / a.dem_substep, a.impact_speed, kImpactSpeedPerU,
                100 * a.pair_overlap, 100 * a.wall_overlap, 100 * kMaxOverlapFraction,
                a.pair_guard_speed, a.wall_guard_speed);
  out << line;
  std::snprintf(line, sizeof line,
                "advisor: gas cells %.2f x %.2f d_p; gas CFL number %.3g at U / eps_mf = %.3g m/s\n",
                a.cell_x, a.cell_y, a.cfl, a.gas_speed);
  out << line;
  for (const std::string& w : a.warnings) out << "warning: " << w << "\n";
}

}  // namespace bubblebed
