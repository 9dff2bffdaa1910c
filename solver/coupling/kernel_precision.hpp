// The floating-point precision of the local-porosity kernel sum, by name
// (kernel_precision): double, the default, or float (local_porosity.hpp:
// twice the pairs per vector; eps_i changes by about 1e-6). Issue 12's
// accuracy study measures what float costs (the row kernel_float).
#pragma once

#include "solver/util/name_table.hpp"

namespace bubblebed {

enum class KernelPrecision { double_precision, single_precision };
inline constexpr Named<KernelPrecision> kKernelPrecisions[] = {
    {"double", KernelPrecision::double_precision}, {"float", KernelPrecision::single_precision}};

}  // namespace bubblebed
