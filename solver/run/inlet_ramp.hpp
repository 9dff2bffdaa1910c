// The inlet of a gentler start: the superficial velocity raised linearly
// from 0 at t = 0 to U at t = ramp_time, then held (inlet_ramp_time; 0 =
// switched on at t = 0, the paper's start). Not in the paper: a remedy for
// the start-up slug striking the lid at a fast inlet (README, issue 13).
#pragma once

#include <algorithm>

namespace bubblebed {

// m/s at time t [s] of an inlet ramped to U [m/s] over ramp_time [s].
inline double ramped_inlet_velocity(double U, double ramp_time, double t) {
  if (!(ramp_time > 0.0) || t >= ramp_time) return U;
  return U * std::max(0.0, t) / ramp_time;
}

}  // namespace bubblebed
