// What the parts of the gas solver (gas_solver.cpp, momentum_assembly.cpp,
// pressure_equation.cpp) share: the boundary kinds and the input checks.
#pragma once

#include <stdexcept>
#include <string>

#include "solver/gas/gas_parameters.hpp"

namespace bubblebed::gas_detail {

inline bool is_wall(BoundaryType t) {
  return t == BoundaryType::NoSlipWall || t == BoundaryType::SlipWall ||
         t == BoundaryType::MovingWall;
}

// How a side acts on the velocity component parallel to it: the wall value
// sits half a cell from the nearest unknown (conductance twice the
// cell-to-cell one), or there is no shear through the side (slip, outlet).
struct Tangential {
  double conductance_factor;  // 2: value at half a cell; 0: no viscous flux
  double value;               // m/s
};

inline Tangential tangential(const BoundaryCondition& bc) {
  switch (bc.type) {
    case BoundaryType::NoSlipWall:
    case BoundaryType::VelocityInlet:  // the gas enters normal to the distributor
      return {2.0, 0.0};
    case BoundaryType::MovingWall:
      return {2.0, bc.velocity};
    case BoundaryType::SlipWall:
    case BoundaryType::PressureOutlet:  // zero normal gradient
      return {0.0, 0.0};
  }
  return {0.0, 0.0};
}

// (the message is built only on failure: step() checks its input and must
// not allocate)
inline void check(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("GasSolver: ") + what);
}

}  // namespace bubblebed::gas_detail
