// What the coupling's files share.
#pragma once

#include <chrono>

namespace bubblebed::coupling_detail {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace bubblebed::coupling_detail
