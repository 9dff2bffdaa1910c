// The six walls of the sphere mode's bed, a slab W x H x D: left and right
// (x = 0, x = W), bottom (the distributor, y = 0) and top (y = H), back and
// front plates (z = 0, z = D). Each wall's axis and the sign of its outward
// normal (from the sphere to the wall), in the order Spheres::xi_wall
// keeps; a wall's tangent axes are (axis + 1) % 3 and (axis + 2) % 3.
#pragma once

#include <array>

namespace bubblebed {

struct SlabGeometry {
  double width, height, depth;  // m
};

struct SlabWall {
  int axis;     // 0 x, 1 y, 2 z
  double sign;  // the outward normal is sign e_axis
};
inline constexpr std::array<SlabWall, 6> kSlabWalls = {
    {{0, -1.0}, {0, 1.0}, {1, -1.0}, {1, 1.0}, {2, -1.0}, {2, 1.0}}};

// Overlap of a sphere of radius r centred at (x, y, z) with each wall, m
// (positive in contact).
inline std::array<double, 6> slab_overlaps(double x, double y, double z, double r,
                                           const SlabGeometry& b) {
  return {r - x, x + r - b.width, r - y, y + r - b.height, r - z, z + r - b.depth};
}

}  // namespace bubblebed
