// Eq (2) of the paper typed out again for the tests, piece by piece (not
// the branch-free form of laws/kernel.hpp): the reference of the kernel's
// test and of the local porosity's lattice and pair sums.
#pragma once

#include <cmath>

namespace bubblebed::test {

inline double kernel_by_pieces(double r, double l) {
  const double q = r / l, a = 7.0 / (478.0 * M_PI * l * l);
  if (q < 1) return a * (std::pow(3 - q, 5) - 6 * std::pow(2 - q, 5) + 15 * std::pow(1 - q, 5));
  if (q < 2) return a * (std::pow(3 - q, 5) - 6 * std::pow(2 - q, 5));
  if (q < 3) return a * std::pow(3 - q, 5);
  return 0.0;
}

}  // namespace bubblebed::test
