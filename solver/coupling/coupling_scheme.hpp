// The two interaction schemes by name (coupling.hpp says what each does).
#pragma once

#include "solver/util/name_table.hpp"

namespace bubblebed {

enum class CouplingScheme { Decoupled, Coupled };
inline constexpr Named<CouplingScheme> kCouplingSchemes[] = {
    {"decoupled", CouplingScheme::Decoupled}, {"coupled", CouplingScheme::Coupled}};

}  // namespace bubblebed
