// The 2D quintic spline kernel of the local porosity, eq (2) of the paper
// (Morris, Fox and Zhu 1997, J. Comput. Phys. 136, 214, the "quintic"
// kernel of SPH with support 3l):
//
//   q = r / l,  alpha = 7 / (478 pi l^2)
//   W(r, l) = alpha [(3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5]   0 <= q < 1
//           = alpha [(3-q)^5 - 6 (2-q)^5]                1 <= q < 2
//           = alpha (3-q)^5                              2 <= q < 3
//           = 0                                          q >= 3
//
// W [1/m^2] integrates to 1 over the plane; W and its first four
// derivatives are continuous. Written branch-free with (a)_+ = max(a, 0),
// so that the pair loop of local_porosity.cpp vectorises.
#pragma once

#include <algorithm>
#include <cmath>

namespace bubblebed {

// Support radius in units of l.
constexpr double kQuinticSupport = 3.0;

// alpha * l^2 = 7 / (478 pi)
inline double quintic_normalisation(double smoothing_length) {
  return 7.0 / (478.0 * M_PI * smoothing_length * smoothing_length);
}

// The bracket of eq (2) as a function of q, without alpha (T: double, or
// float for the single-precision kernel sum).
template <class T>
inline T quintic_shape(T q) {
  const T t3 = std::max(T(3) - q, T(0)), t2 = std::max(T(2) - q, T(0)),
          t1 = std::max(T(1) - q, T(0));
  const T t3_2 = t3 * t3, t2_2 = t2 * t2, t1_2 = t1 * t1;
  return t3_2 * t3_2 * t3 - T(6) * t2_2 * t2_2 * t2 + T(15) * t1_2 * t1_2 * t1;
}

// W(r, l) of eq (2), 1/m^2.
inline double quintic_kernel(double r, double smoothing_length) {
  return quintic_normalisation(smoothing_length) * quintic_shape(r / smoothing_length);
}

// dW/dr, 1/m^3 (for the continuity tests).
inline double quintic_kernel_derivative(double r, double smoothing_length) {
  const double q = r / smoothing_length;
  const double t3 = std::max(3.0 - q, 0.0), t2 = std::max(2.0 - q, 0.0),
               t1 = std::max(1.0 - q, 0.0);
  const double d = -5.0 * (t3 * t3 * t3 * t3 - 6.0 * t2 * t2 * t2 * t2 + 15.0 * t1 * t1 * t1 * t1);
  return quintic_normalisation(smoothing_length) * d / smoothing_length;
}

}  // namespace bubblebed
