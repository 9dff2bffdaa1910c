// Convection-diffusion face weights of the finite-volume momentum equations
// (Patankar, Numerical Heat Transfer and Fluid Flow, Hemisphere 1980,
// ch. 5, Table 5.2), and the bounded higher-order option.
//
// For a control-volume face with mass flux F [kg/(s m)] (positive along +x
// or +y) and diffusion conductance D = Gamma A / delta [kg/(s m)], the
// neighbour coefficients are (Patankar's generalised formulation)
//   a_E = D A(|P|) + max(-F, 0),   a_W = D A(|P|) + max(F, 0),   P = F / D
// with A(|P|) = 1 (upwind), max(0, 1 - 0.5|P|) (hybrid) or
// max(0, (1 - 0.1|P|)^5) (power law). diffusion_weight() returns D A(|F|/D),
// which is finite for D = 0 (a face with no diffusion).
//
// Van Leer (B. van Leer, J. Comput. Phys. 14 (1974) 361): the face value is
//   phi_f = phi_C + 1/2 psi(r) (phi_D - phi_C),  r = (phi_C - phi_U)/(phi_D - phi_C),
//   psi(r) = (r + |r|) / (1 + |r|)   (TVD, second order where smooth),
// C the upwind node, D the downwind one, U the one upwind of C. It is used
// by deferred correction (Khosla & Rubin, Comput. Fluids 2 (1974) 207): the
// matrix carries upwind convection with central diffusion (A = 1), and
// F (phi_f - phi_C) goes to the right-hand side, evaluated from the latest
// iterate, so the converged solution is the van Leer one.
#pragma once

#include <algorithm>
#include <cmath>

#include "solver/util/name_table.hpp"

namespace bubblebed {

enum class ConvectionScheme { Upwind, Hybrid, PowerLaw, VanLeer };
inline constexpr Named<ConvectionScheme> kConvectionSchemes[] = {
    {"power_law", ConvectionScheme::PowerLaw},
    {"hybrid", ConvectionScheme::Hybrid},
    {"upwind", ConvectionScheme::Upwind},
    {"van_leer", ConvectionScheme::VanLeer}};

// D A(|F| / D).
inline double diffusion_weight(ConvectionScheme scheme, double mass_flux, double conductance) {
  const double f = std::fabs(mass_flux);
  switch (scheme) {
    case ConvectionScheme::Hybrid:
      // D max(0, 1 - 0.5 |P|)
      return std::max(0.0, conductance - 0.5 * f);
    case ConvectionScheme::PowerLaw: {
      // D max(0, (1 - 0.1 |P|)^5): zero for |P| >= 10, i.e. D - 0.1 |F| <= 0
      const double t = conductance - 0.1 * f;
      if (t <= 0.0) return 0.0;
      const double r = t / conductance;  // 1 - 0.1 |P|
      const double r2 = r * r;
      return conductance * r2 * r2 * r;
    }
    case ConvectionScheme::Upwind:
    case ConvectionScheme::VanLeer:  // the implicit part of van Leer: upwind, A = 1
      break;
  }
  return conductance;
}

// 1/2 psi(r) (phi_D - phi_C) of van Leer's limiter, written without the
// division: with a = phi_C - phi_U and b = phi_D - phi_C,
// psi(r) b = 2 a b / (a + b) if a b > 0, else 0. |a b / (a + b)| is at most
// min(|a|, |b|), so phi_f stays between phi_C and phi_D (bounded).
inline double van_leer_correction(double upstream, double upwind, double downwind) {
  const double a = upwind - upstream;
  const double b = downwind - upwind;
  const double ab = a * b;
  if (ab <= 0.0) return 0.0;
  return ab / (a + b);  // 1/2 * 2ab/(a+b)
}

}  // namespace bubblebed
