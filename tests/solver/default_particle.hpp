// The default case's particle written out for the tests (independent of
// the code's derived numbers): d = 1.545 mm, rho = 1150 kg/m3, k_n = 200
// N/m; sphere mass m = rho pi d^3 / 6, pair m_eff = m / 2.
#pragma once

namespace bubblebed::test {

constexpr double kPi = 3.14159265358979323846;
const double kMass = 1150.0 * kPi * 1.545e-3 * 1.545e-3 * 1.545e-3 / 6.0;
const double kPairMass = 0.5 * kMass;
const double kKn = 200.0;

}  // namespace bubblebed::test
