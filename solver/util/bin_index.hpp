// The bin holding a coordinate, for every binning of the code (cell lists,
// kernel-sum cells, gas cells and faces, disc shares): floor(s) clamped to
// [first, last], with the clamp done in floating point before the
// conversion, so that a coordinate far outside the domain, infinite or NaN
// (a particle the guards are about to stop) gives a valid index and no
// undefined float-to-int conversion.
#pragma once

#include <cmath>

namespace bubblebed {

// floor(s) clamped to [first, last] (first <= last); NaN gives first.
inline int clamped_floor(double s, int first, int last) {
  if (!(s >= first)) return first;  // also NaN
  if (s >= last) return last;
  return static_cast<int>(std::floor(s));  // s in [first, last): representable
}

}  // namespace bubblebed
