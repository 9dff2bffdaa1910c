// The four walls of the 2D bed, at x = 0, x = width, y = 0 and y = height:
// left, right, bottom (the distributor), top. The overlap of a disc with
// each (positive in contact) and the wall's outward normal, from the disc
// to the wall, in that order (Particles::xi_wall keeps the same order).
#pragma once

#include <array>

namespace bubblebed {

struct DemGeometry {
  double width, height;   // m, walls at x = 0, x = width, y = 0, y = height
};

struct WallNormal {
  double nx, ny;
};
inline constexpr std::array<WallNormal, 4> kWallNormals = {
    {{-1.0, 0.0}, {1.0, 0.0}, {0.0, -1.0}, {0.0, 1.0}}};

// Overlap of a disc of radius r centred at (x, y) with each wall, m.
inline std::array<double, 4> wall_overlaps(double x, double y, double r, const DemGeometry& box) {
  return {r - x, x + r - box.width, r - y, y + r - box.height};
}

}  // namespace bubblebed
