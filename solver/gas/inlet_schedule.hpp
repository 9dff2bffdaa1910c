// The inlet in time and across the distributor.
//
// In time: the superficial velocity is reached linearly from 0 at t = 0 over
// ramp_time and then held (ramp_time 0: switched on at t = 0, the paper's
// start). The ramp is not the paper's: a gentler start keeps the start-up
// slug of a fast inlet off the lid (inlet_ramp_time).
//
// Across: uniform (the paper's porous plate), or a central jet: the
// superficial velocity jet_velocity over a slot of jet_width centred on the
// bed, the background `velocity` elsewhere (a spouted bed's single orifice,
// e.g. Mathur & Epstein, Spouted Beds, Academic Press 1974, ch. 1). Each
// bottom face gets the mean over its own width, so that the mass entering
// is exactly the profile's integral whatever the slot's position against
// the cells.
// The gas solver asks it for the inlet of each face and step
// (GasParameters::inlet).
#pragma once

#include <algorithm>
#include <cmath>

#include "solver/util/name_table.hpp"

namespace bubblebed {

enum class InletProfile { Uniform, Jet };
inline constexpr Named<InletProfile> kInletProfiles[] = {{"uniform", InletProfile::Uniform},
                                                         {"jet", InletProfile::Jet}};

// The length [m] of [a, b] inside [c, d].
inline double overlap_length(double a, double b, double c, double d) {
  return std::max(0.0, std::min(b, d) - std::max(a, c));
}

struct InletSchedule {
  double velocity = 0.9;   // m/s, U, superficial (the background of a jet)
  double ramp_time = 0.0;  // s, 0 = no ramp
  InletProfile profile = InletProfile::Uniform;
  double jet_width = 0.0;     // m, the slot of a jet
  double jet_velocity = 0.0;  // m/s, superficial, in the slot

  // The ramp's factor at time t [s], 0 to 1.
  double ramp(double t) const {
    if (!(ramp_time > 0.0) || t >= ramp_time) return 1.0;
    return std::max(0.0, t) / ramp_time;
  }
  // m/s at time t [s], the background's (a uniform inlet's everywhere);
  // velocity * ramp(t) in the order of operations of the uniform inlet's
  // results, which stay bit for bit what they were before the jet.
  double at(double t) const {
    if (!(ramp_time > 0.0) || t >= ramp_time) return velocity;
    return velocity * std::max(0.0, t) / ramp_time;
  }

  // m/s, the mean superficial velocity over the face [x0, x1] [m] of a bed
  // of width bed_width [m], at time t [s].
  double over_face(double t, double x0, double x1, double bed_width) const {
    if (profile == InletProfile::Uniform || !(x1 > x0)) return at(t);
    const double mid = 0.5 * bed_width, half = 0.5 * jet_width;
    const double in_jet = overlap_length(x0, x1, mid - half, mid + half) / (x1 - x0);
    return ramp(t) * (velocity + (jet_velocity - velocity) * in_jet);
  }

  // m/s, the superficial velocity averaged over the bed's width, held.
  double mean(double bed_width) const {
    if (profile == InletProfile::Uniform || !(bed_width > 0.0)) return velocity;
    return velocity + (jet_velocity - velocity) * std::min(jet_width, bed_width) / bed_width;
  }

  // m/s, the largest speed of the superficial velocity anywhere, held.
  double peak() const {
    return profile == InletProfile::Jet ? std::max(std::fabs(velocity), std::fabs(jet_velocity))
                                        : std::fabs(velocity);
  }
};

}  // namespace bubblebed
